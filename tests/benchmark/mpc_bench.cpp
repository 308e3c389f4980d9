// Solve time per MPC step in a warm-started tracking loop: circle v = 0.3 m/s, w = 0.3 rad/s,
// T = 0.02 s, plant = unicycleStep (Euler), start 2 cm / 0.05 rad off the reference. Each
// benchmark iteration is one control step; after 20 s the loop restarts. Counters give the
// per-step time of ModelPredictiveController::step in ms: wall (median_ms, p99_ms, max_ms) and
// thread CPU time (cpu_median_ms, cpu_p99_ms, cpu_max_ms; robust to other load on a shared
// machine), the mean number of cost evaluations and the number of steps that used a fallback.
//
// Arguments: model (0 unicycle, 1 polar), n, algorithm (MpcAlgorithm), gradient (0 analytic,
// 1 finite differences: the in-run baseline), start (0 near the reference, 1 offset start
// 0.14 m / 0.3 rad with the robot at rest: the start-up transient with active slack), pre
// (MpcOptions::precondition; 0 = the plain reduced formulation, the design notes' baseline).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

#include "agtrack/model/tracking_error.hpp"
#include "agtrack/model/unicycle.hpp"
#include "agtrack/mpc/mpc.hpp"
#include "agtrack/reference/reference.hpp"

namespace agtrack {
namespace {

constexpr double kT = 0.02;
constexpr int kLoopSteps = 1000;

class TrackingLoop {
 public:
  TrackingLoop(const MpcOptions& o, bool offset_start)
      : options_(o), mpc_(o, kT), circle_(Pose2(0.0, 0.0, 0.0), 0.3, 0.3), offset_(offset_start) {
    restart();
  }

  // One control step; returns the wall time of step() [s] and its thread CPU time in `cpu`.
  double step(double& cpu) {
    if (k_ == kLoopSteps) restart();
    MpcInput in;
    in.t = k_ * kT;
    in.reference = circle_.at(in.t);
    circle_.preview(in.t, options_.predictionPeriod(kT), options_.horizon, preview_);
    in.preview = &preview_;
    in.pose = pose_;
    in.u_prev = u_;
    const double cpu0 = threadCpuTime();
    const auto start = std::chrono::steady_clock::now();
    const MpcResult r = mpc_.step(in);
    const double dt =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    cpu = threadCpuTime() - cpu0;
    evaluations_ += r.summary.evaluations;
    fallbacks_ += r.fallback_rung != kRungSolved;
    u_ = r.u_m;
    pose_ = unicycleStep(pose_, u_, kT, Integration::kEuler);
    pose_(2) = wrapAngle(pose_(2));
    ++k_;
    return dt;
  }
  long evaluations() const { return evaluations_; }
  static double threadCpuTime() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
  long fallbacks() const { return fallbacks_; }

 private:
  void restart() {
    mpc_.reset();
    k_ = 0;
    const Pose2 p0 = circle_.at(0.0).pose();
    pose_ = offset_ ? Pose2(0.1, -0.1, 0.3) : Pose2(p0 + Pose2(0.0, 0.02, 0.05));
    u_ = offset_ ? Twist2::Zero() : Twist2(0.3, 0.3);
  }

  MpcOptions options_;
  ModelPredictiveController mpc_;
  CircleReference circle_;
  bool offset_;
  std::vector<ReferenceSample> preview_;
  Pose2 pose_;
  Twist2 u_;
  int k_ = 0;
  long evaluations_ = 0, fallbacks_ = 0;
};

double percentile(std::vector<double>& v, double q) {
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(i), v.end());
  return v[i];
}

void BM_MpcStep(benchmark::State& state) {
  MpcOptions o;
  o.model = state.range(0) == 0 ? MpcModel::kUnicycle : MpcModel::kPolar;
  o.horizon = static_cast<int>(state.range(1));
  o.algorithm = static_cast<MpcAlgorithm>(state.range(2));
  o.gradient = state.range(3) == 0 ? MpcGradient::kAnalytic : MpcGradient::kFiniteDifference;
  o.precondition = state.range(5) != 0;
  o.gauss_newton_iterations = static_cast<int>(state.range(6));
  TrackingLoop loop(o, state.range(4) != 0);
  std::vector<double> times, cpu_times;
  times.reserve(100000);
  cpu_times.reserve(100000);
  double cpu = 0.0;
  for (auto _ : state) {
    times.push_back(loop.step(cpu));
    cpu_times.push_back(cpu);
  }
  if (times.empty()) return;
  state.counters["cpu_median_ms"] = 1e3 * percentile(cpu_times, 0.5);
  state.counters["cpu_p99_ms"] = 1e3 * percentile(cpu_times, 0.99);
  state.counters["cpu_max_ms"] = 1e3 * *std::max_element(cpu_times.begin(), cpu_times.end());
  state.counters["median_ms"] = 1e3 * percentile(times, 0.5);
  state.counters["p99_ms"] = 1e3 * percentile(times, 0.99);
  state.counters["max_ms"] = 1e3 * *std::max_element(times.begin(), times.end());
  state.counters["evals"] = static_cast<double>(loop.evaluations()) / times.size();
  state.counters["fallbacks"] = static_cast<double>(loop.fallbacks());
}

constexpr int kSlsqp = static_cast<int>(MpcAlgorithm::kSlsqp);
constexpr int kLbfgs = static_cast<int>(MpcAlgorithm::kLbfgs);
constexpr int kMma = static_cast<int>(MpcAlgorithm::kMma);

BENCHMARK(BM_MpcStep)
    ->ArgNames({"model", "n", "alg", "fd", "offset", "pre", "gn"})
    ->ArgsProduct({{0}, {20, 40, 80}, {kSlsqp, kLbfgs}, {0}, {0, 1}, {0, 1}, {0, 2, 4}})
    ->ArgsProduct({{0, 1}, {10, 20, 40}, {kSlsqp, kLbfgs}, {0, 1}, {0}, {1}, {0}})
    ->ArgsProduct({{0}, {10, 20, 40}, {kSlsqp}, {0, 1}, {0}, {0}, {0}})
    ->Args({0, 20, kMma, 0, 0, 1, 0})
    ->Args({0, 20, kMma, 0, 0, 0, 0})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace agtrack
