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

void addDisturbance(std::vector<OptionDef>& t) {
  append(t, disturbanceBindings());
  append(t, unmodeledDisturbanceBindings());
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
  append(t, uavBindings());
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
