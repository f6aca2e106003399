#include "server/caller.h"

namespace fsdyn::server {

namespace {
thread_local std::optional<Caller> t_caller;
}  // namespace

const Caller* current_caller() { return t_caller ? &*t_caller : nullptr; }

void set_thread_caller(std::optional<Caller> caller) { t_caller = std::move(caller); }

CallerScope::CallerScope(Caller caller) : previous_(std::move(t_caller)) { t_caller = std::move(caller); }

CallerScope::~CallerScope() { t_caller = std::move(previous_); }

}  // namespace fsdyn::server
