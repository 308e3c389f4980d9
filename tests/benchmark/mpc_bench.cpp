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
// (MpcOptions::precondition; 0 = the plain reduced formulation, the design notes' baseline),
// gn (MpcOptions::gauss_newton_iterations).
//
// BM_PlainNloptStep is the in-run baseline: the same closed loop and the same cost (eq. 22 with
// the slack eliminated, the unicycle predicted by Euler steps against the previewed reference)
// written here as a textbook single-shooting NLopt problem: unknowns u_m over the horizon with box
// bounds, LD_SLSQP, forward-difference gradients, warm start from the shifted plan, the
// library's default tolerances. Its cost is checked against the library's MpcProblem at start.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <nlopt.hpp>
#include <vector>

#include "agtrack/model/tracking_error.hpp"
#include "agtrack/model/unicycle.hpp"
#include "agtrack/mpc/mpc.hpp"
#include "agtrack/mpc/problem.hpp"
#include "agtrack/reference/reference.hpp"

namespace agtrack {
namespace {

constexpr double kT = 0.02;
constexpr int kLoopSteps = 1000;

// The textbook baseline: plan U (2 x n) over the horizon, u_m = U_0.
class PlainNloptMpc {
 public:
  explicit PlainNloptMpc(const MpcOptions& o)
      : o_(o.resolved()), n_(o.horizon), opt_(nlopt::LD_SLSQP, static_cast<unsigned>(2 * n_)) {
    std::vector<double> lo(static_cast<size_t>(2 * n_)), hi(lo.size());
    for (int j = 0; j < n_; ++j) {
      for (int c = 0; c < 2; ++c) {
        lo[static_cast<size_t>(2 * j + c)] = o_.u_min(c);
        hi[static_cast<size_t>(2 * j + c)] = o_.u_max(c);
      }
    }
    opt_.set_lower_bounds(lo);
    opt_.set_upper_bounds(hi);
    opt_.set_min_objective(&PlainNloptMpc::objective, this);
    opt_.set_xtol_rel(o_.xtol_rel);
    opt_.set_ftol_rel(o_.ftol_rel);
    opt_.set_maxeval(1000);
    plan_.assign(lo.size(), 0.0);
  }
  void reset() { has_plan_ = false; }

  // eq. 22 with gamma eliminated, V times terminal_factor (position) at the last step.
  double cost(const double* U) const {
    double f = 0.0;
    Pose2 eta = in_.pose;
    Twist2 prev = in_.u_prev;
    for (int j = 0; j < n_; ++j) {
      const Twist2 u(U[2 * j], U[2 * j + 1]);
      eta = unicycleStep(eta, u, kT, Integration::kEuler);
      const Eigen::Vector3d e =
          referenceFrameError(eta, (*in_.preview)[static_cast<size_t>(j)].pose());
      Eigen::Matrix3d V = o_.V;
      if (j == n_ - 1) V.topLeftCorner<2, 2>() *= o_.terminal_factor;
      f += e.dot(V * e);
      const Twist2 du = u - prev;
      f += du.dot(o_.Y * du);
      Twist2 gamma = Twist2::Zero();
      for (int c = 0; c < 2; ++c) {
        if (du(c) > o_.du_max(c)) gamma(c) = (du(c) - o_.du_max(c)) / o_.c_max(c);
        if (du(c) < o_.du_min(c)) gamma(c) = (du(c) - o_.du_min(c)) / o_.c_min(c);
      }
      f += gamma.dot(o_.W * gamma);
      prev = u;
    }
    return f;
  }

  MpcResult step(const MpcInput& in) {
    in_ = in;
    evaluations_ = 0;
    if (has_plan_) {  // shift by one step, repeat the last input
      std::rotate(plan_.begin(), plan_.begin() + 2, plan_.end());
      plan_[plan_.size() - 2] = plan_[plan_.size() - 4];
      plan_[plan_.size() - 1] = plan_[plan_.size() - 3];
    } else {
      for (int j = 0; j < n_; ++j) {
        plan_[static_cast<size_t>(2 * j)] = in.reference.v;
        plan_[static_cast<size_t>(2 * j + 1)] = in.reference.w;
      }
    }
    MpcResult r;
    double f = 0.0;
    try {
      opt_.optimize(plan_, f);
    } catch (const std::exception&) {
      r.fallback_rung = kRungBestIterate;  // roundoff: NLopt keeps the best iterate
    }
    has_plan_ = true;
    r.u_m = Twist2(plan_[0], plan_[1]);
    r.summary.evaluations = evaluations_;
    return r;
  }

