#pragma once
// The multiple-harmonics disturbance observer (paper eqs. 15-19) in its filter form
// (design notes sec. 3 "Observer"): with the innovation y(k) (measured minus
// nominal one-step prediction, m outputs) and the disturbance input matrix H(k),
//   zeta_hat(k+1) = Z zeta_hat(k) + L(k) (y(k) - H(k) M zeta_hat(k)),   d_hat = M zeta_hat,
// so that e_zeta(k+1) = (Z - L(k) H(k) M) e_zeta(k) (eq. 19 with its sign). The paper says L(k)
// "is solved by the MPC" (erratum 6); here it comes from a Riccati recursion or pole placement.
//
// Two extensions for a world the model does not describe exactly (doc/robustness.md):
// - bias_state: an integrating mode per channel. The observer then estimates the channel
//   disturbance delta = D d + b (2 channels: (v, w), or (e, theta_e)), H(k) is m x 2 and maps the
//   channels to the outputs. Constants and steps are rejected exactly; with process noise the mode
//   is a random walk that also follows slow unmodelled terms.
// - adapt_frequency: an extended Kalman filter with a common frequency scale s and per-block
//   corrections c_i as slowly varying states: block i rotates by omega_i = s (1 + c_i) omega_i0
//   per step, its decay kept, omega_i held in [min_ratio, max_ratio] omega_i0.
// Without them the recursion is the linear Kalman predictor of the paper's model.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <vector>

#include "agtrack/disturbance/exosystem.hpp"

namespace agtrack {

struct ObserverOptions {
  enum class Gain {
    kKalman,  ///< time-varying L(k) from the Riccati recursion; follows a changing H(k)
    kFixed,   ///< constant L by pole placement; assumes H is constant (designed at first use)
  };
  Gain gain = Gain::kKalman;
  /// Per-step standard deviation of the process noise w on every zeta entry (Q = s^2 I), in
  /// disturbance units (m/s for the velocity channel). It keeps the gain from vanishing on
  /// undamped harmonics and lets the filter follow model errors.
  double process_std = 1e-3;
  /// Standard deviation of the innovation noise on each output (R = s^2 I), in output units
  /// (m and rad per step for the unicycle pose; roughly sqrt(2) x the pose measurement noise).
  double measurement_std = 1e-3;
  /// Prior standard deviation of every zeta entry (P(0) = s^2 I); zeta_hat(0) = 0.
  double initial_std = 1.0;
  /// kFixed: every eigenvalue lambda of Z is moved to pole_radius * lambda / |lambda| (also the
  /// faster-decaying ones: all error modes then decay like pole_radius^k). Gains grow steeply as
  /// the radius shrinks; a placement that rounding defeats is refused at construction.
  double pole_radius = 0.9;

  /// Direction D of the scalar disturbance in the two channels (delta = D d + b).
  Eigen::Vector2d direction{1.0, 1.0};
  /// An integrating mode per channel (needs kKalman); update() then takes H as m x 2.
  bool bias_state = false;
  /// Per-step standard deviation of the bias random walk [channel units per step].
  double bias_process_std = 3e-3;
  /// Estimate the frequencies online (extended Kalman filter; needs kKalman).
  bool adapt_frequency = false;
  /// Band of every estimated frequency relative to its nominal value; contains 1.
  double frequency_min_ratio = 0.7;
  double frequency_max_ratio = 1.3;
  /// Per-step standard deviation of the random walk of the common scale s [1/step].
  double scale_process_std = 1e-3;
  /// Per-step standard deviation of the per-block corrections c_i (0 = common scale only).
  double block_process_std = 0.0;

  /// Throws std::invalid_argument naming the option ("observer.<key>"), its value and the rule.
  void validate() const;
};

/// Load-time check that the pair (Z, M) is observable, i.e. that the observer can separate the
/// harmonics: every M_i != 0, each block passes the PBH test rank([lambda I - Z_i; M_i]) = 2, and
/// no two blocks share an eigenvalue (a scalar output cannot tell two equal modes apart).
/// `T` > 0 only makes the messages quote rad/s instead of rad/step. Throws std::invalid_argument
/// naming the block(s), 1-based as in the paper. `tolerance` applies to eigenvalue distances and
/// to the PBH singular value (with M_i normalised).
void checkObservable(const Exosystem& model, double T = 0.0, double tolerance = 1e-6);

class HarmonicObserver {
 public:
  /// Copies Z and M from `model` (its state is not used: zeta_hat(0) = 0), validates `options`,
  /// runs checkObservable and, for kFixed, places the poles of Z - l M (the H-independent part).
  /// `output_dim` is m (2 for the polar model, 3 for the unicycle pose). With adapt_frequency,
  /// oscillating blocks are held in their real Jordan form rho R(theta) (a change of basis of
  /// zeta_i that leaves d unchanged; blocks already in the form [a -b; b a] keep their basis).
  HarmonicObserver(const Exosystem& model, int output_dim, ObserverOptions options = {});

  /// One observer step with innovation y(k) (m) and disturbance input matrix H(k) (m x
  /// channels()). After the call, estimate() predicts d(k+1): what the feed-forward needs at the
  /// next control period. Does not allocate, provided y and H are evaluated vectors (e.g.
  /// Eigen::Vector3d): an expression such as B * B_u passed to the Ref is evaluated into a heap
  /// temporary by Eigen.
  void update(const Eigen::Ref<const Eigen::VectorXd>& y,
              const Eigen::Ref<const Eigen::MatrixXd>& H);

