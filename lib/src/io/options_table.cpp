#include "options_table.hpp"

#include <cctype>
#include <string>

#include "io/option_bindings.hpp"

namespace agtrack {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The rows of the options bound to a struct (io/option_bindings.cpp), defaults from the struct.
template <class S>
void append(std::vector<OptionDef>& t, const OptionBindings<S>& bindings) {
  for (OptionDef& d : bindings.definitions()) t.push_back(std::move(d));
}

OptionDef base(const char* s, const char* k, OptionKind kind, const char* def, const char* help) {
  return optionRow(s, k, kind, def, help);
}

OptionDef number(const char* s, const char* k, const char* def, const char* help, double lo = -kInf,
                 double hi = kInf, bool lo_exclusive = false) {
  OptionDef d = base(s, k, OptionKind::kDouble, def, help);
  d.min = lo;
  d.max = hi;
  d.min_exclusive = lo_exclusive;
  return d;
}

// A number > 0 and at most `hi`.
OptionDef positive(const char* s, const char* k, const char* def, const char* help, double hi) {
  return number(s, k, def, help, 0.0, hi, true);
}

OptionDef boolean(const char* s, const char* k, const char* def, const char* help) {
  return base(s, k, OptionKind::kBool, def, help);
}

OptionDef choice(const char* s, const char* k, const char* def, const char* help,
                 std::vector<std::string> choices) {
  OptionDef d = base(s, k, OptionKind::kChoice, def, help);
  d.choices = std::move(choices);
  return d;
}

void addRecordedReference(std::vector<OptionDef>& t) {
  OptionDef file = base("reference", "file", OptionKind::kString, "",
                        "recorded path (rawlog, text); relative to the config file's folder");
  file.optional = true;
  t.push_back(file);
  OptionDef label = base("reference", "label", OptionKind::kString, "",
                         "rawlog sensor label of the pose stream (\"\" = SF odometry, or the only "
                         "stream); a run's own run.rawlog: UAV_POSE");
  label.optional = true;
  t.push_back(label);
  t.push_back(number("reference", "text_rate_hz", "0",
                     "sample rate of text rows without time ('x y phi', 'x y z yaw pitch roll') "
                     "[Hz] (0 = rows carry t)",
                     0, 1e4));
  t.push_back(number("reference", "rawlog_rate_hz", "0",
                     "SF rawlogs: odometry actions per second, timing actions without a "
                     "timestamp (over their frame's observation time) [Hz] (0 = observation time)",
                     0, 1e4));
  t.push_back(positive("reference", "max_gap_s", "2",
                       "largest time step allowed between entries [s]", 3600));
  t.push_back(number(
      "reference", "smoothing_s", "0",
      "std. deviation of the Gaussian smoothing of recorded positions [s] (0 = none)", 0, 60));
  t.push_back(number("reference", "stop_speed_mps", "0.02",
                     "below this speed a recorded or UAV path counts as stopped: the heading is "
                     "held and w_r = 0 [m/s]",
                     0, 10));
  t.push_back(boolean("reference", "translate_to_start", "false",
                      "shift a recorded path so it starts at (x0, y0)"));
  t.push_back(boolean("reference", "retime_to_limits", "false",
                      "slow a recorded path down uniformly until it respects the robot limits"));
}

void addBroadcast(std::vector<OptionDef>& t) {
  t.push_back(number("reference", "broadcast_rate_hz", "0",
                     "rate at which the AMR receives the UAV state [Hz] (0 = every step)", 0, 1e4));
  t.push_back(
      number("reference", "broadcast_latency_s", "0", "age of a received UAV state [s]", 0, 10));
  t.push_back(boolean("reference", "extrapolate", "true",
                      "predict a received state forward to the current time (eq. 2)"));
}

void addReference(std::vector<OptionDef>& t) {
  t.push_back(choice("reference", "type", "circle",
                     "trajectory generator, or a recorded path (rawlog, text)",
                     {"circle", "lemniscate", "line", "s_curve", "rawlog", "text", "quadrotor"}));
  t.push_back(number("reference", "x0", "0", "start x [m] (circle, line, s_curve)",
                     -kMaxOptionCoordinate, kMaxOptionCoordinate));
  t.push_back(number("reference", "y0", "0", "start y [m] (circle, line, s_curve)",
                     -kMaxOptionCoordinate, kMaxOptionCoordinate));
  t.push_back(number("reference", "theta0_deg", "0", "start heading [deg] (circle, line, s_curve)",
                     -360, 360));
  t.push_back(
      number("reference", "v", "0.08", "speed v_r [m/s] (circle, line; s_curve mean)", -100, 100));
  t.push_back(number("reference", "w", "0.1", "turn rate w_r [rad/s] (circle)", -100, 100));
  t.push_back(number("reference", "lemniscate_half_width_m", "1.0",
                     "half width of the figure-8 [m]", 1e-3, 1e6));
  t.push_back(
      number("reference", "lemniscate_period_s", "60", "time for one figure-8 [s]", 0.1, 1e6));
  t.push_back(number("reference", "lemniscate_rotation_deg", "0", "rotation of the figure-8 [deg]",
                     -360, 360));
  t.push_back(number("reference", "lemniscate_center_x", "0", "figure-8 centre x [m]",
                     -kMaxOptionCoordinate, kMaxOptionCoordinate));
  t.push_back(number("reference", "lemniscate_center_y", "0", "figure-8 centre y [m]",
                     -kMaxOptionCoordinate, kMaxOptionCoordinate));
  t.push_back(
      number("reference", "s_curve_dv", "0.05", "speed oscillation amplitude [m/s]", 0, 100));
  t.push_back(number("reference", "s_curve_speed_period_s", "20", "speed oscillation period [s]",
                     0.1, 1e6));
  t.push_back(number("reference", "s_curve_amplitude_m", "0.5", "lateral amplitude [m]", 0, 1e6));
  t.push_back(
      number("reference", "s_curve_wavelength_m", "4", "wavelength along the path [m]", 1e-2, 1e7));
  addRecordedReference(t);
  addBroadcast(t);
}

OptionDef vec(const char* s, const char* k, const char* def, const char* help, int n,
              bool optional = false) {
  OptionDef d = base(s, k, OptionKind::kVector, def, help);
  d.rows = n;
  d.optional = optional;
  return d;
}

OptionDef mat(const char* s, const char* k, const char* def, const char* help, int r, int c,
              bool optional = false) {
  OptionDef d = base(s, k, OptionKind::kMatrix, def, help);
  d.rows = r;
  d.cols = c;
  d.optional = optional;
  return d;
}

void addDisturbance(std::vector<OptionDef>& t) {
  append(t, disturbanceBindings());
  append(t, unmodeledDisturbanceBindings());
}

void addUavMission(std::vector<OptionDef>& t) {
  t.push_back(choice("uav", "mission", "circle",
                     "flight after take-off and hover: circle, figure8, waypoints or hover",
                     {"circle", "figure8", "waypoints", "hover"}));
  t.push_back(number("uav", "altitude_m", "1.5", "flight altitude [m]", 1e-2, 1000));
  t.push_back(number("uav", "climb_rate_mps", "0.5", "take-off climb speed [m/s]", 1e-2, 100));
  t.push_back(number("uav", "hover_s", "3", "hover at altitude before the pattern [s]", 0, 1e5));
  t.push_back(number("uav", "center_x", "0", "circle / figure-8 centre x [m]",
                     -kMaxOptionCoordinate, kMaxOptionCoordinate));
  t.push_back(number("uav", "center_y", "0.8", "circle / figure-8 centre y [m]",
                     -kMaxOptionCoordinate, kMaxOptionCoordinate));
  t.push_back(number("uav", "radius_m", "0.8", "circle radius [m]", 1e-2, 1e6));
  t.push_back(
      number("uav", "speed_mps", "0.3", "circle speed / waypoint cruise speed [m/s]", 1e-2, 100));
  t.push_back(number("uav", "laps", "10", "circle / figure-8 laps", 1e-2, 1e4));
  t.push_back(
      number("uav", "max_accel_mps2", "0.5", "set-point acceleration bound [m/s^2]", 1e-2, 100));
  t.push_back(number("uav", "half_width_m", "1.0", "figure-8 half width [m]", 1e-2, 1e6));
  t.push_back(number("uav", "period_s", "30", "figure-8 period [s]", 0.1, 1e6));
  OptionDef wp = mat("uav", "waypoints", "[1 0 1.5; 1 1 1.5; 0 1 1.5; 0 0 1.5]",
                     "waypoints, one row x y z [m] each", 0, 3);
  wp.min = -kMaxOptionCoordinate;
  wp.max = kMaxOptionCoordinate;
  t.push_back(wp);
  t.push_back(number("uav", "dwell_s", "0", "hover at each waypoint [s]", 0, 1e5));
}

void addUavAirframe(std::vector<OptionDef>& t) {
  t.push_back(number("uav", "mass_kg", "1.2", "quadrotor mass [kg]", 1e-2, 1000));
  t.push_back(
      number("uav", "max_tilt_deg", "25", "tilt limit of the attitude set point [deg]", 1, 80));
  t.push_back(
      number("uav", "integration_rate_hz", "500", "RK4 rate of the flight model [Hz]", 10, 1e4));
  t.push_back(number("uav", "output_rate_hz", "50",
                     "rate of the logged flight, the reference samples [Hz] (divides the "
                     "integration rate)",
                     1, 1000));
  t.push_back(
      choice("uav", "yaw", "fixed", "yaw: fixed (0) or face_travel", {"fixed", "face_travel"}));
  t.push_back(mat("uav", "wind_amplitude_n", "[0 0 0]",
                  "harmonic wind force amplitudes [N]: one row x y z per harmonic", 0, 3));
  t.back().min = -100;
  t.back().max = 100;
  t.push_back(vec("uav", "wind_omega_radps", "[0.5]",
                  "harmonic wind frequencies [rad/s], one per row of wind_amplitude_n", 0));
  t.back().min = 0;
  t.back().max = 1e4;
  t.push_back(vec("uav", "wind_noise_std_n", "[0 0 0]", "white wind force std per axis [N]", 3));
  t.back().min = 0;
  t.back().max = 100;
}

// Live mode (agtrack live / agtrack plant): ZeroMQ endpoints, topics and the link's safety.
void addLive(std::vector<OptionDef>& t) {
  auto endpoint = [&](const char* k, const char* def, const char* help) {
    t.push_back(base("live", k, OptionKind::kString, def, help));
  };
  endpoint("pose_endpoint", "127.0.0.1:5601",
           "HOST:PORT (TCP) of the AMR pose stream (the plant binds a PUB, live connects a SUB)");
  endpoint("target_endpoint", "127.0.0.1:5602",
           "HOST:PORT (TCP) of the UAV state stream (the plant binds a PUB, live connects a SUB)");
  endpoint("command_endpoint", "127.0.0.1:5603",
           "HOST:PORT (TCP) of the velocity commands (live binds a PUB, the plant connects a SUB)");
  endpoint("pose_topic", "AMR_POSE", "topic frame of the pose messages (1-64 printable chars)");
  endpoint("target_topic", "UAV_POSE",
           "topic frame of the UAV state messages; also their required sensorLabel");
  endpoint("command_topic", "CMD_VEL", "topic frame of the command messages");
  t.push_back(positive("live", "timeout_s", "0.25",
                       "no fresh pose or target for this long: send the stop command [s]", 60));
  t.push_back(positive("live", "give_up_s", "5",
                       "no fresh pose or target for this long: exit [s] (>= timeout_s)", 3600));
  t.push_back(positive("live", "max_message_bytes", "65536",
                       "larger messages are dropped as malformed [bytes]", 16777216));
}

}  // namespace

std::vector<OptionDef> buildOptionTable() {
  std::vector<OptionDef> t;
  append(t, simulationBindings());
  append(t, robotBindings());
  addReference(t);
  addUavMission(t);
  addUavAirframe(t);
  append(t, controllerBindings());
  append(t, kanayamaBindings());
  append(t, mpcBindings());
  addDisturbance(t);
  append(t, observerBindings());
  append(t, estimatorBindings());
  append(t, metricsBindings());
  append(t, outputBindings());
  addLive(t);
  return t;
}

}  // namespace agtrack
