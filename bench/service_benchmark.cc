// Service benchmarks: what planning through fitgrasp-server costs on top of planning in-process,
// and plan throughput with 1, 2 and 4 concurrent clients. The real server binary runs on
// 127.0.0.1 (ephemeral port) with 2 plan threads and 2 ISF threads; the cloud is the shaft on a
// table sampled to about 150k points with normals (3.7 MB on the wire). Figures: docs/service.md.
//
//   build/bench/service_benchmark --benchmark_repetitions=5 --benchmark_report_aggregates_only
//
// BM_FirstGrasp/in_process: Plan() call to the first grasp callback, in this process.
// BM_FirstGrasp/service: client call (request encoding included) to the first grasp decoded.
// After the run the medians and their difference, the service overhead, are printed.
// BM_EncodeRequest, BM_DecodeCloud: the client's and the server's conversions of the cloud.
// BM_Throughput/clients:N: N client threads each planning back to back; plans/s.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "client/grasp_client.h"
#include "core/common/thread_pool.h"
#include "core/planning/grasp_planner.h"
#include "proto/convert/convert.h"
#include "tests/server/server_process.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kIsfThreads = 2;

// About 150k points: the table and the shaft of ShaftOnTable at 0.52 mm spacing.
ServicePlanRequest FirstGraspRequest() {
  static const PointCloud cloud =
      convert::RoundToWirePrecision(testing::ShaftOnTable(0.010, 0.5, 0.00052));
  ServicePlanRequest request;
  request.cloud = cloud;
  request.seed = 7;
  request.max_grasps = 1;
  request.overrides.max_isf_runs = 200;
  request.overrides.time_budget_s = 30.0;
  return request;
}

// Started on first use, stopped at the end of main.
std::unique_ptr<testing::ServerProcess>& ServerSlot() {
  static std::unique_ptr<testing::ServerProcess> server;
  return server;
}

testing::ServerProcess& Server() {
  std::unique_ptr<testing::ServerProcess>& server = ServerSlot();
  if (server == nullptr) {
    auto started = testing::ServerProcess::Start(
        {.concurrent_plans = 2, .queue_depth = 8, .isf_threads = kIsfThreads, .log_level = "warn"});
    if (!started.ok()) {
      std::fprintf(stderr, "cannot start fitgrasp-server: %s\n",
                   started.status().ToString().c_str());
      std::abort();
    }
    server = *std::move(started);
  }
  return *server;
}

