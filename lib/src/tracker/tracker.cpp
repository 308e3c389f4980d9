#include "agtrack/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "agtrack/io/config.hpp"
#include "agtrack/setup/controller_setup.hpp"
#include "io/option_bindings.hpp"

namespace agtrack {

const char* toString(TrackerStatus s) {
  switch (s) {
    case TrackerStatus::kOk:
      return "ok";
    case TrackerStatus::kFallback:
      return "fallback";
    case TrackerStatus::kInvalidTime:
      return "invalid_time";
    case TrackerStatus::kInvalidPose:
      return "invalid_pose";
    case TrackerStatus::kInvalidTarget:
      return "invalid_target";
    case TrackerStatus::kStaleTarget:
      return "stale_target";
    case TrackerStatus::kInvalidCommand:
      return "invalid_command";
  }
  return "unknown";
}

ReferenceSample groundTrack(double t, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                            const Eigen::Vector3d& a, double heading_if_stopped,
                            double stop_speed_mps) {
  ReferenceSample s;
  s.t = t;
  s.x = p(0);
  s.y = p(1);
  s.z = p(2);
  s.v = std::hypot(v(0), v(1));
  if (s.v < stop_speed_mps || !(s.v > 0.0)) {
    s.theta = heading_if_stopped;
    s.w = 0.0;
  } else {
    s.theta = std::atan2(v(1), v(0));
    s.w = (v(0) * a(1) - v(1) * a(0)) / (s.v * s.v);
  }
  return s;
}

struct Tracker::Impl {
  std::optional<Config> config;       // set when the tracker owns its controller
  std::unique_ptr<Controller> owned;  // built from `config`
  Controller* controller = nullptr;   // owned.get() or the caller's
  TrackerSettings settings;
  const Reference* preview = nullptr;
  // State between steps: the context of the last accepted step, whose outcome the observer
  // learns at the next one.
  ControlContext ctx;
  bool observe_pending = false;
  bool any_step = false;
  double last_t = 0.0;
  bool any_target = false;
  double last_target_t = 0.0;
  Twist2 last_command = Twist2::Zero();
  int k = 0;

  void clear() {
    ctx = ControlContext();
    ctx.period = settings.period_s;
    ctx.preview_source = preview;
    observe_pending = any_step = any_target = false;
    last_t = last_target_t = 0.0;
    last_command.setZero();
    k = 0;
  }
};

namespace {

bool finite(const ReferenceSample& s) {
  return std::isfinite(s.t) && std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.theta) &&
         std::isfinite(s.v) && std::isfinite(s.w) && std::isfinite(s.z);
}

TrackerSettings settingsFromConfig(const Config& c) {
  TrackerSettings s;
  s.period_s = simulationOptions(c).period_s;
  const Eigen::Vector2d limits = robotLimitsFromConfig(c);
  s.v_max = limits(0);
  s.w_max = limits(1);
  return s;
}

}  // namespace

Tracker Tracker::fromFile(const std::string& path, const std::vector<std::string>& overrides) {
  Config c = Config::fromFile(path);
  for (const auto& o : overrides) c.set(o);
  return Tracker(c);
}

Tracker Tracker::fromIni(const std::string& text, const std::vector<std::string>& overrides,
                         const std::string& source) {
  Config c = Config::fromText(text, source);
  for (const auto& o : overrides) c.set(o);
  return Tracker(c);
}

Tracker::Tracker(const Config& config) : impl_(std::make_unique<Impl>()) {
  impl_->config = config;
  impl_->settings = settingsFromConfig(config);
  impl_->owned = buildController(config);
  impl_->controller = impl_->owned.get();
  impl_->clear();
}

Tracker::Tracker(Controller& controller, const TrackerSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  if (!(settings.period_s > 0.0) || !(settings.v_max > 0.0) || !(settings.w_max > 0.0)) {
    throw std::invalid_argument("Tracker: period_s, v_max and w_max must be positive");
  }
  impl_->settings = settings;
  impl_->controller = &controller;
  impl_->clear();
}

Tracker::Tracker(Tracker&&) noexcept = default;
Tracker& Tracker::operator=(Tracker&&) noexcept = default;
Tracker::~Tracker() = default;

void Tracker::reset() {
  Impl& m = *impl_;
  if (!m.config) throw std::logic_error("Tracker::reset: the tracker does not own its controller");
  m.owned = buildController(*m.config);
  m.controller = m.owned.get();
  m.clear();
}

void Tracker::setPreview(const Reference* trajectory) {
  impl_->preview = trajectory;
  impl_->ctx.preview_source = trajectory;
}

double Tracker::period() const { return impl_->settings.period_s; }

std::string Tracker::name() const { return impl_->controller->name(); }

TrackerOutput Tracker::step(const TrackerInput& in) {
  Impl& m = *impl_;
  TrackerOutput out;
  const auto reject = [&](TrackerStatus s) {
    out.status = s;
    m.observe_pending = false;  // the observer skips a period it has no data for
    m.last_command.setZero();
    return out;
  };
  if (!std::isfinite(in.t) || (m.any_step && !(in.t > m.last_t))) {
    return reject(TrackerStatus::kInvalidTime);
  }
  m.any_step = true;
  m.last_t = in.t;
  if (!in.pose.allFinite()) return reject(TrackerStatus::kInvalidPose);
  if (!finite(in.target)) return reject(TrackerStatus::kInvalidTarget);
  if (m.any_target && in.target.t < m.last_target_t) return reject(TrackerStatus::kStaleTarget);
  if (in.applied && !in.applied->allFinite()) return reject(TrackerStatus::kInvalidCommand);
  m.any_target = true;
  m.last_target_t = in.target.t;
  Pose2 pose = in.pose;
  if (std::abs(pose(2)) > kPi) pose(2) = wrapAngle(pose(2));
  if (m.k > 0) {
    const Twist2 applied =
        in.applied ? *in.applied
                   : Twist2(std::clamp(m.last_command(0), -m.settings.v_max, m.settings.v_max),
                            std::clamp(m.last_command(1), -m.settings.w_max, m.settings.w_max));
    // The observer's update for the previous period: what was applied, and where it led.
    if (m.observe_pending) m.controller->observe(m.ctx, applied, pose, in.target);
    m.ctx.last_command = applied;
  }
  m.ctx.k = m.k++;
  m.ctx.t = in.t;
  m.ctx.pose = pose;
  m.ctx.reference = in.target;
  out.command = m.controller->compute(m.ctx, out.diagnostics);
  if (!out.command.allFinite()) {
    out.command.setZero();
    return reject(TrackerStatus::kInvalidCommand);
  }
  out.status = out.diagnostics.fallback_rung > 0 ? TrackerStatus::kFallback : TrackerStatus::kOk;
  m.last_command = out.command;
  m.observe_pending = true;
  return out;
}

}  // namespace agtrack
