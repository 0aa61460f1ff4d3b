// fitgrasp-eval: scores planned grasps against simulated scenes' ground truth.
//
//   fitgrasp-eval --scene DIR [--scene DIR ...] [--grasps FILE ...] [--gripper FILE|NAME[,...]]
//                 [--json] [--overlay OUT.png] [--friction MU] [--approach-distance M] ...
//
// Each scene folder (written by fitgrasp-sim: scene.json, meshes, bin, depth images) is paired
// with one grasp file in the order given (JSON lines as `fitgrasp plan --json` prints them;
// "-" reads standard input); without --grasps, DIR/grasps.jsonl. Prints a verdict per grasp and
// a summary over all scenes, as tables or (--json) one JSON object per line. A grasp line that
// names its gripper (`fitgrasp plan` names it; a tool set's lines name several) is evaluated with
// the --gripper of that name, else with the shipped gripper of that name; a line naming none,
// with the first --gripper.
//
// Exit codes: 0 every grasp was evaluated (whatever the verdicts); 1 an internal failure
// (qhull, an unwritable overlay); 2 bad input (usage, missing scene or grasp file, malformed
// grasp line, unknown gripper, bad option value). Details in docs/evaluation.md.
#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/str_cat.h"
#include <CLI/CLI.hpp>

#include "core/evaluation/evaluation_report.h"
#include "core/evaluation/evaluation_summary.h"
#include "core/evaluation/grasp_evaluator.h"
#include "core/evaluation/grasp_lines.h"
#include "core/evaluation/grasp_overlay.h"
#include "core/evaluation/ground_truth_scene.h"
#include "core/gripper/gripper_yaml.h"

namespace fitgrasp {
namespace {

constexpr int kExitInternal = 1;
constexpr int kExitBadInput = 2;

struct EvalArgs {
  std::vector<std::string> scenes;
  std::vector<std::string> grasps;
  std::vector<std::string> grippers = {"default"};
  bool json = false;
  std::string overlay;
  int threads = 1;
  GraspEvaluationOptions options;
};

int Fail(const absl::Status& status) {
  const std::string message(status.message());
  std::fprintf(stderr, "fitgrasp-eval: error: %s\n", message.c_str());
  const absl::StatusCode code = status.code();
  return code == absl::StatusCode::kInvalidArgument || code == absl::StatusCode::kNotFound ||
                 code == absl::StatusCode::kFailedPrecondition
             ? kExitBadInput
             : kExitInternal;
}

// The grippers grasps are evaluated with, each with its evaluator: those of --gripper, then the
// shipped ones grasp lines name. Entries stay where they are (evaluators point at their model).
class GripperSet {
 public:
  explicit GripperSet(GraspEvaluationOptions options) : options_(options) {}

  absl::Status Add(const std::string& name_or_path) {
    absl::StatusOr<GripperModel> model = LoadGripperByNameOrPath(name_or_path);
    if (!model.ok()) return model.status();
    auto entry = std::make_unique<Entry>(Entry{*std::move(model), std::nullopt});
    absl::StatusOr<GraspEvaluator> evaluator = GraspEvaluator::Create(entry->model, options_);
    if (!evaluator.ok()) return evaluator.status();
    entry->evaluator.emplace(*std::move(evaluator));
    entries_.push_back(std::move(entry));
    return absl::OkStatus();
  }

  // The entry for grasp `g` of `file`: the gripper its line names, else the first.
  absl::StatusOr<size_t> For(const PlannedGrasp& g, const std::string& file) {
    if (!g.gripper) return 0;
    for (size_t i = 0; i < entries_.size(); ++i) {
      if (entries_[i]->model.name() == *g.gripper) return i;
    }
    if (absl::Status added = Add(*g.gripper); !added.ok()) {
      return absl::InvalidArgumentError(absl::StrCat(
          file, ":", g.line, ": the grasp names gripper '", *g.gripper,
          "', which is neither a --gripper nor a shipped gripper (give its YAML with --gripper)"));
    }
    return entries_.size() - 1;
  }

  const GripperModel& model(size_t i) const { return entries_[i]->model; }
  const GraspEvaluator& evaluator(size_t i) const { return *entries_[i]->evaluator; }

