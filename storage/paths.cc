#include "storage/paths.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace fsdyn::storage {

std::string default_database_path(Status* status) {
  Status local;
  Status& st = status ? *status : local;
  namespace fs = std::filesystem;
  fs::path dir;
  const char* xdg = std::getenv("XDG_DATA_HOME");
  const char* home = std::getenv("HOME");
  if (xdg && *xdg && fs::path(xdg).is_absolute()) {
    dir = fs::path(xdg) / "fsdyn";
  } else if (home && *home && fs::path(home).is_absolute()) {
    dir = fs::path(home) / ".local" / "share" / "fsdyn";
  } else {
    st = Status::FailedPrecondition(
        "no default database directory: set XDG_DATA_HOME or HOME to an absolute path, or pass --db PATH");
    return "";
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    st = Status::Internal("cannot create database directory " + dir.string() + ": " +
                          (ec ? ec.message() : std::string("not a directory")));
    return "";
  }
  st = Status::Ok();
  return (dir / "fsdyn.db").string();
}

}  // namespace fsdyn::storage
