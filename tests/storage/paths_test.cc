// default_database_path follows the XDG Base Directory specification (data home: $XDG_DATA_HOME if set to an
// absolute path, else $HOME/.local/share) and creates the directory.
#include "storage/paths.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "temp_db.h"

namespace fsdyn::storage {
namespace {

class EnvGuard {
 public:
  explicit EnvGuard(const char* name) : name_(name) {
    if (const char* v = std::getenv(name)) old_ = v;
  }
  ~EnvGuard() {
    if (old_) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(Paths, UsesXdgDataHomeAndCreatesTheDirectory) {
  testing::TempDir dir;
  EnvGuard g1("XDG_DATA_HOME"), g2("HOME");
  setenv("XDG_DATA_HOME", dir.file("xdg").c_str(), 1);
  Status st;
  std::string path = default_database_path(&st);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_EQ(path, dir.file("xdg") + "/fsdyn/fsdyn.db");
  EXPECT_TRUE(std::filesystem::is_directory(dir.file("xdg") + "/fsdyn"));
}

TEST(Paths, FallsBackToHomeWhenXdgUnsetOrRelative) {
  testing::TempDir dir;
  EnvGuard g1("XDG_DATA_HOME"), g2("HOME");
  setenv("HOME", dir.file("home").c_str(), 1);
  for (const char* xdg : {static_cast<const char*>(nullptr), "relative/dir"}) {
    if (xdg) {
      setenv("XDG_DATA_HOME", xdg, 1);
    } else {
      unsetenv("XDG_DATA_HOME");
    }
    Status st;
    EXPECT_EQ(default_database_path(&st), dir.file("home") + "/.local/share/fsdyn/fsdyn.db");
    EXPECT_TRUE(st.ok()) << st.message;
  }
}

TEST(Paths, NoUsableDirectoryIsAnError) {
  EnvGuard g1("XDG_DATA_HOME"), g2("HOME");
  unsetenv("XDG_DATA_HOME");
  unsetenv("HOME");
  Status st;
  EXPECT_EQ(default_database_path(&st), "");
  EXPECT_EQ(st.code, Status::Code::kFailedPrecondition);
  EXPECT_NE(st.message.find("--db"), std::string::npos);
}

TEST(Paths, UncreatableDirectoryNamesIt) {
  testing::TempDir dir;
  EnvGuard g1("XDG_DATA_HOME"), g2("HOME");
  // A regular file where the directory should be.
  std::string blocker = dir.file("file");
  { std::FILE* f = std::fopen(blocker.c_str(), "w"); ASSERT_TRUE(f); std::fclose(f); }
  setenv("XDG_DATA_HOME", blocker.c_str(), 1);
  Status st;
  EXPECT_EQ(default_database_path(&st), "");
  EXPECT_EQ(st.code, Status::Code::kInternal);
  EXPECT_NE(st.message.find(blocker + "/fsdyn"), std::string::npos) << st.message;
}

}  // namespace
}  // namespace fsdyn::storage
