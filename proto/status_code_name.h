// The canonical name of a gRPC status code ("INVALID_ARGUMENT"), shared by the server's error JSON and the
// CLI's messages.
#pragma once

#include <grpcpp/support/status.h>

namespace fsdyn {

const char* status_code_name(grpc::StatusCode code);

}  // namespace fsdyn
