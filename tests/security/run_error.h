// The ErrorInfo reason of a run that ended FAILED or CANCELLED (Run.error is a google.rpc.Status whose
// details carry an ErrorInfo, proto/fsdyn/v1/runs.proto), or "" when it has none.
#pragma once

#include <string>

#include "fsdyn/v1/runs.pb.h"
#include "google/rpc/error_details.pb.h"

namespace fsdyn::security {

inline std::string error_reason(const fsdyn::v1::Run& run) {
  for (const auto& any : run.error().details()) {
    google::rpc::ErrorInfo info;
    if (any.UnpackTo(&info)) return info.reason();
  }
  return "";
}

}  // namespace fsdyn::security
