#include "tests/testing/collision_volume.h"

#include "tests/testing/synthetic.h"

namespace fitgrasp::testing {

const GripperCollisionVolume& DefaultVolume() {
  static const GripperCollisionVolume* volume =
      new GripperCollisionVolume(*GripperCollisionVolume::Create(DefaultGripper()));
  return *volume;
}

}  // namespace fitgrasp::testing
