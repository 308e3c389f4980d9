#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <thread>

#include "agtrack/io/run_output.hpp"
#include "agtrack/metrics/metrics.hpp"
#include "agtrack/model/tracking_error.hpp"
#include "agtrack/sim/closed_loop.hpp"
#include "agtrack/tracker.hpp"
#include "io/option_bindings.hpp"
#include "live.hpp"
#include "messages.hpp"
#include "zmq_link.hpp"

namespace agtrack::live {

namespace {

// The target sample from successive UAV positions (backward differences, eq. 2).
class TargetDifferencer {
 public:
  ReferenceSample update(const StampedPose& m, double t) {
    const Eigen::Vector3d p(m.pose(0), m.pose(1), m.z);
    Eigen::Vector3d v = Eigen::Vector3d::Zero(), a = Eigen::Vector3d::Zero();
    if (have_p_ && t > t_) {
      v = (p - p_) / (t - t_);
      if (have_v_) a = (v - v_) / (t - t_);
      have_v_ = true;
    }
    const ReferenceSample s = groundTrack(t, p, v, a, have_p_ ? heading_ : m.pose(2));
    p_ = p;
    v_ = v;
    t_ = t;
    heading_ = s.theta;
    have_p_ = true;
    return s;
  }

 private:
  bool have_p_ = false, have_v_ = false;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero();
  double t_ = 0.0, heading_ = 0.0;
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto i = static_cast<std::size_t>(std::llround(q * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(i), v.end());
  return v[i];
}

struct Counters {
  long pose = 0, target = 0, malformed = 0, stale = 0, out_of_order = 0;
  std::vector<double> latency_s;
};

// One input stream: the latest accepted message and the drop rules (stale, out of order).
struct Stream {
  ZmqSocket* sock;
  bool is_target;
  std::optional<StampedPose> last;
};

void drain(Stream& s, const LiveSettings& ls, Counters& c, double start) {
  (void)start;
  for (;;) {
    mrpt::serialization::CSerializable::Ptr obj;
    const auto r = s.sock->receive(obj, ls.max_message_bytes);
    if (r == ZmqSocket::Received::kNone) return;
    const double now = wallNow();
    const auto m = r == ZmqSocket::Received::kMalformed ? std::nullopt
                   : s.is_target                        ? targetFromObject(obj, ls.target_topic)
                                                        : poseFromObject(obj);
    if (!m || m->stamp_s > now + ls.timeout_s) {
      ++c.malformed;  // undecodable, wrong type or label, non-finite, or from the future
    } else if (now - m->stamp_s > ls.timeout_s) {
      ++c.stale;
    } else if (s.last && m->stamp_s <= s.last->stamp_s) {
      ++c.out_of_order;
    } else {
      s.last = m;
      ++(s.is_target ? c.target : c.pose);
      c.latency_s.push_back(now - m->stamp_s);
    }
  }
}

void sendCommand(ZmqSocket& pub, const Twist2& u) {
  mrpt::kinematics::CVehicleVelCmd_DiffDriven cmd;
  cmd.lin_vel = u(0);
  cmd.ang_vel = u(1);
  pub.send(cmd);
}

}  // namespace

int runController(const Config& config, const std::string& out_dir, const std::atomic<bool>& stop,
                  std::ostream& err) {
  const LiveSettings ls = liveSettingsFromConfig(config);
  Tracker tracker(config);
  const double T = tracker.period();
  const RunFolderLock folder(out_dir);  // creates out_dir
  const OutputOptions written = outputOptions(config);
  const bool record_timing = written.record_timing;
  // The usual run outputs (run.csv, run.rawlog, plots, metrics.json) from the controller's
  // view: the received pose stands for the robot's (unknown) true pose; the wall-clock
  // details of each period go to live.csv.
  RunOutputWriter outputs(out_dir, config.effectiveIni(), written.rawlog, written.plots);
  const std::string live_csv = (std::filesystem::path(out_dir) / "live.csv").string();
  std::ofstream csv(live_csv);
  if (!csv) throw std::runtime_error("cannot write " + live_csv);
  csv << "t,pose_x,pose_y,pose_theta,target_t,target_x,target_y,target_theta,target_v,target_w,"
         "pose_age_s,target_age_s,v,w,status,stopped,compute_s,position_error\n"
      << std::setprecision(9);
  ZmqContext ctx;
  ZmqSocket pose_sub(ctx, ZmqSocket::Kind::kSub, ls.pose_endpoint, false, ls.pose_topic);
  ZmqSocket target_sub(ctx, ZmqSocket::Kind::kSub, ls.target_endpoint, false, ls.target_topic);
  ZmqSocket cmd_pub(ctx, ZmqSocket::Kind::kPub, ls.command_endpoint, true, ls.command_topic);
  Stream streams[2] = {{&pose_sub, false, {}}, {&target_sub, true, {}}};
  Counters c;
  TargetDifferencer differ;
  double last_target_stamp = -1e300;
  ReferenceSample target;
  const double start = wallNow();
  long k = 0, steps = 0, misses = 0, stop_periods = 0, timeouts = 0;
  // Stopped until both inputs are fresh; the stop command goes out from the first period.
  bool stopped = true, gave_up = false;
  err << "agtrack: live: waiting for the pose on " << ls.pose_endpoint << " and the target on "
      << ls.target_endpoint << "\n";
  double err2 = 0.0;
  long err_n = 0;
  std::vector<double> compute_s;
  while (!stop) {
    const double tick = start + static_cast<double>(k) * T;
    for (double now = wallNow(); !stop; now = wallNow()) {
      for (auto& s : streams) drain(s, ls, c, start);
      if (now >= tick) break;
      waitReadable({&pose_sub, &target_sub},
                   std::chrono::microseconds(static_cast<long>((tick - now) * 1e6)));
    }
    if (stop) break;
    const double now = wallNow();
    if (now - tick > T) {  // woke too late: the periods missed are deadline misses
      const long behind = static_cast<long>(std::floor((now - start) / T)) - k;
      misses += behind;
      k += behind;
    }
    const double t = static_cast<double>(k) * T;
    const auto& pose = streams[0].last;
    const auto& tgt = streams[1].last;
    const double pose_age = pose ? now - pose->stamp_s : now - start;
    const double target_age = tgt ? now - tgt->stamp_s : now - start;
    if (tgt && tgt->stamp_s > last_target_stamp) {
      target = differ.update(*tgt, tgt->stamp_s - start);
      last_target_stamp = tgt->stamp_s;
    }
    TrackerOutput out;
    const double worst_age = std::max(pose_age, target_age);
    if (worst_age > ls.timeout_s) {
      out.command.setZero();
      ++stop_periods;
      if (!stopped) {
        ++timeouts;
        err << "agtrack: live: no fresh " << (pose_age > ls.timeout_s ? "pose" : "target")
            << " for " << std::setprecision(3) << worst_age << " s (timeout_s " << ls.timeout_s
            << "): stop command sent at t = " << t << " s\n";
      }
      stopped = true;
      if (worst_age > ls.give_up_s) gave_up = true;
    } else {
      if (stopped) err << "agtrack: live: pose and target fresh at t = " << t << " s: tracking\n";
      stopped = false;
      TrackerInput in;
      in.t = t;
      in.pose = pose->pose;
      in.target = target;
      out = tracker.step(in);
      const double e = positionError(in.pose, target.pose());
      err2 += e * e;
      ++err_n;
    }
    sendCommand(cmd_pub, out.command);
    const double sent = wallNow();
    compute_s.push_back(sent - now);
    if (sent > tick + T) ++misses;
    const Pose2 p = pose ? pose->pose : Pose2::Zero();
    StepRecord r;
    r.t = t;
    r.pose = r.odometry = r.measured = p;
    r.reference = target;
    r.reference_age_s = target_age;
    r.command = r.applied = out.command;
    if (pose && tgt) {
      r.error = referenceFrameError(p, target.pose());
      r.position_error = positionError(p, target.pose());
    }
    r.diagnostics = out.diagnostics;
    if (!record_timing) r.diagnostics.solve_time_s = 0.0;
    outputs.add(r);
    csv << t << ',' << p(0) << ',' << p(1) << ',' << p(2) << ',' << target.t << ',' << target.x
        << ',' << target.y << ',' << target.theta << ',' << target.v << ',' << target.w << ','
        << pose_age << ',' << target_age << ',' << out.command(0) << ',' << out.command(1) << ','
        << toString(out.status) << ',' << (stopped ? 1 : 0) << ',' << sent - now << ','
        << r.position_error << '\n';
    ++steps;
    ++k;
    if (gave_up) break;
  }
  sendCommand(cmd_pub, Twist2::Zero());  // leave the robot stopped
  Metrics m;
  m.add("steps", static_cast<double>(steps));
  m.add("period_s", T);
  m.add("deadline_misses", static_cast<double>(misses));
  m.add("stop_periods", static_cast<double>(stop_periods));
  m.add("timeouts", static_cast<double>(timeouts));
  m.add("gave_up", gave_up ? 1.0 : 0.0);
  m.add("messages_pose", static_cast<double>(c.pose));
  m.add("messages_target", static_cast<double>(c.target));
  m.add("dropped_malformed", static_cast<double>(c.malformed));
  m.add("dropped_stale", static_cast<double>(c.stale));
  m.add("dropped_out_of_order", static_cast<double>(c.out_of_order));
  m.add("dropped_total", static_cast<double>(c.malformed + c.stale + c.out_of_order));
  m.add("latency_p50_s", percentile(c.latency_s, 0.5));
  m.add("latency_p99_s", percentile(c.latency_s, 0.99));
  m.add("latency_max_s", percentile(c.latency_s, 1.0));
  m.add("compute_p99_s", percentile(compute_s, 0.99));
  m.add("rms_measured_error_m", err_n ? std::sqrt(err2 / static_cast<double>(err_n)) : 0.0);
  csv.close();
  if (!csv) throw std::runtime_error("cannot write " + live_csv);
  outputs.finish(m);
  err << "agtrack: live: " << steps << " periods, " << misses << " deadline misses, latency p99 "
      << std::setprecision(3) << m.get("latency_p99_s") * 1e3 << " ms, " << m.get("dropped_total")
      << " messages dropped" << (gave_up ? ", gave up" : "") << "\n";
  if (gave_up && (c.pose == 0 || c.target == 0)) {
    err << "agtrack: live: gave up after " << ls.give_up_s
        << " s without both a pose and a target (live.pose_endpoint " << ls.pose_endpoint
        << ", live.target_endpoint " << ls.target_endpoint << ")\n";
    return 1;
  }
  return 0;
}

}  // namespace agtrack::live
