#include "jobs/kinds.h"

namespace fsdyn::jobs {

const std::vector<JobKind>& all_job_kinds() {
  static const std::vector<JobKind> kinds = [] {
    std::vector<JobKind> k;
#ifdef FSDYN_HAVE_RIG
    k.push_back(rig_job_kind());
    k.push_back(sweep_job_kind());
#endif
#ifdef FSDYN_HAVE_FLEX
    k.push_back(flex_job_kind());
#endif
#ifdef FSDYN_HAVE_SLOSH
    k.push_back(slosh_job_kind());
#endif
#ifdef FSDYN_HAVE_SWIM
    k.push_back(swim_job_kind());
#endif
    return k;
  }();
  return kinds;
}

const JobKind* find_job_kind(fsdyn::v1::RunSpec::KindCase kind_case) {
  for (const auto& k : all_job_kinds())
    if (k.spec_case == kind_case) return &k;
  return nullptr;
}

std::string kind_name(const fsdyn::v1::RunSpec& spec) {
  const auto* field = fsdyn::v1::RunSpec::descriptor()->FindFieldByNumber(spec.kind_case());
  return field ? field->name() : std::string();
}

}  // namespace fsdyn::jobs
