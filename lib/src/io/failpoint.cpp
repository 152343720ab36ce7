#include "io/failpoint.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>

namespace terramech::detail {

bool fault(std::string_view point) {
  const char* named = std::getenv("TERRAMECH_FAULT");
  if (named == nullptr || point != named) return false;
  errno = EIO;
  return true;
}

void failpoint(std::string_view point) {
  const char* named = std::getenv("TERRAMECH_FAILPOINT");
  if (named != nullptr && point == named) ::_exit(70);
}

}  // namespace terramech::detail
