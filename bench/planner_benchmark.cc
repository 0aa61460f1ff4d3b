// Planner benchmarks: baseline-ISF end to end (scene preparation + guided sampling + checks) on
// simulated bins built in-process with the simulator library (core/sim), the default gripper,
// a thread pool of one worker per core (as `fitgrasp plan` uses), wall-clock time.
//
//   build/bench/planner_benchmark --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// BM_PlanSingleObject: one part alone in the bin, plan until kMaxGrasps collision-free grasps.
// BM_PlanHeavyClutterBaseline/scene:i: the fixed heavy-clutter scenes kHeavyClutterSceneSeeds[i]
// (20-26 parts each), plan until kMaxGrasps grasps or kHeavyClutterBudgetS. This is the baseline
// the learned explorer has to beat: run it on the same scenes with the same options.
//
// Counters (per plan): grasps, time_to_first_ms (request start to the first accepted grasp,
// preparation included; -1 when none), isf_runs, prepare_ms (PlanResult.prepare_ms: thinning,
// normals, region, index, obstacles), search_ms (the rest of the plan), scene_points.
// Scenes are generated once per process, outside the timed loop (a heavy scene takes seconds).
#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/common/thread_pool.h"
#include "core/planning/bin_model.h"
#include "core/planning/grasp_planner.h"
#include "core/planning/planner_overrides.h"
#include "core/sim/scene_generator.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

// Benchmark constants: changing any of them changes what the figures mean (docs/planner.md,
// "Measured").

/// Part, scene seed and plan seed of BM_PlanSingleObject. keyed_shaft_d18_l90 alone, scene seed
/// 11 (the seed bench/single_object_eval.sh uses): `fitgrasp plan --scene` finds 10 grasps on it.
constexpr char kSingleObjectPart[] = "keyed_shaft_d18_l90";
constexpr uint64_t kSingleObjectSceneSeed = 11;

/// Seeds of the heavy-clutter scenes (SceneOptions::clutter = kHeavy, whole library, default
/// bin, cameras and sensor; the number of parts, 20-26, is drawn from the seed).
constexpr std::array<uint64_t, 4> kHeavyClutterSceneSeeds = {101, 102, 103, 104};

/// Plan options of both benchmarks: PlannerOptions defaults except these.
constexpr uint64_t kPlanSeed = 1;
constexpr int kMaxGrasps = 10;
constexpr int kMaxIsfRuns = 200;              // The default ISF budget.
constexpr double kSingleObjectBudgetS = 2.0;  // The default time budget.
constexpr double kHeavyClutterBudgetS = 2.0;

/// A generated scene as a planning request (cloud in camera_0's frame, bin model in that frame).
struct BenchScene {
  PlanRequest request;
  int objects = 0;
};

absl::StatusOr<BenchScene> MakeScene(const SceneOptions& options, double budget_s) {
  absl::StatusOr<GeneratedScene> scene = GenerateScene(options);
  if (!scene.ok()) return scene.status();
  const CameraDescription* camera = scene->description.CloudCamera();
  if (camera == nullptr) return absl::InternalError("scene has no cloud camera");
  // As `fitgrasp plan --scene`: X_CB = X_WC0⁻¹ · X_WB.
  const BinDescription& b = scene->description.bin;
  BinModel bin;
  bin.inner_size = b.inner_size;
  bin.wall_height = b.wall_height;
  bin.wall_thickness = b.wall_thickness;
  bin.floor_thickness = b.floor_thickness;
  bin.X_CB = camera->X_WC.inverse() * b.X_WB;
  BenchScene out;
  out.request.cloud = std::move(scene->cloud);
  out.request.bin = bin;
  out.request.seed = kPlanSeed;
  // The default gripper's YAML planner section, as `fitgrasp plan` and the server apply it.
  if (absl::Status s =
          ApplyGripperPlannerDefaults(testing::DefaultGripper().spec(), &out.request.options);
      !s.ok()) {
    return s;
  }
  out.request.options.max_grasps = kMaxGrasps;
  out.request.options.max_isf_runs = kMaxIsfRuns;
  out.request.options.time_budget_s = budget_s;
  out.objects = static_cast<int>(scene->description.objects.size());
  return out;
}

const absl::StatusOr<BenchScene>& SingleObjectScene() {
  static const absl::StatusOr<BenchScene> scene = [] {
    SceneOptions options;
    options.seed = kSingleObjectSceneSeed;
    options.num_objects = 1;
    options.library_ids = {kSingleObjectPart};
    return MakeScene(options, kSingleObjectBudgetS);
  }();
  return scene;
}

const absl::StatusOr<BenchScene>& HeavyClutterScene(size_t i) {
  static std::array<std::optional<absl::StatusOr<BenchScene>>, kHeavyClutterSceneSeeds.size()>
      scenes;
  if (!scenes[i]) {
    SceneOptions options;
    options.seed = kHeavyClutterSceneSeeds[i];
    options.clutter = ClutterLevel::kHeavy;
    scenes[i] = MakeScene(options, kHeavyClutterBudgetS);
  }
  return *scenes[i];
}

