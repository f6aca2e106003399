#include "jobs/prepare.h"

#include <cmath>

namespace fsdyn::jobs {

Status invalid_spec(const FieldViolations& v) {
  const auto& list = v.list();
  std::string msg = "the run spec has " + std::to_string(list.size()) + " problem" + (list.size() == 1 ? "" : "s");
  if (!list.empty()) msg += ": " + list.front().field + ": " + list.front().description;
  return Status::InvalidArgument(std::move(msg), list).with_reason("INVALID_SPEC");
}

Status too_large(const std::string& subject, const std::string& message) {
  return Status::ResourceExhausted(message, subject, Status::Exhaustion::kTooLarge);
}

Status check_bounded(const ResourceEstimate& e) {
  const std::pair<const char*, double> figures[] = {{"memory_bytes", e.memory_bytes}, {"samples", e.samples},
                                                    {"steps", e.steps},               {"cells", e.cells},
                                                    {"stored_bytes", e.stored_bytes}};
  for (const auto& [name, value] : figures)
    if (!(std::isfinite(value) && value >= 0))
      return too_large(name, std::string("the run's estimated ") + name + " is " + FieldViolations::format(value) +
                                 ", not a finite bound: shorten the run or record less often");
  return Status::Ok();
}

}  // namespace fsdyn::jobs
