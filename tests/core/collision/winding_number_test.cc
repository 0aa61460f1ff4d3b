#include "core/collision/winding_number.h"

#include <random>

#include <gtest/gtest.h>

#include "core/geometry/mesh_primitives.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

constexpr double kTolerance = 1e-9;

TEST(WindingNumberTest, IsOneInsideAndZeroOutsideABox) {
  const TriangleMesh box = MakeBoxMesh({0.02, 0.04, 0.06});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.05, 0.05);

  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const bool inside = std::abs(p.x()) < 0.01 && std::abs(p.y()) < 0.02 && std::abs(p.z()) < 0.03;

    EXPECT_NEAR(WindingNumber(box, p), inside ? 1.0 : 0.0, 1e-6) << p.transpose();
  }
}

TEST(WindingNumberTest, FlippedMeshGivesMinusOne) {
  const TriangleMesh cylinder = testing::CylinderAlongX(0.01, 0.05, 32);

  const double w = WindingNumber(FlipWinding(cylinder), Eigen::Vector3d::Zero());

  EXPECT_NEAR(w, -1.0, kTolerance);
}

}  // namespace
}  // namespace fitgrasp
