#include "options_table.hpp"

#include <cctype>
#include <string>

namespace agtrack {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Positions: 10,000 km covers UTM coordinates; recorded paths have the same bound (path_loader).
constexpr double kMaxCoord = 1e7;

OptionDef base(const char* s, const char* k, OptionKind kind, const char* def, const char* help) {
  OptionDef d;
  d.section = s;
  d.key = k;
  d.kind = kind;
  d.default_value = def;
  d.help = help;
  return d;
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

OptionDef integer(const char* s, const char* k, const char* def, const char* help, double lo,
                  double hi) {
  OptionDef d = base(s, k, OptionKind::kInt, def, help);
  d.min = lo;
  d.max = hi;
  return d;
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

void addSimulation(std::vector<OptionDef>& t) {
  t.push_back(
      number("simulation", "period_s", "0.02", "control period T [s] (paper: 0.02)", 1e-3, 1));
  t.push_back(number("simulation", "duration_s", "60",
                     "simulated time [s] (at most 200000 control steps)", 0, 36000, true));
  t.push_back(integer("simulation", "seed", "1",
                      "seed of every random draw (noise); same seed, same output", 0, 2147483647));
}

void addRobot(std::vector<OptionDef>& t) {
  t.push_back(number("robot", "x0", "0.4", "initial x [m]", -kMaxCoord, kMaxCoord));
  t.push_back(number("robot", "y0", "0.1", "initial y [m]", -kMaxCoord, kMaxCoord));
  t.push_back(number("robot", "theta0_deg", "0", "initial heading [deg]", -360, 360));
  t.push_back(
      number("robot", "v_max", "0.7", "linear speed limit |v| [m/s] (QBot 2: 0.7)", 1e-3, 100));
  t.push_back(
      number("robot", "w_max", "3.14159", "turn rate limit |w| [rad/s] (QBot 2: pi)", 1e-3, 100));
  t.push_back(number("robot", "a_max", "1.0",
                     "acceleration the robot can follow [m/s^2] (reference feasibility check)",
                     1e-3, 1000));
  t.push_back(number("robot", "delay_s", "0",
                     "transport delay of velocity commands [s] (0.5 ms resolution)", 0, 10));
  t.push_back(number("robot", "lag_tau_s", "0",
                     "time constant of the first-order velocity response [s] (0 = none)", 0, 10));
  t.push_back(boolean("robot", "odometry_noise", "false",
                      "random walk of the true pose away from odometry (wheel slip)"));
  t.push_back(number("robot", "noise_xy_std_m_per_sqrt_s", "0.002",
                     "position random-walk intensity, world x and y [m/sqrt(s)]", 0, 10));
  t.push_back(number("robot", "noise_phi_std_rad_per_sqrt_s", "0.002",
                     "heading random-walk intensity [rad/sqrt(s)]", 0, 10));
  t.push_back(
      number("robot", "noise_xy_bias_mps", "0", "position drift, world x and y [m/s]", -10, 10));
  t.push_back(number("robot", "noise_phi_bias_radps", "0", "heading drift [rad/s]", -10, 10));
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
  t.push_back(
      number("reference", "x0", "0", "start x [m] (circle, line, s_curve)", -kMaxCoord, kMaxCoord));
  t.push_back(
      number("reference", "y0", "0", "start y [m] (circle, line, s_curve)", -kMaxCoord, kMaxCoord));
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
  t.push_back(number("reference", "lemniscate_center_x", "0", "figure-8 centre x [m]", -kMaxCoord,
                     kMaxCoord));
  t.push_back(number("reference", "lemniscate_center_y", "0", "figure-8 centre y [m]", -kMaxCoord,
                     kMaxCoord));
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

// `d` with every entry bounded to [lo, hi] (vectors and matrices).
OptionDef bounded(OptionDef d, double lo, double hi) {
  d.min = lo;
  d.max = hi;
  return d;
}

void addDisturbanceBlocks(std::vector<OptionDef>& t) {
  for (int i = 1; i <= kMaxHarmonicBlocks; ++i) {
    const std::string n = std::to_string(i);
    auto key = [&](const char* stem) { return std::string(stem) + n; };
    OptionDef z = bounded(mat("disturbance", "", "", "", 2, 2, true), -10, 10);
    z.key = key("Z");
    z.help = "block " + n + ": 2x2 transition Z_i (eq. 14); or give freq/decay instead";
    OptionDef f = number("disturbance", "", "", "", 0, 1e4);
    f.key = key("freq_radps_");
    f.optional = true;
    f.help = "block " + n + ": frequency [rad/s] (instead of Z_i)";
    OptionDef dec = number("disturbance", "", "", "", 0, 1e3);
    dec.key = key("decay_per_s_");
    dec.optional = true;
    dec.help = "block " + n + ": envelope decay rate [1/s] (with freq_radps_" + n + "; default 0)";
    OptionDef m = bounded(vec("disturbance", "", "", "", 2, true), -1e3, 1e3);
    m.key = key("M");
    m.help = "block " + n + ": 1x2 output row M_i (eq. 14)";
    OptionDef z0 = bounded(vec("disturbance", "", "", "", 2, true), -1e3, 1e3);
    z0.key = key("zeta0_");
    z0.help = "block " + n + ": initial state zeta_i(0) (default [0.05 0])";
    for (OptionDef* d : {&z, &f, &dec, &m, &z0}) {
      for (auto& ch : d->key) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      t.push_back(*d);
    }
  }
}

void addMpcCost(std::vector<OptionDef>& t) {
  t.push_back(choice("mpc", "model", "unicycle",
                     "prediction model: unicycle (eq. 1 vs the previewed reference) or polar "
                     "(the paper's eqs. 20-21, alpha frozen; for reproduction)",
                     {"unicycle", "polar"}));
  t.push_back(integer("mpc", "horizon", "20",
                      "prediction horizon n [steps]; above 50 only with algorithm lbfgs", 1, 400));
  t.push_back(number("mpc", "dt_pred_s", "0",
                     "prediction period [s]; 0 = the control period; else a multiple of it", 0, 1));
  t.push_back(choice("mpc", "preview", "full",
                     "reference over the horizon: full (known future) or constant_twist (eq. 2 "
                     "from the received state)",
                     {"full", "constant_twist"}));
  t.push_back(bounded(mat("mpc", "v", "[10 0 0; 0 10 0; 0 0 0.1]",
                          "V of eq. 22 on [e_long e_lat e_theta] (polar: [e theta_e -])", 3, 3),
                      -1e6, 1e6));
  t.push_back(number("mpc", "terminal_factor", "10",
                     "multiplies the position part of V at the last step (not the heading)", 0,
                     1e4));
  t.push_back(
      bounded(mat("mpc", "y", "[0.1 0; 0 0.1]", "Y of eq. 22 on the input increments du", 2, 2),
              -1e6, 1e6));
  t.push_back(bounded(
      mat("mpc", "w", "[1 0; 0 1]", "W of eq. 22 on the relaxing factor gamma", 2, 2), -1e6, 1e6));
}

void addMpcBounds(std::vector<OptionDef>& t) {
  t.push_back(bounded(
      vec("mpc", "u_min", "", "lower bound of u_m [m/s rad/s] (empty: -robot limits)", 2, true),
      -100, 100));
  t.push_back(bounded(
      vec("mpc", "u_max", "", "upper bound of u_m [m/s rad/s] (empty: robot limits)", 2, true),
      -100, 100));
  t.push_back(bounded(
      vec("mpc", "du_min", "[-0.05 -0.2]", "lower bound of du per prediction step", 2), -100, 100));
  t.push_back(bounded(
      vec("mpc", "du_max", "[0.05 0.2]", "upper bound of du per prediction step", 2), -100, 100));
  t.push_back(
      bounded(vec("mpc", "c_min", "[-0.05 -0.05]", "relaxing-factor gain c_min (< 0, eq. 23)", 2),
              -100, 100));
  t.push_back(
      bounded(vec("mpc", "c_max", "[0.05 0.05]", "relaxing-factor gain c_max (> 0, eq. 23)", 2),
              -100, 100));
  t.push_back(boolean("mpc", "state_bounds", "false", "bound the predicted error state"));
  t.push_back(bounded(vec("mpc", "p_min", "[-1 -1 -3]", "lower state bound (with state_bounds)", 3),
                      -kMaxCoord, kMaxCoord));
  t.push_back(bounded(vec("mpc", "p_max", "[1 1 3]", "upper state bound (with state_bounds)", 3),
                      -kMaxCoord, kMaxCoord));
}

void addMpcSolver(std::vector<OptionDef>& t) {
  t.push_back(choice("mpc", "formulation", "reduced",
                     "reduced (u_m unknowns, gamma eliminated) or literal (du and gamma, eqs. "
                     "29-31); same optimum",
                     {"reduced", "literal"}));
  t.push_back(choice("mpc", "algorithm", "auto",
                     "NLopt algorithm; auto = lbfgs for the reduced unicycle problem without "
                     "state bounds (after the Gauss-Newton steps), else slsqp",
                     {"auto", "slsqp", "mma", "ccsaq", "auglag", "lbfgs"}));
  t.push_back(boolean("mpc", "precondition", "true",
                      "reduced form: solve in Gauss-Newton-scaled coordinates"));
  t.push_back(choice("mpc", "gradient", "analytic",
                     "analytic (adjoint) or finite_difference (benchmark baseline)",
                     {"analytic", "finite_difference"}));
  t.push_back(
      number("mpc", "xtol_rel", "1e-6", "NLopt relative tolerance on the unknowns", 1e-15, 1));
  t.push_back(number("mpc", "ftol_rel", "1e-10", "NLopt relative tolerance on the cost", 1e-15, 1));
  t.push_back(integer("mpc", "max_evaluations", "0",
                      "cost evaluations per NLopt solve; 0 = 100 + 5 horizon with lbfgs, else "
                      "1000; mma, ccsaq, auglag: at most 20000 / horizon",
                      0, 10000));
  t.push_back(number("mpc", "max_solve_time_s", "0",
                     "wall-time budget per solve [s] (0 = none; > 0 makes runs timing-dependent)",
                     0, 60));
  t.push_back(boolean("mpc", "warm_start", "true", "start from the shifted previous plan"));
  t.push_back(integer("mpc", "gauss_newton_iterations", "20",
                      "at most this many projected Gauss-Newton (Riccati, O(n)) steps on the "
                      "start plan before NLopt, fewer once converged (reduced unicycle without "
                      "state bounds; 0 = none)",
                      0, 50));
  t.push_back(choice("mpc", "feedforward", "planned",
                     "with the observer: planned (the MPC bounds the applied u_m - u_d over the "
                     "horizon, the estimate propagated forward) or post (paper Remark 4: "
                     "subtracted after the solve, then clipped)",
                     {"planned", "post"}));
  t.push_back(choice("mpc", "integration", "euler",
                     "unicycle prediction: euler (eq. 1) or "
                     "exact_arc",
                     {"euler", "exact_arc"}));
}

// Plant-only terms: an observer with model = disturbance copies the blocks, never these.
void addUnmodeledDisturbance(std::vector<OptionDef>& t) {
  t.push_back(number("disturbance", "frequency_scale", "1",
                     "plant only: multiplies the frequency of every oscillating block", 0, 10,
                     true));
  t.push_back(vec("disturbance", "bias", "[0 0]",
                  "plant only: constant added to the channel disturbance (v w) or (e theta_e)", 2));
  t.back().min = -10;
  t.back().max = 10;
  t.push_back(number("disturbance", "step_time_s", "0",
                     "plant only: time from which `step` is added [s]", 0, 1e6));
  t.push_back(vec("disturbance", "step", "[0 0]",
                  "plant only: step added to the channel disturbance from step_time_s on", 2));
  t.back().min = -10;
  t.back().max = 10;
  t.push_back(vec("disturbance", "noise_std", "[0 0]",
                  "plant only: std. deviation of band-limited noise on the channel disturbance",
                  2));
  t.back().min = 0;
  t.back().max = 10;
  t.push_back(number("disturbance", "noise_bandwidth_hz", "1",
                     "plant only: corner of the first-order low-pass that shapes the noise [Hz]", 0,
                     1000, true));
  t.push_back(vec("disturbance", "unmodeled_freq_radps", "",
                  "plant only: frequencies of extra sinusoids added to d [rad/s]", 0, true));
  t.back().min = 0;
  t.back().max = 1e4;
  t.push_back(vec("disturbance", "unmodeled_amplitude", "",
                  "plant only: amplitudes of those sinusoids, one per frequency", 0, true));
  t.back().min = -10;
  t.back().max = 10;
}

void addDisturbance(std::vector<OptionDef>& t) {
  t.push_back(boolean("disturbance", "enabled", "false", "apply the multi-harmonic disturbance"));
  t.push_back(choice("disturbance", "channel", "velocity",
                     "where d enters: velocity (applied (v, w) = u + B_u d) or error_state "
                     "(paper eq. 7: e and theta_e change by d; polar model)",
                     {"velocity", "error_state"}));
  t.push_back(bounded(vec("disturbance", "b_u", "[1 1]", "velocity channel input vector B_u", 2),
                      -100, 100));
  t.push_back(boolean("disturbance", "allow_unstable", "false",
                      "accept blocks with spectral radius > 1 (they grow without bound)"));
  t.push_back(number("disturbance", "pose_noise_xy_m", "0",
                     "std. deviation of white noise on the measured x and y [m]", 0, 1));
  t.push_back(number("disturbance", "pose_noise_theta_rad", "0",
                     "std. deviation of white noise on the measured heading [rad]", 0, 1));
  addDisturbanceBlocks(t);
  addUnmodeledDisturbance(t);
}

// What lets the observer cope with a disturbance its harmonic model does not describe.
void addObserverCoping(std::vector<OptionDef>& t) {
  t.push_back(boolean("observer", "bias_state", "false",
                      "an integrating mode per channel: rejects biases and steps (kalman gain)"));
  t.push_back(number("observer", "bias_process_std", "3e-3",
                     "per-step random walk of the bias mode [m/s, rad/s per step]: how fast it "
                     "follows slow unmodelled terms",
                     0, 1));
  t.push_back(boolean("observer", "adapt_frequency", "false",
                      "estimate the harmonic frequencies online (extended Kalman filter)"));
  t.push_back(vec("observer", "frequency_band", "[0.7 1.3]",
                  "estimated frequencies stay within [lo hi] x nominal (must contain 1)", 2));
  t.back().min = 0;
  t.back().max = 10;
  t.push_back(number("observer", "frequency_process_std", "1e-3",
                     "per-step random walk of the common frequency scale [1/step]", 0, 0.1));
  t.push_back(number("observer", "block_frequency_process_std", "0",
                     "per-step random walk of each block's own frequency correction [1/step] (0 = "
                     "common scale only)",
                     0, 0.1));
}

void addObserver(std::vector<OptionDef>& t) {
  t.push_back(boolean("observer", "enabled", "false",
                      "estimate the disturbance and feed it forward (u = u_m - u_d)"));
  t.push_back(choice("observer", "model", "disturbance",
                     "the observer's harmonic model: disturbance (copy the nominal blocks of "
                     "[disturbance], never its plant-only terms) or own (the keys below)",
                     {"disturbance", "own"}));
  t.push_back(vec("observer", "freq_radps", "",
                  "model = own: frequency of each harmonic block [rad/s] (or give z)", 0, true));
  t.back().min = 0;
  t.back().max = 1e4;
  t.push_back(vec("observer", "decay_per_s", "",
                  "model = own: envelope decay rate per block [1/s] (empty: 0)", 0, true));
  t.back().min = 0;
  t.back().max = 1e4;
  t.push_back(mat("observer", "z", "",
                  "model = own: the 2x2 transitions Z_i stacked (2N x 2), instead of freq_radps", 0,
                  2, true));
  t.back().min = -10;
  t.back().max = 10;
  t.push_back(mat("observer", "m", "", "model = own: output rows M_i, one per block (empty: [1 0])",
                  0, 2, true));
  t.back().min = -1e3;
  t.back().max = 1e3;
  t.push_back(choice("observer", "channel", "velocity",
                     "model = own: where the observer believes d enters (see [disturbance] "
                     "channel)",
                     {"velocity", "error_state"}));
  t.push_back(vec("observer", "b_u", "[1 1]",
                  "model = own: the believed velocity-channel direction B_u", 2));
  t.back().min = -10;
  t.back().max = 10;
  t.push_back(choice("observer", "innovation", "auto",
                     "one-step model of the innovation: pose (eq. 1, exact for the velocity "
                     "channel), polar (the paper's eq. 12, target motion ignored) or auto (polar "
                     "for an error-state disturbance, else pose)",
                     {"auto", "pose", "polar"}));
  t.push_back(choice("observer", "gain", "kalman",
                     "kalman: time-varying Riccati gain; fixed: pole placement (constant H)",
                     {"kalman", "fixed"}));
  t.push_back(number("observer", "process_std", "1e-3",
                     "per-step random walk of each harmonic state [m/s per step in the velocity "
                     "channel]: larger follows model errors faster, passes more noise",
                     0, 10));
  t.push_back(number("observer", "measurement_std", "1e-3",
                     "std. deviation of the one-step prediction error [m, rad]: about sqrt(2) "
                     "x the pose noise, at least the unmodelled motion per step",
                     1e-9, 10));
  t.push_back(
      number("observer", "initial_std", "1", "prior std. deviation of every state", 1e-9, 1e3));
  t.push_back(number("observer", "pole_radius", "0.9", "fixed gain: radius of the placed poles", 0,
                     1, true));
  t.push_back(number("observer", "min_abs_cos", "0.2",
                     "polar feed-forward: below this |cos(alpha)| the e-channel term is dropped", 0,
                     1, true));
  addObserverCoping(t);
}

void addUavMission(std::vector<OptionDef>& t) {
  t.push_back(choice("uav", "mission", "circle",
                     "flight after take-off and hover: circle, figure8, waypoints or hover",
                     {"circle", "figure8", "waypoints", "hover"}));
  t.push_back(number("uav", "altitude_m", "1.5", "flight altitude [m]", 1e-2, 1000));
  t.push_back(number("uav", "climb_rate_mps", "0.5", "take-off climb speed [m/s]", 1e-2, 100));
  t.push_back(number("uav", "hover_s", "3", "hover at altitude before the pattern [s]", 0, 1e5));
  t.push_back(
      number("uav", "center_x", "0", "circle / figure-8 centre x [m]", -kMaxCoord, kMaxCoord));
  t.push_back(
      number("uav", "center_y", "0.8", "circle / figure-8 centre y [m]", -kMaxCoord, kMaxCoord));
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
  wp.min = -kMaxCoord;
  wp.max = kMaxCoord;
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

void addController(std::vector<OptionDef>& t) {
  t.push_back(choice("controller", "type", "kanayama",
                     "feedback law: kanayama (baseline) or mpc (relaxing-factor MPC, eqs. 22-31)",
                     {"kanayama", "mpc"}));
  t.push_back(number("controller", "assumed_lag_tau_s", "0",
                     "the actuator lag the controller believes in [s] (the plant's is "
                     "robot.lag_tau_s; 0 = none)",
                     0, 2));
  t.push_back(number("controller", "assumed_delay_s", "0",
                     "the command delay the controller believes in [s], a multiple of "
                     "simulation.period_s (the plant's is robot.delay_s)",
                     0, 2));
  t.push_back(number("kanayama", "kx", "2", "longitudinal gain [1/s]", 0, 1e4));
  t.push_back(number("kanayama", "ky", "60", "lateral gain [1/m^2]", 0, 1e4));
  t.push_back(number("kanayama", "ktheta", "6", "heading gain [1/m]", 0, 1e4));
}

void addEstimator(std::vector<OptionDef>& t) {
  t.push_back(choice("estimator", "type", "none",
                     "pose filter before the controller and the observer: none or kalman (an "
                     "extended Kalman filter on the unicycle, driven by the believed commands)",
                     {"none", "kalman"}));
  t.push_back(positive("estimator", "position_std_m", "0.005",
                       "believed std. deviation of the measured x and y [m]", 1));
  t.push_back(positive("estimator", "heading_std_rad", "0.005",
                       "believed std. deviation of the measured heading [rad]", 1));
  t.push_back(positive("estimator", "process_position_std_m", "2e-4",
                       "believed per-step std. deviation of unpredicted motion (slip, disturbance "
                       "estimate error) [m per step]",
                       1));
  t.push_back(positive("estimator", "process_heading_std_rad", "2e-4",
                       "believed per-step std. deviation of unpredicted turning [rad per step]",
                       1));
}

void addOutputs(std::vector<OptionDef>& t) {
  t.push_back(number("metrics", "steady_state_start_s", "30",
                     "start of the steady-state window for the *_ss metrics [s]", 0, 36000));
  t.push_back(boolean("metrics", "compare_without_compensation", "false",
                      "also run without the observer (same disturbance) and report both"));
  t.push_back(boolean("output", "rawlog", "true", "write run.rawlog (MRPT observations-only)"));
  t.push_back(boolean("output", "plots", "true", "write the PNG plots into plots/"));
  t.push_back(boolean("output", "variant_plots", "false",
                      "compare: also plot each variant into its own folder (the overlay plots are "
                      "always drawn; sweep, montecarlo and robustness runs keep no folders)"));
  t.push_back(boolean("output", "record_timing", "true",
                      "write measured solve times (the only run.csv values that differ between "
                      "identical runs)"));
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
  addSimulation(t);
  addRobot(t);
  addReference(t);
  addUavMission(t);
  addUavAirframe(t);
  addController(t);
  addMpcCost(t);
  addMpcBounds(t);
  addMpcSolver(t);
  addDisturbance(t);
  addObserver(t);
  addEstimator(t);
  addOutputs(t);
  addLive(t);
  return t;
}

}  // namespace agtrack
