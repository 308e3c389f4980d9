#include "io/option_bindings.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace agtrack {

namespace {

OptionDef unboundRow(const char* key, OptionKind kind, const char* def, const char* help) {
  return optionRow("", key, kind, def, help);
}

// The bindings `Make` builds, built once.
template <auto Make>
const auto& once() {
  static const auto kBindings = Make();
  return kBindings;
}

// The harmonic blocks of a section, one row (or two, for Z_i) per block in each key: the
// plant's nominal blocks in [disturbance] and the observer's own model in [observer]. Read by
// setup/harmonic_blocks.cpp. `plant` adds the initial states zeta0 and makes m required.
template <class S>
void addHarmonicBlockRows(OptionBindings<S>& b, bool plant) {
  const std::string when = plant ? "" : "model = own: ";
  auto list = [&](const char* key, OptionKind kind, double lo, double hi, const std::string& help) {
    OptionDef d = unboundRow(key, kind, "", "");
    d.help = when + help;
    d.cols = kind == OptionKind::kMatrix ? 2 : 0;
    d.optional = true;
    d.min = lo;
    d.max = hi;
    b.unbound(d);
  };
  list("freq_radps", OptionKind::kVector, 0, 1e4,
       "frequency of each harmonic block [rad/s] (or give z)");
  list("decay_per_s", OptionKind::kVector, 0, plant ? 1e3 : 1e4,
       "envelope decay rate of each block [1/s], with freq_radps (empty: 0)");
  list("z", OptionKind::kMatrix, -10, 10,
       std::string("the 2x2 transitions Z_i stacked (2N x 2), instead of freq_radps") +
           (plant ? " (eq. 14)" : ""));
  list("m", OptionKind::kMatrix, -1e3, 1e3,
       plant ? "output rows M_i (eq. 14), one per block (required with z or freq_radps)"
             : "output rows M_i, one per block (empty: [1 0])");
  if (plant) {
    list("zeta0", OptionKind::kMatrix, -1e3, 1e3,
         "initial states zeta_i(0), one row per block (empty: [0.05 0] each)");
  }
}

OptionBindings<PlantOptions> makeRobotBindings() {
  using O = PlantOptions;
  OptionBindings<O> b("robot");
  auto start = [&](const char* key, const char* def, const char* help, double limit) {
    OptionDef d = unboundRow(key, OptionKind::kDouble, def, help);
    d.min = -limit;
    d.max = limit;
    b.unbound(d);
  };
  start("x0", "0.4", "initial x [m]", kMaxOptionCoordinate);
  start("y0", "0.1", "initial y [m]", kMaxOptionCoordinate);
  start("theta0_deg", "0", "initial heading [deg]", 360);
  b.number("v_max", &O::v_max, 1e-3, 100, "linear speed limit |v| [m/s] (QBot 2: 0.7)");
  b.number("w_max", &O::w_max, 1e-3, 100, "turn rate limit |w| [rad/s] (QBot 2: pi)");
  OptionDef a_max =
      unboundRow("a_max", OptionKind::kDouble, "1.0",
                 "acceleration the robot can follow [m/s^2] (reference feasibility check)");
  a_max.min = 1e-3;
  a_max.max = 1000;
  b.unbound(a_max);
  b.number("delay_s", &O::delay_s, 0, 10,
           "transport delay of velocity commands [s] (0.5 ms resolution)");
  b.number("lag_tau_s", &O::lag_tau_s, 0, 10,
           "time constant of the first-order velocity response [s] (0 = none)");
  b.boolean("odometry_noise", &O::odometry_noise,
            "random walk of the true pose away from odometry (wheel slip)");
  b.number("noise_xy_std_m_per_sqrt_s", &O::xy_std_m_per_sqrt_s, 0, 10,
           "position random-walk intensity, world x and y [m/sqrt(s)]");
  b.number("noise_phi_std_rad_per_sqrt_s", &O::phi_std_rad_per_sqrt_s, 0, 10,
           "heading random-walk intensity [rad/sqrt(s)]");
  b.number("noise_xy_bias_mps", &O::xy_bias_mps, -10, 10, "position drift, world x and y [m/s]");
  b.number("noise_phi_bias_radps", &O::phi_bias_radps, -10, 10, "heading drift [rad/s]");
  return b;
}

OptionBindings<MpcOptions> makeMpcBindings() {
  using O = MpcOptions;
  OptionBindings<O> b("mpc");
  b.choice("model", &O::model, {{"unicycle", MpcModel::kUnicycle}, {"polar", MpcModel::kPolar}},
           "prediction model: unicycle (eq. 1 vs the previewed reference) or polar "
           "(the paper's eqs. 20-21, alpha frozen; for reproduction)");
  b.integer("horizon", &O::horizon, 1, O::kMaxHorizon,
            "prediction horizon n [steps]; above 50 only with algorithm lbfgs");
  b.number("dt_pred_s", &O::dt_pred, 0, 1,
           "prediction period [s]; 0 = the control period; else a multiple of it");
  OptionDef preview = unboundRow("preview", OptionKind::kChoice, "full",
                                 "reference over the horizon: full (known future) or "
                                 "constant_twist (eq. 2 from the received state)");
  preview.choices = {"full", "constant_twist"};
  b.unbound(preview);
  b.matrix("v", &O::V, -1e6, 1e6, "V of eq. 22 on [e_long e_lat e_theta] (polar: [e theta_e -])");
  b.number("terminal_factor", &O::terminal_factor, 0, 1e4,
           "multiplies the position part of V at the last step (not the heading)");
  b.matrix("y", &O::Y, -1e6, 1e6, "Y of eq. 22 on the input increments du");
  b.matrix("w", &O::W, -1e6, 1e6, "W of eq. 22 on the relaxing factor gamma");
  for (const auto& [key, help] :
       {std::pair{"u_min", "lower bound of u_m [m/s rad/s] (empty: -robot limits)"},
        std::pair{"u_max", "upper bound of u_m [m/s rad/s] (empty: robot limits)"}}) {
    OptionDef u = unboundRow(key, OptionKind::kVector, "", help);
    u.rows = 2;
    u.optional = true;
    u.min = -100;
    u.max = 100;
    b.unbound(u);
  }
  b.matrix("du_min", &O::du_min, -100, 100, "lower bound of du per prediction step");
  b.matrix("du_max", &O::du_max, -100, 100, "upper bound of du per prediction step");
  b.matrix("c_min", &O::c_min, -100, 100, "relaxing-factor gain c_min (< 0, eq. 23)");
  b.matrix("c_max", &O::c_max, -100, 100, "relaxing-factor gain c_max (> 0, eq. 23)");
  b.boolean("state_bounds", &O::state_bounds, "bound the predicted error state");
  b.matrix("p_min", &O::p_min, -kMaxOptionCoordinate, kMaxOptionCoordinate,
           "lower state bound (with state_bounds)");
  b.matrix("p_max", &O::p_max, -kMaxOptionCoordinate, kMaxOptionCoordinate,
           "upper state bound (with state_bounds)");
  b.choice("formulation", &O::formulation,
           {{"reduced", MpcFormulation::kReduced}, {"literal", MpcFormulation::kLiteral}},
           "reduced (u_m unknowns, gamma eliminated) or literal (du and gamma, eqs. "
           "29-31); same optimum");
  b.choice("algorithm", &O::algorithm,
           {{"auto", MpcAlgorithm::kAuto},
            {"slsqp", MpcAlgorithm::kSlsqp},
            {"mma", MpcAlgorithm::kMma},
            {"ccsaq", MpcAlgorithm::kCcsaq},
            {"auglag", MpcAlgorithm::kAuglag},
            {"lbfgs", MpcAlgorithm::kLbfgs}},
           "NLopt algorithm; auto = lbfgs for the reduced unicycle problem without "
           "state bounds (after the Gauss-Newton steps), else slsqp");
  b.boolean("precondition", &O::precondition,
            "reduced form: solve in Gauss-Newton-scaled coordinates");
  b.choice(
      "gradient", &O::gradient,
      {{"analytic", MpcGradient::kAnalytic}, {"finite_difference", MpcGradient::kFiniteDifference}},
      "analytic (adjoint) or finite_difference (benchmark baseline)");
  b.number("xtol_rel", &O::xtol_rel, 1e-15, 1, "NLopt relative tolerance on the unknowns");
  b.number("ftol_rel", &O::ftol_rel, 1e-15, 1, "NLopt relative tolerance on the cost");
  b.integer("max_evaluations", &O::max_evaluations, 0, 10000,
            "cost evaluations per NLopt solve; 0 = 100 + 5 horizon with lbfgs, else "
            "1000; mma, ccsaq, auglag: at most 20000 / horizon");
  b.number("max_solve_time_s", &O::max_solve_time_s, 0, 60,
           "wall-time budget per solve [s] (0 = none; > 0 makes runs timing-dependent)");
  b.boolean("warm_start", &O::warm_start, "start from the shifted previous plan");
  b.integer("gauss_newton_iterations", &O::gauss_newton_iterations, 0, 50,
            "at most this many projected Gauss-Newton (Riccati, O(n)) steps on the "
            "start plan before NLopt, fewer once converged (reduced unicycle without "
            "state bounds; 0 = none)");
  OptionDef feedforward =
      unboundRow("feedforward", OptionKind::kChoice, "planned",
                 "with the observer: planned (the MPC bounds the applied u_m - u_d over the "
                 "horizon, the estimate propagated forward) or post (paper Remark 4: "
                 "subtracted after the solve, then clipped)");
  feedforward.choices = {"planned", "post"};
  b.unbound(feedforward);
  b.choice("integration", &O::integration,
           {{"euler", Integration::kEuler}, {"exact_arc", Integration::kExactArc}},
           "unicycle prediction: euler (eq. 1) or exact_arc");
  return b;
}

OptionBindings<KanayamaGains> makeKanayamaBindings() {
  using O = KanayamaGains;
  OptionBindings<O> b("kanayama");
  b.number("kx", &O::kx, 0, 1e4, "longitudinal gain [1/s]");
  b.number("ky", &O::ky, 0, 1e4, "lateral gain [1/m^2]");
  b.number("ktheta", &O::ktheta, 0, 1e4, "heading gain [1/m]");
  return b;
}

OptionBindings<PoseEstimatorOptions> makeEstimatorBindings() {
  using O = PoseEstimatorOptions;
  OptionBindings<O> b("estimator");
  OptionDef type = unboundRow("type", OptionKind::kChoice, "none",
                              "pose filter before the controller and the observer: none or "
                              "kalman (an extended Kalman filter on the unicycle, driven by the "
                              "believed commands)");
  type.choices = {"none", "kalman"};
  b.unbound(type);
  const bool exclusive = true;
  b.number("position_std_m", &O::position_std_m, 0, 1,
           "believed std. deviation of the measured x and y [m]", exclusive);
  b.number("heading_std_rad", &O::heading_std_rad, 0, 1,
           "believed std. deviation of the measured heading [rad]", exclusive);
  b.number("process_position_std_m", &O::process_position_std_m, 0, 1,
           "believed per-step std. deviation of unpredicted motion (slip, disturbance "
           "estimate error) [m per step]",
           exclusive);
  b.number("process_heading_std_rad", &O::process_heading_std_rad, 0, 1,
           "believed per-step std. deviation of unpredicted turning [rad per step]", exclusive);
  return b;
}

// The observer's own model (model = own), read with its belief (setup/observer_config.cpp).
void addObserverModelRows(OptionBindings<ObserverOptions>& b) {
  OptionDef enabled = unboundRow("enabled", OptionKind::kBool, "false",
                                 "estimate the disturbance and feed it forward (u = u_m - u_d)");
  b.unbound(enabled);
  OptionDef model = unboundRow("model", OptionKind::kChoice, "disturbance",
                               "the observer's harmonic model: disturbance (copy the nominal "
                               "blocks of [disturbance], never its plant-only terms) or own (the "
                               "keys below)");
  model.choices = {"disturbance", "own"};
  b.unbound(model);
  addHarmonicBlockRows(b, false);
  OptionDef channel = unboundRow("channel", OptionKind::kChoice, "velocity",
                                 "model = own: where the observer believes d enters (see "
                                 "[disturbance] channel)");
  channel.choices = {"velocity", "error_state"};
  b.unbound(channel);
  OptionDef b_u = unboundRow("b_u", OptionKind::kVector, "[1 1]",
                             "model = own: the believed velocity-channel direction B_u");
  b_u.rows = 2;
  b_u.min = -10;
  b_u.max = 10;
  b.unbound(b_u);
  OptionDef innovation = unboundRow(
      "innovation", OptionKind::kChoice, "auto",
      "one-step model of the innovation: pose (eq. 1, exact for the velocity channel), polar "
      "(the paper's eq. 12, target motion ignored) or auto (polar for an error-state "
      "disturbance, else pose)");
  innovation.choices = {"auto", "pose", "polar"};
  b.unbound(innovation);
}

OptionBindings<ObserverOptions> makeObserverBindings() {
  using O = ObserverOptions;
  OptionBindings<O> b("observer");
  addObserverModelRows(b);
  b.choice("gain", &O::gain, {{"kalman", O::Gain::kKalman}, {"fixed", O::Gain::kFixed}},
           "kalman: time-varying Riccati gain; fixed: pole placement (constant H)");
  b.number("process_std", &O::process_std, 0, 10,
           "per-step random walk of each harmonic state [m/s per step in the velocity "
           "channel]: larger follows model errors faster, passes more noise");
  b.number("measurement_std", &O::measurement_std, 1e-9, 10,
           "std. deviation of the one-step prediction error [m, rad]: about sqrt(2) "
           "x the pose noise, at least the unmodelled motion per step");
  b.number("initial_std", &O::initial_std, 1e-9, 1e3, "prior std. deviation of every state");
  b.number("pole_radius", &O::pole_radius, 0, 1, "fixed gain: radius of the placed poles", true);
  OptionDef min_abs_cos =
      unboundRow("min_abs_cos", OptionKind::kDouble, "0.2",
                 "polar feed-forward: below this |cos(alpha)| the e-channel term is dropped");
  min_abs_cos.min = 0;
  min_abs_cos.max = 1;
  min_abs_cos.min_exclusive = true;
  b.unbound(min_abs_cos);
  // What lets the observer cope with a disturbance its harmonic model does not describe.
  b.boolean("bias_state", &O::bias_state,
            "an integrating mode per channel: rejects biases and steps (kalman gain)");
  b.number("bias_process_std", &O::bias_process_std, 0, 1,
           "per-step random walk of the bias mode [m/s, rad/s per step]: how fast it "
           "follows slow unmodelled terms");
  b.boolean("adapt_frequency", &O::adapt_frequency,
            "estimate the harmonic frequencies online (extended Kalman filter)");
  OptionDef band =
      unboundRow("frequency_band", OptionKind::kVector, "",
                 "estimated frequencies stay within [lo hi] x nominal (must contain 1)");
  band.rows = 2;
  band.min = 0;
  band.max = 10;
  b.custom(
      band,
      [](const O& o) {
        return formatOptionMatrix(Eigen::Vector2d(o.frequency_min_ratio, o.frequency_max_ratio),
                                  true);
      },
      [](const Config& c, const OptionDef& d, O& o) {
        const Eigen::VectorXd v = c.getVector(d.section, d.key);
        o.frequency_min_ratio = v(0);
        o.frequency_max_ratio = v(1);
      });
  b.number("frequency_process_std", &O::scale_process_std, 0, 0.1,
           "per-step random walk of the common frequency scale [1/step]");
  b.number("block_frequency_process_std", &O::block_process_std, 0, 0.1,
           "per-step random walk of each block's own frequency correction [1/step] (0 = "
           "common scale only)");
  return b;
}

OptionBindings<DisturbanceOptions> makeDisturbanceBindings() {
  using O = DisturbanceOptions;
  OptionBindings<O> b("disturbance");
  b.boolean("enabled", &O::enabled, "apply the multi-harmonic disturbance");
  b.choice("channel", &O::channel,
           {{"velocity", DisturbanceChannel::kVelocity},
            {"error_state", DisturbanceChannel::kErrorState}},
           "where d enters: velocity (applied (v, w) = u + B_u d) or error_state "
           "(paper eq. 7: e and theta_e change by d; polar model)");
  b.matrix("b_u", &O::B_u, -100, 100, "velocity channel input vector B_u");
  b.boolean("allow_unstable", &O::allow_unstable,
            "accept blocks with spectral radius > 1 (they grow without bound)");
  b.number("pose_noise_xy_m", &O::pose_noise_xy_m, 0, 1,
           "std. deviation of white noise on the measured x and y [m]");
  b.number("pose_noise_theta_rad", &O::pose_noise_theta_rad, 0, 1,
           "std. deviation of white noise on the measured heading [rad]");
  addHarmonicBlockRows(b, true);
  return b;
}

// A list of any length, optional (empty by default).
void optionalList(OptionBindings<UnmodeledDisturbance>& b, const char* key,
                  Eigen::VectorXd UnmodeledDisturbance::*member, double lo, double hi,
                  const char* help) {
  OptionDef d = unboundRow(key, OptionKind::kVector, "", help);
  d.optional = true;
  d.min = lo;
  d.max = hi;
  b.custom(
      d,
      [member](const UnmodeledDisturbance& u) {
        return (u.*member).size() == 0 ? std::string() : formatOptionMatrix(u.*member, true);
      },
      [member](const Config& c, const OptionDef& def, UnmodeledDisturbance& u) {
        if (c.isSet(def.section, def.key)) u.*member = c.getVector(def.section, def.key);
      });
}

// Plant-only terms: an observer with model = disturbance copies the blocks, never these.
OptionBindings<UnmodeledDisturbance> makeUnmodeledDisturbanceBindings() {
  using O = UnmodeledDisturbance;
  OptionBindings<O> b("disturbance");
  b.number("frequency_scale", &O::frequency_scale, 0, 10,
           "plant only: multiplies the frequency of every oscillating block", true);
  b.matrix("bias", &O::bias, -10, 10,
           "plant only: constant added to the channel disturbance (v w) or (e theta_e)");
  b.number("step_time_s", &O::step_time_s, 0, 1e6,
           "plant only: time from which `step` is added [s]");
  b.matrix("step", &O::step, -10, 10,
           "plant only: step added to the channel disturbance from step_time_s on");
  b.matrix("noise_std", &O::noise_std, 0, 10,
           "plant only: std. deviation of band-limited noise on the channel disturbance");
  b.number("noise_bandwidth_hz", &O::noise_bandwidth_hz, 0, 1000,
           "plant only: corner of the first-order low-pass that shapes the noise [Hz]", true);
  optionalList(b, "unmodeled_freq_radps", &O::unmodeled_freq_radps, 0, 1e4,
               "plant only: frequencies of extra sinusoids added to d [rad/s]");
  optionalList(b, "unmodeled_amplitude", &O::unmodeled_amplitude, -10, 10,
               "plant only: amplitudes of those sinusoids, one per frequency");
  return b;
}

OptionBindings<SimulationOptions> makeSimulationBindings() {
  using O = SimulationOptions;
  OptionBindings<O> b("simulation");
  b.number("period_s", &O::period_s, 1e-3, 1, "control period T [s] (paper: 0.02)");
  b.number("duration_s", &O::duration_s, 0, 36000,
           "simulated time [s] (at most 200000 control steps)", true);
  b.integer("seed", &O::seed, 0, 2147483647,
            "seed of every random draw (noise); same seed, same output");
  return b;
}

OptionBindings<ControllerOptions> makeControllerBindings() {
  using O = ControllerOptions;
  OptionBindings<O> b("controller");
  b.choice("type", &O::type,
           {{"kanayama", ControllerType::kKanayama}, {"mpc", ControllerType::kMpc}},
           "feedback law: kanayama (baseline) or mpc (relaxing-factor MPC, eqs. 22-31)");
  b.number("assumed_lag_tau_s", &O::assumed_lag_tau_s, 0, 2,
           "the actuator lag the controller believes in [s] (the plant's is robot.lag_tau_s; 0 "
           "= none)");
  b.number("assumed_delay_s", &O::assumed_delay_s, 0, 2,
           "the command delay the controller believes in [s], a multiple of "
           "simulation.period_s (the plant's is robot.delay_s)");
  return b;
}

OptionBindings<MetricsOptions> makeMetricsBindings() {
  using O = MetricsOptions;
  OptionBindings<O> b("metrics");
  b.number("steady_state_start_s", &O::steady_state_start_s, 0, 36000,
           "start of the steady-state window for the *_ss metrics [s]");
  b.boolean("compare_without_compensation", &O::compare_without_compensation,
            "also run without the observer (same disturbance) and report both");
  return b;
}

OptionBindings<OutputOptions> makeOutputBindings() {
  using O = OutputOptions;
  OptionBindings<O> b("output");
  b.boolean("rawlog", &O::rawlog, "write run.rawlog (MRPT observations-only)");
  b.boolean("plots", &O::plots, "write the PNG plots into plots/");
  b.boolean("variant_plots", &O::variant_plots,
            "compare: also plot each variant into its own folder (the overlay plots are always "
            "drawn; sweep, montecarlo and robustness runs keep no folders)");
  b.boolean("record_timing", &O::record_timing,
            "write measured solve times (the only run.csv values that differ between identical "
            "runs)");
  return b;
}

OptionBindings<ReferenceOptions> makeReferenceBindings() {
  using O = ReferenceOptions;
  using T = ReferenceType;
  OptionBindings<O> b("reference");
  b.choice("type", &O::type,
           {{"circle", T::kCircle},
            {"lemniscate", T::kLemniscate},
            {"line", T::kLine},
            {"s_curve", T::kSCurve},
            {"rawlog", T::kRawlog},
            {"text", T::kText},
            {"quadrotor", T::kQuadrotor}},
           "trajectory generator, or a recorded path (rawlog, text)");
  b.number("x0", &O::x0, -kMaxOptionCoordinate, kMaxOptionCoordinate,
           "start x [m] (circle, line, s_curve)");
  b.number("y0", &O::y0, -kMaxOptionCoordinate, kMaxOptionCoordinate,
           "start y [m] (circle, line, s_curve)");
  b.number("theta0_deg", &O::theta0_deg, -360, 360, "start heading [deg] (circle, line, s_curve)");
  b.number("v", &O::v, -100, 100, "speed v_r [m/s] (circle, line; s_curve mean)");
  b.number("w", &O::w, -100, 100, "turn rate w_r [rad/s] (circle)");
  b.number("lemniscate_half_width_m", &O::lemniscate_half_width_m, 1e-3, 1e6,
           "half width of the figure-8 [m]");
  b.number("lemniscate_period_s", &O::lemniscate_period_s, 0.1, 1e6, "time for one figure-8 [s]");
  b.number("lemniscate_rotation_deg", &O::lemniscate_rotation_deg, -360, 360,
           "rotation of the figure-8 [deg]");
  b.number("lemniscate_center_x", &O::lemniscate_center_x, -kMaxOptionCoordinate,
           kMaxOptionCoordinate, "figure-8 centre x [m]");
  b.number("lemniscate_center_y", &O::lemniscate_center_y, -kMaxOptionCoordinate,
           kMaxOptionCoordinate, "figure-8 centre y [m]");
  b.number("s_curve_dv", &O::s_curve_dv, 0, 100, "speed oscillation amplitude [m/s]");
  b.number("s_curve_speed_period_s", &O::s_curve_speed_period_s, 0.1, 1e6,
           "speed oscillation period [s]");
  b.number("s_curve_amplitude_m", &O::s_curve_amplitude_m, 0, 1e6, "lateral amplitude [m]");
  b.number("s_curve_wavelength_m", &O::s_curve_wavelength_m, 1e-2, 1e7,
           "wavelength along the path [m]");
  OptionDef file = unboundRow("file", OptionKind::kString, "",
                              "recorded path (rawlog, text); relative to the config file's folder");
  file.optional = true;
  b.custom(
      file, [](const O& o) { return o.file; },
      [](const Config& c, const OptionDef& def, O& o) {
        o.file = c.getPath(def.section, def.key);
      });
  b.text("label", &O::label,
         "rawlog sensor label of the pose stream (\"\" = SF odometry, or the only stream); a "
         "run's own run.rawlog: UAV_POSE",
         true);
  b.number("text_rate_hz", &O::text_rate_hz, 0, 1e4,
           "sample rate of text rows without time ('x y phi', 'x y z yaw pitch roll') [Hz] (0 = "
           "rows carry t)");
  b.number("rawlog_rate_hz", &O::rawlog_rate_hz, 0, 1e4,
           "SF rawlogs: odometry actions per second, timing actions without a timestamp (over "
           "their frame's observation time) [Hz] (0 = observation time)");
  b.number("max_gap_s", &O::max_gap_s, 0, 3600, "largest time step allowed between entries [s]",
           true);
  b.number("smoothing_s", &O::smoothing_s, 0, 60,
           "std. deviation of the Gaussian smoothing of recorded positions [s] (0 = none)");
  b.number("stop_speed_mps", &O::stop_speed_mps, 0, 10,
           "below this speed a recorded or UAV path counts as stopped: the heading is held and "
           "w_r = 0 [m/s]");
  b.boolean("translate_to_start", &O::translate_to_start,
            "shift a recorded path so it starts at (x0, y0)");
  b.boolean("retime_to_limits", &O::retime_to_limits,
            "slow a recorded path down uniformly until it respects the robot limits");
  b.number("broadcast_rate_hz", &O::broadcast_rate_hz, 0, 1e4,
           "rate at which the AMR receives the UAV state [Hz] (0 = every step)");
  b.number("broadcast_latency_s", &O::broadcast_latency_s, 0, 10,
           "age of a received UAV state [s]");
  b.boolean("extrapolate", &O::extrapolate,
            "predict a received state forward to the current time (eq. 2)");
  return b;
}

OptionBindings<UavOptions> makeUavBindings() {
  using O = UavOptions;
  OptionBindings<O> b("uav");
  b.choice("mission", &O::mission,
           {{"circle", UavMissionType::kCircle},
            {"figure8", UavMissionType::kFigure8},
            {"waypoints", UavMissionType::kWaypoints},
            {"hover", UavMissionType::kHover}},
           "flight after take-off and hover: circle, figure8, waypoints or hover");
  b.number("altitude_m", &O::altitude_m, 1e-2, 1000, "flight altitude [m]");
  b.number("climb_rate_mps", &O::climb_rate_mps, 1e-2, 100, "take-off climb speed [m/s]");
  b.number("hover_s", &O::hover_s, 0, 1e5, "hover at altitude before the pattern [s]");
  b.number("center_x", &O::center_x, -kMaxOptionCoordinate, kMaxOptionCoordinate,
           "circle / figure-8 centre x [m]");
  b.number("center_y", &O::center_y, -kMaxOptionCoordinate, kMaxOptionCoordinate,
           "circle / figure-8 centre y [m]");
  b.number("radius_m", &O::radius_m, 1e-2, 1e6, "circle radius [m]");
  b.number("speed_mps", &O::speed_mps, 1e-2, 100, "circle speed / waypoint cruise speed [m/s]");
  b.number("laps", &O::laps, 1e-2, 1e4, "circle / figure-8 laps");
  b.number("max_accel_mps2", &O::max_accel_mps2, 1e-2, 100, "set-point acceleration bound [m/s^2]");
  b.number("half_width_m", &O::half_width_m, 1e-2, 1e6, "figure-8 half width [m]");
  b.number("period_s", &O::period_s, 0.1, 1e6, "figure-8 period [s]");
  b.list("waypoints", &O::waypoints, 3, -kMaxOptionCoordinate, kMaxOptionCoordinate,
         "waypoints, one row x y z [m] each");
  b.number("dwell_s", &O::dwell_s, 0, 1e5, "hover at each waypoint [s]");
  b.number("mass_kg", &O::mass_kg, 1e-2, 1000, "quadrotor mass [kg]");
  b.number("max_tilt_deg", &O::max_tilt_deg, 1, 80, "tilt limit of the attitude set point [deg]");
  b.number("integration_rate_hz", &O::integration_rate_hz, 10, 1e4,
           "RK4 rate of the flight model [Hz]");
  b.number("output_rate_hz", &O::output_rate_hz, 1, 1000,
           "rate of the logged flight, the reference samples [Hz] (divides the integration "
           "rate)");
  b.choice("yaw", &O::yaw, {{"fixed", UavYaw::kFixed}, {"face_travel", UavYaw::kFaceTravel}},
           "yaw: fixed (0) or face_travel");
  b.list("wind_amplitude_n", &O::wind_amplitude_n, 3, -100, 100,
         "harmonic wind force amplitudes [N]: one row x y z per harmonic");
  b.list("wind_omega_radps", &O::wind_omega_radps, 0, 0, 1e4,
         "harmonic wind frequencies [rad/s], one per row of wind_amplitude_n");
  b.matrix("wind_noise_std_n", &O::wind_noise_std_n, 0, 100, "white wind force std per axis [N]");
  return b;
}

// Live mode (agtrack live / agtrack plant): ZeroMQ endpoints, topics and the link's safety.
OptionBindings<LiveOptions> makeLiveBindings() {
  using O = LiveOptions;
  OptionBindings<O> b("live");
  b.text("pose_endpoint", &O::pose_endpoint,
         "HOST:PORT (TCP) of the AMR pose stream (the plant binds a PUB, live connects a SUB)");
  b.text("target_endpoint", &O::target_endpoint,
         "HOST:PORT (TCP) of the UAV state stream (the plant binds a PUB, live connects a SUB)");
  b.text("command_endpoint", &O::command_endpoint,
         "HOST:PORT (TCP) of the velocity commands (live binds a PUB, the plant connects a SUB)");
  b.text("pose_topic", &O::pose_topic, "topic frame of the pose messages (1-64 printable chars)");
  b.text("target_topic", &O::target_topic,
         "topic frame of the UAV state messages; also their required sensorLabel");
  b.text("command_topic", &O::command_topic, "topic frame of the command messages");
  b.number("timeout_s", &O::timeout_s, 0, 60,
           "no fresh pose or target for this long: send the stop command [s]", true);
  b.number("give_up_s", &O::give_up_s, 0, 3600,
           "no fresh pose or target for this long: exit [s] (>= timeout_s)", true);
  b.number("max_message_bytes", &O::max_message_bytes, 0, 16777216,
           "larger messages are dropped as malformed [bytes]", true);
  return b;
}

}  // namespace