struct Planner {
  Planner()
      : pool(std::max(1, static_cast<int>(std::thread::hardware_concurrency()))),
        planner(&pool),
        volume(*GripperCollisionVolume::Create(testing::DefaultGripper())) {}
  ThreadPool pool;
  GraspPlanner planner;
  GripperCollisionVolume volume;
};

Planner& SharedPlanner() {
  static Planner planner;
  return planner;
}

// Plans on `scene` once per iteration and reports the per-plan averages as counters.
void PlanLoop(benchmark::State& state, const BenchScene& scene) {
  Planner& p = SharedPlanner();
  double grasps = 0, first_ms = 0, isf_runs = 0, prepare_ms = 0, search_ms = 0;
  int scene_points = 0;
  for (auto _ : state) {
    const absl::StatusOr<PlanResult> result =
        p.planner.Plan(testing::DefaultGripper(), p.volume, scene.request);
    if (!result.ok()) {
      state.SkipWithError(std::string(result.status().message()).c_str());
      return;
    }
    grasps += static_cast<double>(result->grasps.size());
    first_ms += result->first_grasp_ms;
    isf_runs += result->isf_runs;
    prepare_ms += result->prepare_ms;
    search_ms += result->total_ms - result->prepare_ms;
    scene_points = result->scene_points;
  }
  const auto avg = [](double v) {
    return benchmark::Counter(v, benchmark::Counter::kAvgIterations);
  };
  state.counters["grasps"] = avg(grasps);
  state.counters["time_to_first_ms"] = avg(first_ms);
  state.counters["isf_runs"] = avg(isf_runs);
  state.counters["prepare_ms"] = avg(prepare_ms);
  state.counters["search_ms"] = avg(search_ms);
  state.counters["scene_points"] = scene_points;
  state.counters["objects"] = scene.objects;
}

void BM_PlanSingleObject(benchmark::State& state) {
  const absl::StatusOr<BenchScene>& scene = SingleObjectScene();
  if (!scene.ok()) {
    state.SkipWithError(std::string(scene.status().message()).c_str());
    return;
  }
  state.SetLabel(kSingleObjectPart);
  PlanLoop(state, *scene);
}
BENCHMARK(BM_PlanSingleObject)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same without finger seating (PlannerOptions::seat_fingers and seat_on_round_section,
// which the default gripper's YAML turns on), to read seating's cost as a ratio measured in the
// same run.
void BM_PlanSingleObjectUnseated(benchmark::State& state) {
  const absl::StatusOr<BenchScene>& scene = SingleObjectScene();
  if (!scene.ok()) {
    state.SkipWithError(std::string(scene.status().message()).c_str());
    return;
  }
  state.SetLabel(kSingleObjectPart);
  BenchScene unseated = *scene;
  unseated.request.options.seat_fingers = false;
  unseated.request.options.seat_on_round_section = false;
  PlanLoop(state, unseated);
}
BENCHMARK(BM_PlanSingleObjectUnseated)->Unit(benchmark::kMillisecond)->UseRealTime();

// Scene preparation alone (what every plan pays before its first ISF run), split by stage.
void BM_PrepareSingleObject(benchmark::State& state) {
  const absl::StatusOr<BenchScene>& scene = SingleObjectScene();
  if (!scene.ok()) {
    state.SkipWithError(std::string(scene.status().message()).c_str());
    return;
  }
  const PlanRequest& r = scene->request;
  ScenePreparationTimes sum;
  for (auto _ : state) {
    const absl::StatusOr<PlanningScene> prepared =
        PlanningScene::Build(r.cloud, r.roi_C, r.bin, r.options.scene);
    if (!prepared.ok()) {
      state.SkipWithError(std::string(prepared.status().message()).c_str());
      return;
    }
    const ScenePreparationTimes& t = prepared->times();
    sum.thin_ms += t.thin_ms;
    sum.normals_ms += t.normals_ms;
    sum.region_ms += t.region_ms;
    sum.index_ms += t.index_ms;
    sum.obstacles_ms += t.obstacles_ms;
  }
  const auto avg = [](double v) {
    return benchmark::Counter(v, benchmark::Counter::kAvgIterations);
  };
  state.counters["thin_ms"] = avg(sum.thin_ms);
  state.counters["normals_ms"] = avg(sum.normals_ms);
  state.counters["region_ms"] = avg(sum.region_ms);
  state.counters["index_ms"] = avg(sum.index_ms);
  state.counters["obstacles_ms"] = avg(sum.obstacles_ms);
  state.counters["input_points"] = static_cast<double>(r.cloud.size());
}
BENCHMARK(BM_PrepareSingleObject)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PlanHeavyClutterBaseline(benchmark::State& state) {
  const size_t i = static_cast<size_t>(state.range(0));
  const absl::StatusOr<BenchScene>& scene = HeavyClutterScene(i);
  if (!scene.ok()) {
    state.SkipWithError(std::string(scene.status().message()).c_str());
    return;
  }
  state.SetLabel("seed " + std::to_string(kHeavyClutterSceneSeeds[i]));
  PlanLoop(state, *scene);
}
BENCHMARK(BM_PlanHeavyClutterBaseline)
    ->ArgName("scene")
    ->DenseRange(0, static_cast<int>(kHeavyClutterSceneSeeds.size()) - 1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace fitgrasp

BENCHMARK_MAIN();
