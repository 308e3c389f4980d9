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

OptionDef choice(const char* s, const char* k, const char* def, const char* help,
                 std::vector<std::string> choices) {
  OptionDef d = base(s, k, OptionKind::kChoice, def, help);
  d.choices = std::move(choices);
  return d;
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
  append(t, referenceBindings());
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