std::string formatOptionNumber(double value) {
  // The shortest fixed and the shortest exponent form that read back to `value`; the shorter
  // wins, the fixed one on a tie ("0.05", "60", "1e-3", "2e-4").
  char text[400];
  std::string fixed;
  for (int digits = 0; digits <= 340 && fixed.empty(); ++digits) {
    std::snprintf(text, sizeof text, "%.*f", digits, value);
    if (std::strtod(text, nullptr) == value) fixed = text;
  }
  std::string exponent;
  for (int digits = 0; digits <= 17 && exponent.empty(); ++digits) {
    std::snprintf(text, sizeof text, "%.*e", digits, value);
    if (std::strtod(text, nullptr) == value) exponent = text;
  }
  // "1e-03" -> "1e-3", "6e+01" -> "6e1".
  const auto e = exponent.find('e');
  std::string power = exponent.substr(e + 1);
  const bool negative = power[0] == '-';
  power.erase(0, 1);
  power.erase(0, std::min(power.find_first_not_of('0'), power.size() - 1));
  exponent = exponent.substr(0, e + 1) + (negative ? "-" : "") + power;
  if (fixed.empty() || exponent.size() < fixed.size()) return exponent;
  return fixed;
}

std::string formatOptionMatrix(const Eigen::MatrixXd& value, bool vector) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < value.rows(); ++i) {
    for (Eigen::Index j = 0; j < value.cols(); ++j) {
      if (i > 0 || j > 0) s += (j == 0 && !vector) ? "; " : " ";
      s += formatOptionNumber(value(i, j));
    }
  }
  return s + "]";
}

