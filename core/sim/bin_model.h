#pragma once

#include "absl/status/status.h"

#include "core/geometry/triangle_mesh.h"
#include "core/sim/scene_description.h"

namespace fitgrasp {

/// Checks a bin's dimensions: inner size, wall height and thicknesses finite and > 0 (inner size
/// at least 2 cm, walls at most 1 m). Errors: kInvalidArgument naming the field and value.
absl::Status ValidateBin(const BinDescription& bin);

/// The bin as one closed, outward-oriented mesh in its frame B (inner floor at z = 0, centred;
/// floor below it, walls up to `wall_height`): outer box with the inner cavity open at the top.
/// Precondition: ValidateBin(bin) is OK.
TriangleMesh MakeBinMesh(const BinDescription& bin);

}  // namespace fitgrasp