  /// What the innovation sees of the disturbance when the controller believes in an actuator lag
  /// and delay: the disturbance enters with the command, so the one-step innovation holds it
  /// delayed by `delay_steps` and filtered by the lag. For the exosystem this is the linear map
  /// delta_seen(k) = Mc Z^-d [(1 - g) I + g a (Z - (1 - a) I)^-1] x(k) (exact once the
  /// disturbance has followed the model for a while), so d_hat is not a delayed copy of d.
  /// Call before the first update; the ideal actuator leaves the observer as it is.
  void setActuatorDynamics(int delay_steps, double lag_a, double lag_g);

  /// kFixed: designs the constant gain L = l (H'H)^-1 H' for this H now (otherwise done at the
  /// first update) and holds it. The design assumes H constant: for a later H2 the error
  /// dynamics are Z - s l M with s = (H'H)^-1 H' H2, i.e. the placed poles only while s = 1.
  /// Throws std::invalid_argument if H is zero or not finite.
  void designFixedGain(const Eigen::Ref<const Eigen::MatrixXd>& H);

  /// d_hat = M zeta_hat (the harmonic part).
  double estimate() const { return M_.dot(x_.head(nh_)); }
  /// 1 (scalar disturbance, H is m x 1) or 2 (bias_state: channel disturbance, H is m x 2).
  int channels() const { return channels_; }
  /// delta_hat = D d_hat + b_hat.
  Eigen::Vector2d channelEstimate() const;
  /// b_hat (zero without bias_state).
  Eigen::Vector2d biasEstimate() const;
  /// delta_hat at steps k, k + p, ..., k + (n-1) p (the exosystem propagated forward with the
  /// current model; the bias held): the disturbance forecast over a prediction horizon of n steps
  /// of p control periods. Writes 2 x n into `out` (resized only if needed).
  void channelForecast(int n, int p, Eigen::Matrix2Xd& out) const;

  /// The full state estimate [zeta_hat (2N); b_hat (0 or 2); s (0 or 1); c (0 or N_osc)].
  const Eigen::VectorXd& stateEstimate() const { return x_; }
  /// M_i zeta_hat_i, the estimate of harmonic i (0-based).
  double harmonicEstimate(int i) const;
  /// Current rotation of block i per step [rad/step] (its nominal value without adaptation; 0
  /// for a block with real eigenvalues).
  double blockAngle(int i) const;
  /// The estimated common frequency scale s (1 without adaptation).
  double frequencyScale() const;
  /// Frobenius norm of the gain used by the last update.
  double gainNorm() const { return L_.norm(); }
  /// The gain L(k) used by the last update (state size x m).
  const Eigen::MatrixXd& gain() const { return L_; }
  /// The Riccati covariance P(k+1) (kKalman).
  const Eigen::MatrixXd& covariance() const { return P_; }
  /// State and covariance back to their priors. A fixed gain, once designed, is kept.
  void reset();

  int outputDim() const { return m_; }
  int size() const { return static_cast<int>(x_.size()); }
  int numBlocks() const { return num_blocks_; }
  const ObserverOptions& options() const { return options_; }

 private:
  struct Block {
    int index;            // position of zeta_i in the state (2 i)
    bool oscillates;      // complex eigenvalue pair
    double rho, theta0;   // modulus and nominal angle per step
    int correction = -1;  // state index of c_i (-1: none)
  };
  void setupBlocks(const Exosystem& model);
  void checkH(const Eigen::Ref<const Eigen::MatrixXd>& H) const;
  void riccatiGain(const Eigen::Ref<const Eigen::MatrixXd>& H);
  void refreshTransition();
  void refreshOutputDynamics();
  void clampFrequencies();
  double ratio(const Block& b) const;

  ObserverOptions options_;
  int m_;
  int num_blocks_;
  int channels_;
  int nh_;          // 2N harmonic states
  int nz_;          // nh_ + bias states
  int scale_ = -1;  // state index of s (-1: not adapting)
  std::vector<Block> blocks_;
  Eigen::MatrixXd F_;     // transition Jacobian (= Z for the linear observer)
  Eigen::RowVectorXd M_;  // 1 x 2N
  Eigen::MatrixXd Mc_;    // channels x n: output map of the state to the disturbance input
  Eigen::MatrixXd McG_;   // Mc with the believed delay and lag (= Mc for ideal actuators)
  bool output_dynamics_ = false;
  int delay_steps_ = 0;
  double lag_a_ = 1.0, lag_g_ = 0.0;
  Eigen::VectorXd x_;
  Eigen::MatrixXd P_;
  Eigen::MatrixXd L_;
  Eigen::VectorXd q_;        // diagonal of Q
  Eigen::VectorXd p0_;       // diagonal of P(0)
  Eigen::VectorXd fixed_l_;  // kFixed: single-output gain placing eig(Z - l M)
  bool fixed_designed_ = false;
  // Preallocated workspace of the per-step update (sized once in the constructor).
  Eigen::MatrixXd C_;    // H Mc, m x n
  Eigen::MatrixXd PCt_;  // P C', n x m
  Eigen::MatrixXd K_;    // F P C', n x m
  Eigen::MatrixXd Lt_;   // S^-1 K', m x n
  Eigen::MatrixXd S_;    // C P C' + R, m x m
  Eigen::MatrixXd ZP_;   // F P, n x n
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd innovation_;
  Eigen::VectorXd next_;
  Eigen::VectorXd channel_;  // Mc x, channels
};

}  // namespace agtrack
