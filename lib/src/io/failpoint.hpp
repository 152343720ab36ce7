#pragma once
// Test hooks for the writers (the atomic file, the soil database's journal), as SQLite's fault
// injection: every write, fsync, close and rename has a named point that a test can make fail
// or kill the process at, to check that nothing is lost or half written. Internal to the library;
// inert unless the environment names a point.

#include <string_view>

namespace terramech::detail {

/// True when `TERRAMECH_FAULT` names `point` (e.g. `atomic-rename`): the caller then fails as
/// its system call would, with errno set to EIO.
[[nodiscard]] bool fault(std::string_view point);

/// Ends the process at once (exit status 70, as a SIGKILL would leave things) when
/// `TERRAMECH_FAILPOINT` names `point` (e.g. `after-journal`).
void failpoint(std::string_view point);

}  // namespace terramech::detail