 private:
  static double objective(unsigned n, const double* x, double* grad, void* data) {
    auto* self = static_cast<PlainNloptMpc*>(data);
    ++self->evaluations_;
    const double f = self->cost(x);
    if (grad) {  // forward differences
      std::vector<double>& xp = self->scratch_;
      xp.assign(x, x + n);
      for (unsigned i = 0; i < n; ++i) {
        const double h = 1e-7 * std::max(1.0, std::abs(x[i]));
        xp[i] = x[i] + h;
        grad[i] = (self->cost(xp.data()) - f) / h;
        xp[i] = x[i];
      }
      self->evaluations_ += static_cast<int>(n);
    }
    return f;
  }

  MpcOptions o_;
  int n_;
  nlopt::opt opt_;
  MpcInput in_;
  std::vector<double> plan_, scratch_;
  bool has_plan_ = false;
  int evaluations_ = 0;
};

template <typename Mpc>
class TrackingLoop {
 public:
  TrackingLoop(const MpcOptions& o, bool offset_start)
      : options_(o), mpc_(make(o)), circle_(Pose2(0.0, 0.0, 0.0), 0.3, 0.3), offset_(offset_start) {
    restart();
  }
  static Mpc make(const MpcOptions& o) {
    if constexpr (std::is_same_v<Mpc, PlainNloptMpc>) {
      return Mpc(o);
    } else {
      return Mpc(o, kT);
    }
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
  Mpc mpc_;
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

template <typename Mpc>
void runLoop(benchmark::State& state, const MpcOptions& o, bool offset) {
  TrackingLoop<Mpc> loop(o, offset);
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

// Arguments: n, offset start.
void BM_PlainNloptStep(benchmark::State& state) {
  MpcOptions o;
  o.horizon = static_cast<int>(state.range(0));
  // The baseline's cost must be the library's (same plan, same input): checked once here.
  {
    const CircleReference circle(Pose2(0.0, 0.0, 0.0), 0.3, 0.3);
    std::vector<ReferenceSample> preview;
    circle.preview(0.0, kT, o.horizon, preview);
    MpcInput in;
    in.pose = Pose2(0.01, 0.02, 0.05);
    in.u_prev = Twist2(0.25, 0.2);
    in.reference = circle.at(0.0);
    in.preview = &preview;
    Eigen::Matrix2Xd U(2, o.horizon);
    for (int j = 0; j < o.horizon; ++j) U.col(j) = Twist2(0.3 + 0.07 * std::sin(j), 0.3 - 0.3 * j);
    MpcProblem library(o, kT);
    library.update(in.pose, in.reference, &preview, in.u_prev);
    PlainNloptMpc plain(o);
    plain.step(in);  // sets its input
    const double a = library.cost(U.data(), nullptr), b = plain.cost(U.data());
    if (std::abs(a - b) > 1e-9 * std::max(1.0, std::abs(a))) {
      state.SkipWithError("the baseline's cost differs from the library's");
      return;
    }
  }
  runLoop<PlainNloptMpc>(state, o, state.range(1) != 0);
}

void BM_MpcStep(benchmark::State& state) {
  MpcOptions o;
  o.model = state.range(0) == 0 ? MpcModel::kUnicycle : MpcModel::kPolar;
  o.horizon = static_cast<int>(state.range(1));
  o.algorithm = static_cast<MpcAlgorithm>(state.range(2));
  o.gradient = state.range(3) == 0 ? MpcGradient::kAnalytic : MpcGradient::kFiniteDifference;
  o.precondition = state.range(5) != 0;
  o.gauss_newton_iterations = static_cast<int>(state.range(6));
  runLoop<ModelPredictiveController>(state, o, state.range(4) != 0);
}

constexpr int kSlsqp = static_cast<int>(MpcAlgorithm::kSlsqp);
constexpr int kLbfgs = static_cast<int>(MpcAlgorithm::kLbfgs);
constexpr int kMma = static_cast<int>(MpcAlgorithm::kMma);

BENCHMARK(BM_PlainNloptStep)
    ->ArgNames({"n", "offset"})
    ->ArgsProduct({{20, 80}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

constexpr int kAuto = static_cast<int>(MpcAlgorithm::kAuto);

BENCHMARK(BM_MpcStep)
    ->ArgNames({"model", "n", "alg", "fd", "offset", "pre", "gn"})
    ->ArgsProduct({{0}, {10, 20, 40, 80, 160}, {kAuto}, {0}, {0, 1}, {1}, {20}})
    ->ArgsProduct({{0}, {20, 40}, {kSlsqp, kLbfgs}, {0}, {0, 1}, {0, 1}, {0, 2, 20}})
    ->ArgsProduct({{0, 1}, {10, 20, 40}, {kSlsqp, kLbfgs}, {0, 1}, {0}, {1}, {0}})
    ->ArgsProduct({{0}, {10, 20, 40}, {kSlsqp}, {0, 1}, {0}, {0}, {0}})
    ->Args({0, 20, kMma, 0, 0, 1, 0})
    ->Args({0, 20, kMma, 0, 0, 0, 0})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace agtrack
