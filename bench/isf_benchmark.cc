// ISF benchmarks: one full Alg. 1 run (matching included) of the default gripper on a ~20k-point
// object cloud, the per-request scene indexing, and the two nearest-neighbour backends.
//
//   build/bench/isf_benchmark --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>

#include "core/fitting/isf.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using testing::Pose;

// A 20 mm shaft, 80 mm long, sampled at 0.5 mm: about 20k points with normals.
const PointCloud& ShaftCloud() {
  static const PointCloud cloud = testing::SampleMesh(testing::CylinderAlongX(0.010, 0.080), 0.0005,
                                                      Pose({0, 0, 0.5}, {0.2, 0.1, 0.3}));
  return cloud;
}

const ScenePyramid& ShaftScene() {
  static const ScenePyramid scene = *ScenePyramid::Build(ShaftCloud());
  return scene;
}

// 16 fixed starts around the shaft, ±5 mm and ±15° off, at d0.
std::vector<Eigen::Isometry3d> Starts() {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> offset(-0.005, 0.005);
  std::uniform_real_distribution<double> angle(-0.26, 0.26);
  std::vector<Eigen::Isometry3d> starts;
  for (int i = 0; i < 16; ++i) {
    const Eigen::Vector3d axis =
        Eigen::Vector3d(offset(rng), offset(rng), offset(rng)).normalized();
    starts.push_back(Pose({0, 0, 0.5}, {0.2, 0.1, 0.3}) *
                     Pose({offset(rng), offset(rng), offset(rng)}, axis * angle(rng)));
  }
  return starts;
}

void BM_IsfSingleRun(benchmark::State& state) {
  const GripperModel& gripper = testing::DefaultGripper();
  const ScenePyramid& scene = ShaftScene();
  const std::vector<Eigen::Isometry3d> starts = Starts();
  size_t k = 0;
  int64_t iterations = 0;
  int64_t rounds = 0;
  int converged = 0;
  for (auto _ : state) {
    const auto result =
        RunIsf(gripper, scene, starts[k++ % starts.size()], gripper.initial_width());
    benchmark::DoNotOptimize(result);
    iterations += result->total_iterations;
    rounds += result->ipfo_rounds;
    converged += result->ok() ? 1 : 0;
  }
  state.counters["scene_points"] = ShaftCloud().size();
  state.counters["finger_samples_l0"] = gripper.contact_samples(0).size();
  state.counters["isf_iterations"] =
      benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
  state.counters["ipfo_rounds"] =
      benchmark::Counter(static_cast<double>(rounds), benchmark::Counter::kAvgIterations);
  state.counters["converged"] = benchmark::Counter(converged, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_IsfSingleRun)->Unit(benchmark::kMicrosecond);

void BM_ScenePyramidBuild(benchmark::State& state) {
  for (auto _ : state) {
    auto scene = ScenePyramid::Build(ShaftCloud());
    benchmark::DoNotOptimize(scene);
  }
}
BENCHMARK(BM_ScenePyramidBuild)->Unit(benchmark::kMillisecond);

void NearestNeighborQueries(benchmark::State& state, NnBackend backend) {
  const NearestNeighborIndex index(ShaftCloud().points, backend);
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.003);
  Eigen::Matrix3Xd queries(3, 1024);
  for (int i = 0; i < queries.cols(); ++i) {
    queries.col(i) = ShaftCloud().points.col((i * 97) % ShaftCloud().size()) +
                     Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  }
  for (auto _ : state) {
    for (int i = 0; i < queries.cols(); ++i)
      benchmark::DoNotOptimize(index.Nearest(queries.col(i)));
  }
  state.SetItemsProcessed(state.iterations() * queries.cols());
}
void BM_NearestNeighborNanoflann(benchmark::State& state) {
  NearestNeighborQueries(state, NnBackend::kNanoflann);
}
void BM_NearestNeighborPclKdTree(benchmark::State& state) {
  NearestNeighborQueries(state, NnBackend::kPclKdTree);
}
BENCHMARK(BM_NearestNeighborNanoflann)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NearestNeighborPclKdTree)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace fitgrasp

BENCHMARK_MAIN();
