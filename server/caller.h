// The caller of the API call a transport thread is serving: who it is (user, role) and which client it is
// (the key of per-client limits). The gRPC service and the HTTP gateway authenticate every call and set it
// for the duration of the call (CallerScope, set_thread_caller); RunService and OwnerScopedStore read it, so
// that every route, including ones added later, is checked the same way (docs/operations.md "Authentication").
//
// Invariants: a transport sets the caller before it calls RunService and clears it (or overwrites it) before
// the next call on that thread. Thread safety: the caller is thread-local.
#pragma once

#include <optional>
#include <string>

namespace fsdyn::server {

struct Caller {
  std::string user;    // owner of the runs it creates
  bool admin = false;  // sees and manages every run
  std::string client;  // per-client limits: the user when authenticated, else the peer's address
};

// The user of every call when authentication is off: it owns the runs and sees all of them.
inline constexpr const char* kLocalUser = "local";

// The caller of the call being served on this thread, or nullptr when none is set.
const Caller* current_caller();
// Sets (or, with nullopt, clears) this thread's caller.
void set_thread_caller(std::optional<Caller> caller);

// Sets this thread's caller for a scope and restores the previous one at its end.
class CallerScope {
 public:
  explicit CallerScope(Caller caller);
  ~CallerScope();
  CallerScope(const CallerScope&) = delete;
  CallerScope& operator=(const CallerScope&) = delete;

 private:
  std::optional<Caller> previous_;
};

}  // namespace fsdyn::server
