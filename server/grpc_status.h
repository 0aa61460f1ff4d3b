#pragma once

#include "absl/status/status.h"
#include <grpcpp/support/status.h>

namespace fitgrasp::server {

/// The one absl -> gRPC status adapter of the server: the canonical codes are numerically equal
/// (checked at compile time), the message is kept.
grpc::Status ToGrpcStatus(const absl::Status& status);

}  // namespace fitgrasp::server
