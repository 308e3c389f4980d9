// Reading [mpc] from a Config.
#include "agtrack/control/mpc_controller.hpp"
#include "agtrack/setup/controller_setup.hpp"
#include "io/option_bindings.hpp"

namespace agtrack {

namespace {

Eigen::Vector2d limitsOr(const Config& c, const char* key, double sign) {
  if (c.isSet("mpc", key)) return c.getVector("mpc", key);
  return sign * robotLimitsFromConfig(c);
}

}  // namespace

Eigen::Vector2d robotLimitsFromConfig(const Config& c) {
  PlantOptions robot;  // the robot's limits only
  robotBindings().readOnly(c, {"v_max", "w_max"}, robot);
  return {robot.v_max, robot.w_max};
}

MpcOptions mpcOptionsFromConfig(const Config& c) {
  MpcOptions o;
  mpcBindings().read(c, o);
  o.u_min = limitsOr(c, "u_min", -1.0);
  o.u_max = limitsOr(c, "u_max", 1.0);
  o.lag_tau_s = controllerOptions(c).assumed_lag_tau_s;
  try {
    o.validate(simulationOptions(c).period_s);
  } catch (const std::invalid_argument& e) {
    // MpcOptions names its fields; the ini key of dt_pred carries its unit.
    std::string msg = e.what();
    const auto at = msg.find("mpc.dt_pred ");
    if (at != std::string::npos) msg.replace(at, 12, "mpc.dt_pred_s ");
    throw ConfigError(c.source() + ": " + msg);
  }
  return o;
}

std::unique_ptr<Controller> buildMpcController(const Config& c) {
  const PreviewMode preview =
      c.getString("mpc", "preview") == "full" ? PreviewMode::kFull : PreviewMode::kConstantTwist;
  return std::make_unique<MpcController>(mpcOptionsFromConfig(c), simulationOptions(c).period_s,
                                         preview);
}

}  // namespace agtrack
