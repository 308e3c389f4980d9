// Reading [mpc] from a Config.
#include "agtrack/control/mpc_controller.hpp"
#include "agtrack/sim/scenario.hpp"

namespace agtrack {

namespace {

template <typename E>
E pick(const std::string& value, std::initializer_list<std::pair<const char*, E>> table) {
  for (const auto& [name, e] : table) {
    if (value == name) return e;
  }
  throw std::logic_error("agtrack: unmapped choice '" + value + "'");  // registry and table agree
}

Eigen::Vector2d limitsOr(const Config& c, const char* key, double sign) {
  if (c.isSet("mpc", key)) return c.getVector("mpc", key);
  return sign * Eigen::Vector2d(c.getDouble("robot", "v_max"), c.getDouble("robot", "w_max"));
}

}  // namespace

MpcOptions mpcOptionsFromConfig(const Config& c) {
  MpcOptions o;
  const std::string get = "mpc";
  o.model = pick<MpcModel>(c.getString(get, "model"),
                           {{"unicycle", MpcModel::kUnicycle}, {"polar", MpcModel::kPolar}});
  o.horizon = c.getInt(get, "horizon");
  o.dt_pred = c.getDouble(get, "dt_pred_s");
  o.V = c.getMatrix(get, "v");
  o.terminal_factor = c.getDouble(get, "terminal_factor");
  o.Y = c.getMatrix(get, "y");
  o.W = c.getMatrix(get, "w");
  o.u_min = limitsOr(c, "u_min", -1.0);
  o.u_max = limitsOr(c, "u_max", 1.0);
  o.du_min = c.getVector(get, "du_min");
  o.du_max = c.getVector(get, "du_max");
  o.c_min = c.getVector(get, "c_min");
  o.c_max = c.getVector(get, "c_max");
  o.state_bounds = c.getBool(get, "state_bounds");
  o.p_min = c.getVector(get, "p_min");
  o.p_max = c.getVector(get, "p_max");
  o.formulation = pick<MpcFormulation>(
      c.getString(get, "formulation"),
      {{"reduced", MpcFormulation::kReduced}, {"literal", MpcFormulation::kLiteral}});
  o.algorithm =
      pick<MpcAlgorithm>(c.getString(get, "algorithm"), {{"slsqp", MpcAlgorithm::kSlsqp},
                                                         {"mma", MpcAlgorithm::kMma},
                                                         {"ccsaq", MpcAlgorithm::kCcsaq},
                                                         {"auglag", MpcAlgorithm::kAuglag},
                                                         {"lbfgs", MpcAlgorithm::kLbfgs}});
  o.precondition = c.getBool(get, "precondition");
  o.gradient = pick<MpcGradient>(c.getString(get, "gradient"),
                                 {{"analytic", MpcGradient::kAnalytic},
                                  {"finite_difference", MpcGradient::kFiniteDifference}});
  o.xtol_rel = c.getDouble(get, "xtol_rel");
  o.ftol_rel = c.getDouble(get, "ftol_rel");
  o.max_evaluations = c.getInt(get, "max_evaluations");
  o.max_solve_time_s = c.getDouble(get, "max_solve_time_s");
  o.warm_start = c.getBool(get, "warm_start");
  o.integration =
      pick<Integration>(c.getString(get, "integration"),
                        {{"euler", Integration::kEuler}, {"exact_arc", Integration::kExactArc}});
  try {
    o.validate(c.getDouble("simulation", "period_s"));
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
  return std::make_unique<MpcController>(mpcOptionsFromConfig(c),
                                         c.getDouble("simulation", "period_s"), preview);
}

}  // namespace agtrack