 private:
  struct Entry {
    GripperModel model;
    std::optional<GraspEvaluator> evaluator;
  };
  GraspEvaluationOptions options_;
  std::vector<std::unique_ptr<Entry>> entries_;
};

// Verdicts of all `grasps` in order, evaluated on `threads` threads (GraspEvaluator::Evaluate is
// thread-safe), grasp i with the evaluator of entry `which[i]`. The first error, in grasp order,
// names the file and line.
absl::StatusOr<std::vector<GraspVerdict>> EvaluateAll(const GripperSet& grippers,
                                                      const std::vector<size_t>& which,
                                                      const GroundTruthScene& scene,
                                                      const std::vector<PlannedGrasp>& grasps,
                                                      const std::string& grasp_file, int threads) {
  std::vector<std::optional<absl::StatusOr<GraspVerdict>>> results(grasps.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i = next++; i < grasps.size(); i = next++) {
      results[i] = grippers.evaluator(which[i]).Evaluate(scene, grasps[i]);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
  std::vector<GraspVerdict> verdicts;
  for (size_t i = 0; i < grasps.size(); ++i) {
    if (!results[i]->ok()) {
      return absl::Status(
          results[i]->status().code(),
          absl::StrCat(grasp_file, ":", grasps[i].line, ": ", results[i]->status().message()));
    }
    verdicts.push_back(**std::move(results[i]));
  }
  return verdicts;
}

// The overlay file of scene `index`: the path itself for one scene, else NAME_<folder>.png.
std::string OverlayPath(const EvalArgs& args, size_t index) {
  if (args.scenes.size() == 1) return args.overlay;
  const std::filesystem::path out(args.overlay);
  const std::string folder = std::filesystem::path(args.scenes[index]).filename().string();
  return (out.parent_path() / (out.stem().string() + "_" + folder + out.extension().string()))
      .string();
}

int Run(EvalArgs args) {
  if (!args.grasps.empty() && args.grasps.size() != args.scenes.size()) {
    return Fail(absl::InvalidArgumentError("give one --grasps file per --scene (got " +
                                           std::to_string(args.scenes.size()) + " scenes and " +
                                           std::to_string(args.grasps.size()) + " grasp files)"));
  }
  if (args.grippers.empty()) return Fail(absl::InvalidArgumentError("--gripper names no gripper"));
  GripperSet grippers(args.options);
  for (const std::string& name : args.grippers) {
    if (absl::Status added = grippers.Add(name); !added.ok()) return Fail(added);
  }
  std::vector<SceneEvaluation> evaluations;
  for (size_t s = 0; s < args.scenes.size(); ++s) {
    absl::StatusOr<GroundTruthScene> scene = GroundTruthScene::Load(args.scenes[s]);
    if (!scene.ok()) return Fail(scene.status());
    const std::string grasp_file =
        args.grasps.empty() ? (std::filesystem::path(args.scenes[s]) / "grasps.jsonl").string()
                            : args.grasps[s];
    absl::StatusOr<std::vector<PlannedGrasp>> grasps = LoadGraspLines(grasp_file);
    if (!grasps.ok()) return Fail(grasps.status());
    SceneEvaluation e{args.scenes[s], *std::move(grasps), {}};
    std::vector<size_t> which;
    std::vector<const GripperModel*> models;  // Stay put: each entry lives on the heap.
    for (PlannedGrasp& g : e.grasps) {
      absl::StatusOr<size_t> i = grippers.For(g, grasp_file);
      if (!i.ok()) return Fail(i.status());
      which.push_back(*i);
      models.push_back(&grippers.model(*i));
      g.gripper = models.back()->name();  // The verdict names the gripper it was judged with.
    }
    absl::StatusOr<std::vector<GraspVerdict>> verdicts =
        EvaluateAll(grippers, which, *scene, e.grasps, grasp_file, args.threads);
    if (!verdicts.ok()) return Fail(verdicts.status());
    e.verdicts = *std::move(verdicts);
    if (args.json) {
      for (size_t i = 0; i < e.verdicts.size(); ++i) {
        std::printf("%s\n", VerdictJsonLine(e, static_cast<int>(i)).c_str());
      }
    } else {
      std::printf("%s\n", VerdictTable(e).c_str());
    }
    if (!args.overlay.empty()) {
      const std::string path = OverlayPath(args, s);
      if (absl::Status drawn = DrawGraspOverlay(*scene, models, e, path); !drawn.ok()) {
        return Fail(drawn);
      }
      std::fprintf(stderr, "fitgrasp-eval: wrote %s\n", path.c_str());
    }
    evaluations.push_back(std::move(e));
  }
  const EvaluationSummary summary = Summarize(evaluations);
  if (args.json) {
    std::printf("%s\n", SummaryJsonLine(summary).c_str());
  } else {
    std::printf("%s", SummaryTable(summary).c_str());
  }
  return 0;
}

}  // namespace
}  // namespace fitgrasp

int main(int argc, char** argv) try {
  CLI::App app{"fitgrasp-eval: score planned grasps against a simulated scene's ground truth"};
  fitgrasp::EvalArgs args;
  fitgrasp::GraspEvaluationOptions& o = args.options;
  app.add_option("--scene", args.scenes, "Scene folder(s) written by fitgrasp-sim")->required();
  app.add_option("--grasps", args.grasps,
                 "Grasp JSON-lines file(s), one per scene in order ('-' = stdin; default "
                 "DIR/grasps.jsonl)");
  app.add_option("--gripper", args.grippers,
                 "Gripper YAML, or a bundled gripper's name; several (repeated or comma-separated) "
                 "for a tool set's grasps, which name theirs (first: lines naming none)")
      ->delimiter(',')
      ->capture_default_str();
  app.add_flag("--json", args.json, "One JSON object per grasp, then a summary object");
  app.add_option("--overlay", args.overlay,
                 "Write the grasps over the cloud camera's depth image to this PNG");
  app.add_option("--threads", args.threads, "Evaluate grasps on this many threads")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  app.add_option("--friction", o.friction_coefficient, "Coulomb friction coefficient mu")
      ->capture_default_str();
  app.add_option("--approach-distance", o.approach_distance,
                 "Sweep back along -z_G by this much, m (0 = skip approach and closing)")
      ->capture_default_str();
  app.add_option("--approach-opening", o.approach_opening,
                 "Approach this much wider than the planned width, m")
      ->capture_default_str();
  app.add_option("--contact-tolerance", o.contact_tolerance,
                 "A contact sample this close to an object touches it, m")
      ->capture_default_str();
  app.add_option("--contact-band", o.contact_band,
                 "Force closure uses each finger's samples within this of its closest one, m")
      ->capture_default_str();
  app.add_option("--min-epsilon", o.min_epsilon, "Force-closure margin (Ferrari-Canny epsilon)")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : fitgrasp::kExitBadInput;
  }
  return fitgrasp::Run(std::move(args));
} catch (const std::exception& e) {
  std::fprintf(stderr, "fitgrasp-eval: internal error: %s\n", e.what());
  return fitgrasp::kExitInternal;
}
