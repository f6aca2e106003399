// Test helpers: a fresh database file per test under the test temp directory, removed afterwards, and a
// RunRecord builder.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>

#include "storage/store.h"

namespace fsdyn::storage::testing {

class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("fsdyn_storage_") + (info ? info->name() : "x") + "_" +
                       std::to_string(::getpid()) + "_" + std::to_string(counter++);
    path_ = std::filesystem::path(::testing::TempDir()) / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline RunRecord make_run(const std::string& id, int priority = 0, Micros create_time = 0, std::string kind = "rig") {
  RunRecord r;
  r.id = id;
  r.kind = std::move(kind);
  r.title = "title of " + id;
  r.spec = std::string("spec\0bytes of ", 14) + id;  // opaque bytes, with an embedded NUL
  r.owner = "alice";
  r.priority = priority;
  r.create_time = create_time;
  return r;
}

// Opens a store on a new file in dir, failing the test if it cannot.
inline std::unique_ptr<Store> open_store(const TempDir& dir, StoreOptions options = {}, const std::string& name = "t.db") {
  Status st;
  auto store = Store::open(dir.file(name), options, &st);
  EXPECT_TRUE(st.ok()) << st.message;
  return store;
}

}  // namespace fsdyn::storage::testing