std::unique_ptr<client::GraspClient> NewClient() {
  return *client::GraspClient::Create({.target = Server().address()});
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<double>& Samples(int which) {
  static std::vector<double> samples[6];
  return samples[which];
}

void BM_FirstGraspInProcess(benchmark::State& state) {
  const ServicePlanRequest request = FirstGraspRequest();
  PlanRequest local{.cloud = request.cloud, .seed = *request.seed};
  local.options = *ApplyOverrides(PlannerOptions{}, request.overrides, request.max_grasps);
  const GripperModel& gripper = testing::DefaultGripper();
  const auto volume = GripperCollisionVolume::Create(gripper);
  ThreadPool pool(kIsfThreads);
  const GraspPlanner planner(&pool);
  for (auto _ : state) {
    const Clock::time_point start = Clock::now();
    double first_s = -1.0;
    const auto result = planner.Plan(gripper, *volume, local, [&](const GraspCandidate&) {
      if (first_s < 0) first_s = std::chrono::duration<double>(Clock::now() - start).count();
    });
    if (!result.ok() || first_s < 0) {
      state.SkipWithError("no grasp in-process");
      return;
    }
    state.SetIterationTime(first_s);
    Samples(0).push_back(first_s);
    Samples(4).push_back(result->first_grasp_ms * 1e-3);  // The planner's own clock.
    Samples(5).push_back(result->prepare_ms * 1e-3);
  }
  state.counters["points"] = static_cast<double>(request.cloud.size());
}
BENCHMARK(BM_FirstGraspInProcess)
    ->Name("BM_FirstGrasp/in_process")
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

void BM_FirstGraspService(benchmark::State& state) {
  const ServicePlanRequest request = FirstGraspRequest();
  const auto client = NewClient();
  // Connect and warm the server (first-call costs are not the steady state).
  if (!client->Plan(request).ok()) {
    state.SkipWithError("warm-up plan failed");
    return;
  }
  for (auto _ : state) {
    const Clock::time_point start = Clock::now();
    const auto stream = client->StartPlanGrasps(request);
    const std::optional<GraspCandidate> first = stream->Next();
    const double first_s = std::chrono::duration<double>(Clock::now() - start).count();
    const auto reply = stream->Finish();
    if (!first || !reply.ok()) {
      state.SkipWithError("no grasp through the service");
      return;
    }
    state.SetIterationTime(first_s);
    Samples(1).push_back(first_s);
    Samples(2).push_back(reply->result.first_grasp_ms * 1e-3);  // Server: arrival to grasp.
    Samples(3).push_back(reply->result.prepare_ms * 1e-3);
  }
}
BENCHMARK(BM_FirstGraspService)
    ->Name("BM_FirstGrasp/service")
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// What the client does to a request before gRPC sends it: cloud packing and serialization.
void BM_EncodeRequest(benchmark::State& state) {
  const ServicePlanRequest request = FirstGraspRequest();
  size_t bytes = 0;
  for (auto _ : state) {
    v1::PlanRequest message;
    convert::ToProto(request, &message);
    std::string wire;
    message.SerializeToString(&wire);
    bytes = wire.size();
    benchmark::DoNotOptimize(wire.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_EncodeRequest)->Unit(benchmark::kMillisecond);

// What the server does to the received cloud before planning: float32 bytes to checked doubles.
void BM_DecodeCloud(benchmark::State& state) {
  v1::PlanRequest message;
  convert::ToProto(FirstGraspRequest(), &message);
  for (auto _ : state) {
    auto cloud = convert::CloudFromProto(message.cloud(), 1'000'000);
    if (!cloud.ok()) {
      state.SkipWithError("cloud does not decode");
      return;
    }
    benchmark::DoNotOptimize(cloud->points.data());
  }
}
BENCHMARK(BM_DecodeCloud)->Unit(benchmark::kMillisecond);

// N clients (one channel each), each planning `kPlansPerClient` times back to back.
void BM_Throughput(benchmark::State& state) {
  constexpr int kPlansPerClient = 4;
  const int clients = static_cast<int>(state.range(0));
  const ServicePlanRequest request = FirstGraspRequest();
  std::vector<std::unique_ptr<client::GraspClient>> thread_clients;
  for (int i = 0; i < clients; ++i) thread_clients.push_back(NewClient());
  int64_t plans = 0;
  for (auto _ : state) {
    std::atomic<int> failed{0};
    const Clock::time_point start = Clock::now();
    std::vector<std::thread> threads;
    for (int i = 0; i < clients; ++i) {
      threads.emplace_back([&, i] {
        for (int k = 0; k < kPlansPerClient; ++k) {
          if (!thread_clients[static_cast<size_t>(i)]->Plan(request).ok()) failed.fetch_add(1);
        }
      });
    }
    for (std::thread& t : threads) t.join();
    state.SetIterationTime(std::chrono::duration<double>(Clock::now() - start).count());
    if (failed.load() > 0) {
      state.SkipWithError("a plan failed (queue too small?)");
      return;
    }
    plans += int64_t{clients} * kPlansPerClient;
  }
  state.counters["plans_per_s"] =
      benchmark::Counter(static_cast<double>(plans), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Throughput)
    ->ArgName("clients")
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace fitgrasp

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  const double in_process = fitgrasp::Median(fitgrasp::Samples(0));
  const double service = fitgrasp::Median(fitgrasp::Samples(1));
  if (!fitgrasp::Samples(0).empty() && !fitgrasp::Samples(1).empty()) {
    std::printf(
        "first grasp, median of %zu / %zu runs: in-process %.2f ms, through the service %.2f ms, "
        "service overhead %.2f ms\n",
        fitgrasp::Samples(0).size(), fitgrasp::Samples(1).size(), in_process * 1e3, service * 1e3,
        (service - in_process) * 1e3);
    std::printf("in-process planner's own clock: first grasp %.2f ms (scene preparation %.2f ms)\n",
                fitgrasp::Median(fitgrasp::Samples(4)) * 1e3,
                fitgrasp::Median(fitgrasp::Samples(5)) * 1e3);
    std::printf(
        "server side: arrival to first grasp %.2f ms (scene preparation %.2f ms), so "
        "transport and encoding %.2f ms\n",
        fitgrasp::Median(fitgrasp::Samples(2)) * 1e3, fitgrasp::Median(fitgrasp::Samples(3)) * 1e3,
        (service - fitgrasp::Median(fitgrasp::Samples(2))) * 1e3);
  }
  if (fitgrasp::ServerSlot() != nullptr) fitgrasp::ServerSlot()->Stop();
  return 0;
}
