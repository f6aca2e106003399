// StatusOr<T> is a value or the Status that says why there is none (C++23's std::expected<T, Status>, which
// g++ 12 offers only in C++23 mode). It reads like std::optional where the value is there (`if (r)`, `*r`,
// `r->field`), so code that only needs "present or not" stays short, and a caller that must tell "absent"
// from "failed" asks status().code: a storage fault is never reported as NotFound.
#pragma once

#include <cassert>
#include <optional>
#include <utility>

#include "base/status.h"

namespace fsdyn {

template <typename T>
class StatusOr {
 public:
  StatusOr(T value) : value_(std::move(value)) {}  // NOLINT(google-explicit-constructor): a value converts
  StatusOr(Status status) : status_(std::move(status)) {  // NOLINT(google-explicit-constructor)
    assert(!status_.ok() && "StatusOr needs a value or a failed Status");
    if (status_.ok()) status_ = Status::Internal("StatusOr built from an OK status without a value");
  }

  bool ok() const { return value_.has_value(); }
  bool has_value() const { return value_.has_value(); }
  explicit operator bool() const { return value_.has_value(); }
  // Ok when a value is held.
  const Status& status() const { return status_; }

  const T& value() const& { return *value_; }
  T& value() & { return *value_; }
  T&& value() && { return std::move(*value_); }
  const T& operator*() const& { return *value_; }
  T& operator*() & { return *value_; }
  T&& operator*() && { return std::move(*value_); }
  const T* operator->() const { return &*value_; }
  T* operator->() { return &*value_; }

 private:
  std::optional<T> value_;
  Status status_;
};

}  // namespace fsdyn
