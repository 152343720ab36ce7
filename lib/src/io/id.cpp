#include "terramech/io/id.hpp"

#include <algorithm>

#include "terramech/error.hpp"
#include "terramech/io/message.hpp"

namespace terramech {

bool is_valid_id(std::string_view id) {
  auto allowed = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
  };
  return !id.empty() && id.size() <= 100 && std::all_of(id.begin(), id.end(), allowed) &&
         id.front() != '-' && id.front() != '_' && id.front() != '.' &&
         id.find("..") == std::string_view::npos;
}

void check_id(std::string_view id, const std::string& what) {
  if (is_valid_id(id)) return;
  throw InputError(what + " \"" + one_line(id) +
                   "\" must be lower-case letters, digits, '-', '_' and '.', starting with a "
                   "letter or digit, at most 100 characters, with no \"..\" and no \"/\" (an "
                   "id is a name, not a path)");
}

}  // namespace terramech
