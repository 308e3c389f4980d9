// Embeds the agtrack tracker in a program of its own: 10 s of tracking a target that drives a
// circle, with a trivial robot model (an exact unicycle whose wheels slip by 5 % and whose
// gyro is biased). Prints the tracking error; exits 1 if tracking failed.
#include <agtrack/tracker.hpp>
#include <cmath>
#include <cstdio>
#include <exception>

namespace {

// The target: a circle of radius 0.8 m at 0.08 m/s, as the UAV would broadcast it.
agtrack::ReferenceSample target(double t) {
  const double v = 0.08, w = 0.1, r = v / w;
  agtrack::ReferenceSample s;
  s.t = t;
  s.x = r * std::sin(w * t);
  s.y = r * (1.0 - std::cos(w * t));
  s.theta = w * t;
  s.v = v;
  s.w = w;
  return s;
}

// The robot: moves along an arc at 95 % of the commanded speed, turning 0.02 rad/s too fast.
agtrack::Pose2 move(const agtrack::Pose2& p, const agtrack::Twist2& u, double dt) {
  const double v = 0.95 * u(0), w = u(1) + 0.02;
  if (std::abs(w) < 1e-9) {
    return {p(0) + v * dt * std::cos(p(2)), p(1) + v * dt * std::sin(p(2)), p(2)};
  }
  return {p(0) + v / w * (std::sin(p(2) + w * dt) - std::sin(p(2))),
          p(1) - v / w * (std::cos(p(2) + w * dt) - std::cos(p(2))), p(2) + w * dt};
}

const char* kConfig = R"(
[simulation]
period_s = 0.02
[robot]
v_max = 0.7
w_max = 3.14159
[controller]
type = mpc
[mpc]
horizon = 20
preview = constant_twist   // only the received target state is known
[observer]
enabled = false
)";

}  // namespace

int main() {
  try {
    agtrack::Tracker tracker = agtrack::Tracker::fromIni(kConfig, {}, "<embed example>");
    agtrack::Pose2 pose(0.4, 0.1, 0.0);
    agtrack::TrackerInput in;
    double sum2 = 0.0, error = 0.0;
    int n_late = 0, rejected = 0;
    const int steps = static_cast<int>(std::lround(10.0 / tracker.period()));
    for (int k = 0; k < steps; ++k) {
      in.t = k * tracker.period();
      in.pose = pose;
      in.target = target(in.t);
      const agtrack::TrackerOutput out = tracker.step(in);
      if (!agtrack::accepted(out.status)) ++rejected;
      pose = move(pose, out.command, tracker.period());
      in.applied = out.command;  // this robot executes what it is told (within the limits)
      const agtrack::ReferenceSample r = target(in.t + tracker.period());
      error = std::hypot(pose(0) - r.x, pose(1) - r.y);
      if (in.t >= 5.0) {
        sum2 += error * error;
        ++n_late;
      }
    }
    const double rms = std::sqrt(sum2 / n_late);
    std::printf(
        "%s: %d steps, %d rejected; tracking error after 10 s: %.4f m "
        "(rms over 5-10 s: %.4f m)\n",
        tracker.name().c_str(), steps, rejected, error, rms);
    return std::isfinite(rms) && rms < 0.05 && rejected == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "embed: %s\n", e.what());
    return 2;
  }
}