const OptionBindings<PlantOptions>& robotBindings() { return once<makeRobotBindings>(); }
const OptionBindings<MpcOptions>& mpcBindings() { return once<makeMpcBindings>(); }
const OptionBindings<KanayamaGains>& kanayamaBindings() { return once<makeKanayamaBindings>(); }
const OptionBindings<PoseEstimatorOptions>& estimatorBindings() {
  return once<makeEstimatorBindings>();
}
const OptionBindings<ObserverOptions>& observerBindings() { return once<makeObserverBindings>(); }
const OptionBindings<DisturbanceOptions>& disturbanceBindings() {
  return once<makeDisturbanceBindings>();
}
const OptionBindings<UnmodeledDisturbance>& unmodeledDisturbanceBindings() {
  return once<makeUnmodeledDisturbanceBindings>();
}
const OptionBindings<SimulationOptions>& simulationBindings() {
  return once<makeSimulationBindings>();
}
const OptionBindings<ControllerOptions>& controllerBindings() {
  return once<makeControllerBindings>();
}
const OptionBindings<MetricsOptions>& metricsBindings() { return once<makeMetricsBindings>(); }
const OptionBindings<OutputOptions>& outputBindings() { return once<makeOutputBindings>(); }
const OptionBindings<ReferenceOptions>& referenceBindings() {
  return once<makeReferenceBindings>();
}
const OptionBindings<UavOptions>& uavBindings() { return once<makeUavBindings>(); }
const OptionBindings<LiveOptions>& liveBindings() { return once<makeLiveBindings>(); }

}  // namespace agtrack
