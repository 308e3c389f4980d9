// Reading [mpc] from a Config.
#include "agtrack/control/mpc_controller.hpp"
#include "agtrack/setup/controller_setup.hpp"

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
  const std::string sec = "mpc";
  o.model = pick<MpcModel>(c.getString(sec, "model"),
                           {{"unicycle", MpcModel::kUnicycle}, {"polar", MpcModel::kPolar}});
  o.horizon = c.getInt(sec, "horizon");
  o.dt_pred = c.getDouble(sec, "dt_pred_s");
  o.V = c.getMatrix(sec, "v");
  o.terminal_factor = c.getDouble(sec, "terminal_factor");
  o.Y = c.getMatrix(sec, "y");
  o.W = c.getMatrix(sec, "w");
  o.u_min = limitsOr(c, "u_min", -1.0);
  o.u_max = limitsOr(c, "u_max", 1.0);
  o.du_min = c.getVector(sec, "du_min");
  o.du_max = c.getVector(sec, "du_max");
  o.c_min = c.getVector(sec, "c_min");
  o.c_max = c.getVector(sec, "c_max");
  o.state_bounds = c.getBool(sec, "state_bounds");
  o.p_min = c.getVector(sec, "p_min");
  o.p_max = c.getVector(sec, "p_max");
  o.formulation = pick<MpcFormulation>(
      c.getString(sec, "formulation"),
      {{"reduced", MpcFormulation::kReduced}, {"literal", MpcFormulation::kLiteral}});
  o.algorithm =
      pick<MpcAlgorithm>(c.getString(sec, "algorithm"), {{"auto", MpcAlgorithm::kAuto},
                                                         {"slsqp", MpcAlgorithm::kSlsqp},
                                                         {"mma", MpcAlgorithm::kMma},
                                                         {"ccsaq", MpcAlgorithm::kCcsaq},
                                                         {"auglag", MpcAlgorithm::kAuglag},
                                                         {"lbfgs", MpcAlgorithm::kLbfgs}});
  o.precondition = c.getBool(sec, "precondition");
  o.gradient = pick<MpcGradient>(c.getString(sec, "gradient"),
                                 {{"analytic", MpcGradient::kAnalytic},
                                  {"finite_difference", MpcGradient::kFiniteDifference}});
  o.xtol_rel = c.getDouble(sec, "xtol_rel");
  o.ftol_rel = c.getDouble(sec, "ftol_rel");
  o.max_evaluations = c.getInt(sec, "max_evaluations");
  o.max_solve_time_s = c.getDouble(sec, "max_solve_time_s");
  o.warm_start = c.getBool(sec, "warm_start");
  o.gauss_newton_iterations = c.getInt(sec, "gauss_newton_iterations");
  o.lag_tau_s = c.getDouble("controller", "assumed_lag_tau_s");
  o.integration =
      pick<Integration>(c.getString(sec, "integration"),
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
