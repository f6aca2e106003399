// Where fsdyn keeps its database when --db is not given: the XDG base-directory rule for user data.
// Invariants: none. Thread safety: reads the environment; safe to call from any thread that does not modify
// it concurrently.
#pragma once

#include <string>

#include "storage/store.h"

namespace fsdyn::storage {

// $XDG_DATA_HOME/fsdyn/fsdyn.db when XDG_DATA_HOME is set to an absolute path (the XDG Base Directory
// specification says relative values are to be ignored), else $HOME/.local/share/fsdyn/fsdyn.db. Creates the
// directory (and its parents) if missing. On failure returns "" and sets *status (when given):
// FailedPrecondition when neither variable gives a usable absolute path, Internal when the directory cannot
// be created (the message names it and the system error).
std::string default_database_path(Status* status = nullptr);

}  // namespace fsdyn::storage
