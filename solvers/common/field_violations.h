// FieldViolations collects every problem found in one input spec, each named by a dotted field path with
// indexes ("tank.fill_fraction", "members[3].section.area"), so that a client gets all of them in one answer
// (docs/design.md, "One run, start to end", step 2; docs/reference/service-conventions.md 2.4, BadRequest.FieldViolation).
// Paths use the proto field names (snake_case) of the spec message being validated. A solver validates its
// own parameter struct with paths relative to its spec message; the jobs layer prefixes the oneof name
// ("rig.", "slosh.") with `scoped`.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "base/field_violation.h"

namespace fsdyn {

class FieldViolations {
 public:
  FieldViolations() = default;
  explicit FieldViolations(std::string prefix) : prefix_(std::move(prefix)) {}

  void add(const std::string& field, std::string description) {
    sink().push_back({join(prefix_, field), std::move(description)});
  }

  // A view that writes into the same list with `prefix.` prepended to every path.
  FieldViolations scoped(const std::string& prefix) {
    FieldViolations child(join(prefix_, prefix));
    child.parent_ = &sink();
    return child;
  }

  // Common rules; each returns true when the value passed.
  bool require_finite(const std::string& field, double v) {
    if (std::isfinite(v)) return true;
    add(field, "must be a finite number");
    return false;
  }
  bool require_positive(const std::string& field, double v) {
    if (!require_finite(field, v)) return false;
    if (v > 0) return true;
    add(field, "must be > 0, got " + format(v));
    return false;
  }
  bool require_non_negative(const std::string& field, double v) {
    if (!require_finite(field, v)) return false;
    if (v >= 0) return true;
    add(field, "must be >= 0, got " + format(v));
    return false;
  }
  // Closed interval [lo, hi].
  bool require_in_range(const std::string& field, double v, double lo, double hi) {
    if (!require_finite(field, v)) return false;
    if (v >= lo && v <= hi) return true;
    add(field, "must be in [" + format(lo) + ", " + format(hi) + "], got " + format(v));
    return false;
  }
  // Open interval (lo, hi).
  bool require_in_open_range(const std::string& field, double v, double lo, double hi) {
    if (!require_finite(field, v)) return false;
    if (v > lo && v < hi) return true;
    add(field, "must be in (" + format(lo) + ", " + format(hi) + "), got " + format(v));
    return false;
  }

  bool empty() const { return sink().empty(); }
  const std::vector<FieldViolation>& list() const { return sink(); }

  static std::string format(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
  }

 private:
  static std::string join(const std::string& a, const std::string& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    return b.front() == '[' ? a + b : a + "." + b;
  }
  std::vector<FieldViolation>& sink() { return parent_ ? *parent_ : own_; }
  const std::vector<FieldViolation>& sink() const { return parent_ ? *parent_ : own_; }

  std::string prefix_;
  std::vector<FieldViolation> own_;
  std::vector<FieldViolation>* parent_ = nullptr;
};

}  // namespace fsdyn
