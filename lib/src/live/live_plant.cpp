#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>

#include <cmath>
#include <iomanip>

#include "agtrack/io/run_output.hpp"
#include "agtrack/metrics/metrics.hpp"
#include "agtrack/sim/scenario.hpp"
#include "io/option_bindings.hpp"
#include "live.hpp"
#include "messages.hpp"
#include "zmq_link.hpp"

namespace agtrack::live {

namespace {

struct PlantStopped {};

// The controller as the plant sees it: at each period's wall-clock tick it publishes the
// measured pose and the received target, and returns the latest command that arrived.
class RemoteController : public Controller {
 public:
  RemoteController(const LiveSettings& ls, const ZmqContext& ctx, double period,
                   const std::atomic<bool>& stop)
      : ls_(ls),
        pose_pub_(ctx, ZmqSocket::Kind::kPub, ls.pose_endpoint, true, ls.pose_topic),
        target_pub_(ctx, ZmqSocket::Kind::kPub, ls.target_endpoint, true, ls.target_topic),
        cmd_sub_(ctx, ZmqSocket::Kind::kSub, ls.command_endpoint, false, ls.command_topic),
        period_(period),
        stop_(stop),
        start_(wallNow()) {}

  Twist2 compute(const ControlContext& c, ControlDiagnostics&) override {
    const double tick = start_ + static_cast<double>(k_++) * period_;
    for (double now = wallNow(); now < tick && !stop_; now = wallNow()) {
      drain();
      waitReadable({&cmd_sub_}, std::chrono::microseconds(static_cast<long>((tick - now) * 1e6)));
    }
    if (stop_) throw PlantStopped{};
    drain();
    mrpt::obs::CObservationOdometry odo;
    odo.sensorLabel = ls_.pose_topic;
    odo.timestamp = mrpt::Clock::now();
    odo.odometry = mrpt::poses::CPose2D(c.pose(0), c.pose(1), c.pose(2));
    pose_pub_.send(odo);
    mrpt::obs::CObservationRobotPose uav;
    uav.sensorLabel = ls_.target_topic;
    uav.timestamp = mrpt::Clock::fromDouble(start_ + c.reference.t);
    uav.pose.mean = mrpt::poses::CPose3D(c.reference.x, c.reference.y, c.reference.z,
                                         c.reference.theta, 0.0, 0.0);
    target_pub_.send(uav);
    return command_;
  }
  std::string name() const override { return "remote"; }
  long commands() const { return commands_; }
  long dropped() const { return dropped_; }

 private:
  void drain() {
    for (;;) {
      mrpt::serialization::CSerializable::Ptr obj;
      const auto r = cmd_sub_.receive(obj, ls_.max_message_bytes);
      if (r == ZmqSocket::Received::kNone) return;
      const auto u = r == ZmqSocket::Received::kObject ? commandFromObject(obj) : std::nullopt;
      if (u) {
        command_ = *u;
        ++commands_;
      } else {
        ++dropped_;
      }
    }
  }

  LiveSettings ls_;
  ZmqSocket pose_pub_, target_pub_, cmd_sub_;
  double period_;
  const std::atomic<bool>& stop_;
  double start_;
  long k_ = 0, commands_ = 0, dropped_ = 0;
  Twist2 command_ = Twist2::Zero();
};

}  // namespace

int runPlant(const Config& config, const std::string& out_dir, const std::atomic<bool>& stop,
             std::ostream& err) {
  const LiveSettings ls = liveSettingsFromConfig(config);
  Scenario s = buildScenario(config);
  DiffDrivePlant plant(s.plant, s.loop.period_s);
  const RunFolderLock folder(out_dir);
  const OutputOptions written = outputOptions(config);
  RunOutputWriter outputs(out_dir, config.effectiveIni(), written.rawlog, written.plots);
  TrackingMetricsAccumulator tracking(s.loop.period_s, s.steady_state_start_s);
  ZmqContext ctx;
  RemoteController remote(ls, ctx, s.loop.period_s, stop);
  long steps = 0;
  try {
    runClosedLoop(s.loop, *s.reference, remote, plant, [&](const StepRecord& step) {
      StepRecord r = step;
      r.diagnostics.solve_time_s = 0.0;
      tracking.add(r);
      outputs.add(r);
      ++steps;
    });
  } catch (const PlantStopped&) {
    err << "agtrack: plant: stopped after " << steps << " periods\n";
  }
  // Stopped before the steady-state window began: its metrics are undefined and left out.
  Metrics m;
  const Metrics all = tracking.finish();
  for (const auto& [name, value] : all.values()) {
    if (std::isfinite(value)) m.add(name, value);
  }
  if (steps * s.loop.period_s <= s.steady_state_start_s) {
    err << "agtrack: plant: stopped before metrics.steady_state_start_s = "
        << s.steady_state_start_s << " s: no steady-state metrics\n";
  }
  m.add("commands_received", static_cast<double>(remote.commands()));
  m.add("dropped_malformed", static_cast<double>(remote.dropped()));
  outputs.finish(m);
  err << "agtrack: plant: " << steps << " periods, " << remote.commands()
      << " commands received, rms position error " << std::setprecision(4)
      << m.get("rms_position_error_m") * 1e3 << " mm\n";
  return 0;
}

}  // namespace agtrack::live
