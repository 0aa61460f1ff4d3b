#pragma once

#include "absl/status/status.h"
#include <grpcpp/support/status.h>

namespace fitgrasp::client {

/// The gRPC -> absl status adapter of the client: same canonical code, same message.
absl::Status FromGrpcStatus(const grpc::Status& status);

}  // namespace fitgrasp::client
