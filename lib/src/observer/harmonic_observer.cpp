#include "agtrack/observer/harmonic_observer.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "observer/pole_placement.hpp"

namespace agtrack {

namespace {

[[noreturn]] void failOption(const char* key, double value, const char* rule) {
  std::ostringstream msg;
  msg << "observer." << key << " = " << value << ": " << rule;
  throw std::invalid_argument(msg.str());
}

void requireNonNegative(const char* key, double value) {
  if (!std::isfinite(value) || value < 0.0) failOption(key, value, "must be finite and >= 0");
}

// [a -b; b a] (the paper's form, and harmonicFromFrequency's): already rho R(theta).
bool isRotationForm(const Eigen::Matrix2d& Z) {
  const double tol = 1e-12 * (1.0 + Z.norm());
  return std::abs(Z(0, 0) - Z(1, 1)) <= tol && std::abs(Z(0, 1) + Z(1, 0)) <= tol && Z(1, 0) > 0.0;
}

Eigen::Matrix2d rotation(double rho, double angle) {
  Eigen::Matrix2d R;
  R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return rho * R;
}

}  // namespace

void ObserverOptions::validate() const {
  if (gain != Gain::kKalman && gain != Gain::kFixed) {
    failOption("gain", static_cast<double>(gain), "must be kalman or fixed");
  }
  requireNonNegative("process_std", process_std);
  // R > 0 keeps S = C P C' + R invertible: C = H M has rank 1, so C P C' alone is singular for
  // m > 1.
  if (!std::isfinite(measurement_std) || !(measurement_std > 0.0)) {
    failOption("measurement_std", measurement_std, "must be finite and > 0");
  }
  if (!std::isfinite(initial_std) || !(initial_std > 0.0)) {
    failOption("initial_std", initial_std, "must be finite and > 0");
  }
  if (!(pole_radius > 0.0 && pole_radius < 1.0)) {
    failOption("pole_radius", pole_radius,
               "must be in (0, 1): the estimation error decays like pole_radius^k");
  }
  if (!direction.allFinite() || direction.isZero(0.0)) {
    failOption("b_u", direction.norm(), "the disturbance direction must be finite and non-zero");
  }
  if ((bias_state || adapt_frequency) && gain != Gain::kKalman) {
    failOption(bias_state ? "bias_state" : "adapt_frequency", 1.0, "needs gain = kalman");
  }
  requireNonNegative("bias_process_std", bias_process_std);
  requireNonNegative("frequency_process_std", scale_process_std);
  requireNonNegative("block_frequency_process_std", block_process_std);
  if (!(std::isfinite(frequency_min_ratio) && frequency_min_ratio > 0.0 &&
        frequency_min_ratio <= 1.0)) {
    failOption("frequency_band", frequency_min_ratio,
               "lower end must be in (0, 1]: the band must contain the nominal frequency");
  }
  if (!(std::isfinite(frequency_max_ratio) && frequency_max_ratio >= 1.0 &&
        frequency_max_ratio <= 10.0)) {
    failOption("frequency_band", frequency_max_ratio,
               "upper end must be in [1, 10]: the band must contain the nominal frequency");
  }
}

HarmonicObserver::HarmonicObserver(const Exosystem& model, int output_dim, ObserverOptions options)
    : options_(std::move(options)),
      m_(output_dim),
      num_blocks_(model.numBlocks()),
      channels_(options_.bias_state ? 2 : 1),
      nh_(model.size()) {
  options_.validate();
  if (output_dim < 1) {
    throw std::invalid_argument("HarmonicObserver: output_dim = " + std::to_string(output_dim) +
                                " must be >= 1");
  }
  checkObservable(model);
  setupBlocks(model);
  const int n = static_cast<int>(x_.size());
  P_ = Eigen::MatrixXd::Zero(n, n);
  L_ = Eigen::MatrixXd::Zero(n, m_);
  C_ = Eigen::MatrixXd::Zero(m_, n);
  PCt_ = Eigen::MatrixXd::Zero(n, m_);
  K_ = Eigen::MatrixXd::Zero(n, m_);
  Lt_ = Eigen::MatrixXd::Zero(m_, n);
  S_ = Eigen::MatrixXd::Zero(m_, m_);
  ZP_ = Eigen::MatrixXd::Zero(n, n);
  llt_.compute(Eigen::MatrixXd::Identity(m_, m_));  // sizes the workspace and sets its status
  innovation_ = Eigen::VectorXd::Zero(m_);
  next_ = Eigen::VectorXd::Zero(n);
  channel_ = Eigen::VectorXd::Zero(channels_);
  if (options_.gain == ObserverOptions::Gain::kFixed) {
    // The modal gain depends only on (Z, M); H enters through its pseudo-inverse later.
    fixed_l_ = placeObserverPoles(model, options_.pole_radius);
  }
  reset();
}

// State layout [zeta (nh); b (0/2); s (0/1); c_i (one per adapted block)] with its transition,
// output map, process noise and prior.
void HarmonicObserver::setupBlocks(const Exosystem& model) {
  const bool adapt = options_.adapt_frequency;
  M_ = model.M();
  nz_ = nh_ + (options_.bias_state ? 2 : 0);
  int n = nz_;
  for (int i = 0; i < num_blocks_; ++i) {
    const Eigen::Matrix2d& Z = model.blocks()[static_cast<size_t>(i)].Z;
    const BlockRotation r = rotationForm(Z);
    for (const auto lambda : blockEigenvalues(Z)) {
      if (options_.bias_state && std::abs(lambda - 1.0) < 1e-6) {
        throw std::invalid_argument("observer.bias_state: block " + std::to_string(i + 1) +
                                    " has an eigenvalue at 1 (a constant), which the bias mode "
                                    "already models");
      }
    }
    blocks_.push_back({2 * i, r.oscillates, r.rho, r.theta});
    if (adapt && r.oscillates && !isRotationForm(Z)) {
      // Change of basis zeta_i = T zeta_i': Z' = rho R(theta), M' = M T; d is unchanged.
      M_.segment<2>(2 * i) = M_.segment<2>(2 * i) * r.T;
    }
  }
  if (adapt) {
    if (std::none_of(blocks_.begin(), blocks_.end(), [](const Block& b) { return b.oscillates; })) {
      throw std::invalid_argument(
          "observer.adapt_frequency: no block oscillates, so there is no frequency to estimate");
    }
    scale_ = n++;
    if (options_.block_process_std > 0.0) {
      for (auto& b : blocks_) {
        if (b.oscillates) b.correction = n++;
      }
    }
  }
  x_ = Eigen::VectorXd::Zero(n);
  F_ = Eigen::MatrixXd::Identity(n, n);
  F_.topLeftCorner(nh_, nh_) = model.Z();
  if (adapt) refreshTransition();
  Mc_ = Eigen::MatrixXd::Zero(channels_, n);
  if (channels_ == 1) {
    Mc_.row(0).head(nh_) = M_;
  } else {
    Mc_.leftCols(nh_) = options_.direction * M_;
    Mc_.block<2, 2>(0, nh_).setIdentity();
  }
  McG_ = Mc_;
  const double band = options_.frequency_max_ratio - options_.frequency_min_ratio;
  q_ = Eigen::VectorXd::Constant(n, options_.process_std * options_.process_std);
  p0_ = Eigen::VectorXd::Constant(n, options_.initial_std * options_.initial_std);
  if (options_.bias_state) {
    q_.segment<2>(nh_).setConstant(options_.bias_process_std * options_.bias_process_std);
  }
  for (int i = nz_; i < n; ++i) {
    const bool common = i == scale_;
    const double s = common ? options_.scale_process_std : options_.block_process_std;
    q_(i) = s * s;
    p0_(i) = std::pow(band / (common ? 4.0 : 8.0), 2);
  }
}

double HarmonicObserver::ratio(const Block& b) const {
  if (scale_ < 0) return 1.0;
  return x_(scale_) * (b.correction >= 0 ? 1.0 + x_(b.correction) : 1.0);
}

// Z(s, c) into F and the derivative columns d(Z zeta) / d(s, c_i) at the current estimate.
void HarmonicObserver::refreshTransition() {
  for (const Block& b : blocks_) {
    if (!b.oscillates) continue;
    const double r = ratio(b);
    const Eigen::Matrix2d Z = rotation(b.rho, b.theta0 * r);
    F_.block<2, 2>(b.index, b.index) = Z;
    // d(rho R(a) zeta)/da = rho R(a) J zeta with J = [0 -1; 1 0]; a = theta0 s (1 + c).
    const Eigen::Vector2d zeta = x_.segment<2>(b.index);
    const Eigen::Vector2d dz = Z * Eigen::Vector2d(-zeta(1), zeta(0)) * b.theta0;
    const double s = x_(scale_), c = b.correction >= 0 ? x_(b.correction) : 0.0;
    F_.block<2, 1>(b.index, scale_) = dz * (1.0 + c);
    if (b.correction >= 0) F_.block<2, 1>(b.index, b.correction) = dz * s;
  }
  refreshOutputDynamics();
}

void HarmonicObserver::setActuatorDynamics(int delay_steps, double lag_a, double lag_g) {
  if (delay_steps < 0 || !(lag_a > 0.0 && lag_a <= 1.0) || !(lag_g >= 0.0 && lag_g < 1.0)) {
    throw std::invalid_argument(
        "HarmonicObserver::setActuatorDynamics: needs delay >= 0, a in (0, 1], g in [0, 1)");
  }
  delay_steps_ = delay_steps;
  lag_a_ = lag_a;
  lag_g_ = lag_g;
  output_dynamics_ = delay_steps > 0 || lag_g > 0.0;
  refreshOutputDynamics();
}

// McG = Mc blockdiag(G_i): G_i = Z_i^-d [(1 - g) I + g a (Z_i - (1 - a) I)^-1]; the bias mode
// (Z = 1) is seen as it is.
void HarmonicObserver::refreshOutputDynamics() {
  if (!output_dynamics_) return;
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  for (int i = 0; i < num_blocks_; ++i) {
    const Eigen::Matrix2d Z = F_.block<2, 2>(2 * i, 2 * i);
    Eigen::Matrix2d Zinv_d = I;
    const Eigen::Matrix2d Zinv = Z.inverse();
    for (int k = 0; k < delay_steps_; ++k) Zinv_d = Zinv_d * Zinv;
    const Eigen::Matrix2d G =
        Zinv_d * ((1.0 - lag_g_) * I + lag_g_ * lag_a_ * (Z - (1.0 - lag_a_) * I).inverse());
    McG_.middleCols<2>(2 * i).noalias() = Mc_.middleCols<2>(2 * i) * G;
  }
}

void HarmonicObserver::clampFrequencies() {
  const double lo = options_.frequency_min_ratio, hi = options_.frequency_max_ratio;
  x_(scale_) = std::clamp(x_(scale_), lo, hi);
  for (const Block& b : blocks_) {
    if (b.correction < 0) continue;
    const double r = std::clamp(ratio(b), lo, hi);
    x_(b.correction) = r / x_(scale_) - 1.0;
  }
}

void HarmonicObserver::reset() {
  x_.setZero();
  if (scale_ >= 0) x_(scale_) = 1.0;
  P_ = p0_.asDiagonal();
  if (scale_ >= 0) refreshTransition();
}

double HarmonicObserver::harmonicEstimate(int i) const {
  if (i < 0 || i >= num_blocks_) {
    throw std::out_of_range("HarmonicObserver::harmonicEstimate: block index " + std::to_string(i) +
                            " not in [0, " + std::to_string(num_blocks_) + ")");
  }
  return M_.segment<2>(2 * i).dot(x_.segment<2>(2 * i));
}

double HarmonicObserver::blockAngle(int i) const {
  const Block& b = blocks_.at(static_cast<size_t>(i));
  return b.oscillates ? b.theta0 * ratio(b) : 0.0;
}

double HarmonicObserver::frequencyScale() const { return scale_ >= 0 ? x_(scale_) : 1.0; }

Eigen::Vector2d HarmonicObserver::biasEstimate() const {
  return options_.bias_state ? Eigen::Vector2d(x_.segment<2>(nh_)) : Eigen::Vector2d::Zero();
}

Eigen::Vector2d HarmonicObserver::channelEstimate() const {
  return options_.direction * estimate() + biasEstimate();
}

void HarmonicObserver::channelForecast(int n, int p, Eigen::Matrix2Xd& out) const {
  if (n < 0 || p < 1) {
    throw std::invalid_argument("HarmonicObserver::channelForecast: needs n >= 0 and p >= 1");
  }
  if (out.cols() != n) out.resize(2, n);
  const Eigen::Vector2d b = biasEstimate();
  out.setZero();
  for (int i = 0; i < num_blocks_; ++i) {
    const Eigen::Matrix2d Z = F_.block<2, 2>(2 * i, 2 * i);
    const Eigen::RowVector2d m = M_.segment<2>(2 * i);
    Eigen::Vector2d zeta = x_.segment<2>(2 * i);
    for (int j = 0; j < n; ++j) {
      out.col(j) += options_.direction * m.dot(zeta);
      for (int k = 0; k < p; ++k) zeta = Z * zeta;
    }
  }
  out.colwise() += b;
}

void HarmonicObserver::checkH(const Eigen::Ref<const Eigen::MatrixXd>& H) const {
  if (H.rows() != m_ || H.cols() != channels_) {
    throw std::invalid_argument("HarmonicObserver: H must be " + std::to_string(m_) + " x " +
                                std::to_string(channels_) + " (output_dim x channels), got " +
                                std::to_string(H.rows()) + " x " + std::to_string(H.cols()));
  }
}

void HarmonicObserver::designFixedGain(const Eigen::Ref<const Eigen::MatrixXd>& H) {
  if (options_.gain != ObserverOptions::Gain::kFixed) {
    throw std::invalid_argument("HarmonicObserver::designFixedGain: observer.gain is not fixed");
  }
  checkH(H);
  const double hth = H.col(0).squaredNorm();
  if (!(hth > 0.0) || !std::isfinite(hth)) {
    throw std::invalid_argument(
        "HarmonicObserver: H is zero or not finite, so the disturbance does not reach the output "
        "and no fixed gain exists");
  }
  // y = H d + v reduces to the scalar d_meas = (H'H)^-1 H' y; with L = l (H'H)^-1 H',
  // Z - L H M = Z - l M, whose eigenvalues were placed in the constructor.
  L_.noalias() = fixed_l_ * (H.col(0).transpose() / hth);
  fixed_designed_ = true;
}

void HarmonicObserver::riccatiGain(const Eigen::Ref<const Eigen::MatrixXd>& H) {
  // Predictor-form Riccati recursion for x(k+1) = F x + w, y = C x + v, C = H Mc (the extended
  // Kalman predictor when F is the Jacobian of the frequency-adaptive transition).
  C_.noalias() = H * McG_;
  PCt_.noalias() = P_ * C_.transpose();
  S_.noalias() = C_ * PCt_;
  S_.diagonal().array() += options_.measurement_std * options_.measurement_std;
  llt_.compute(S_);
  if (llt_.info() != Eigen::Success) {
    throw std::runtime_error(
        "HarmonicObserver: innovation covariance not positive definite "
        "(non-finite H or diverged covariance)");
  }
  K_.noalias() = F_ * PCt_;
  // L = K S^-1, solved as S L' = K' (S is symmetric).
  Lt_ = K_.transpose();
  if (Lt_.cols() > 0) llt_.solveInPlace(Lt_);  // Eigen binds a null reference for 0 columns
  L_ = Lt_.transpose();
  // P <- F P F' + Q - L S L', and L S L' = L K'.
  ZP_.noalias() = F_ * P_;
  P_.noalias() = ZP_ * F_.transpose();
  P_.noalias() -= L_ * K_.transpose();
  P_.diagonal() += q_;
  // Rounding makes P drift from symmetry, which the Cholesky of S would eventually notice.
  for (int i = 0; i < P_.rows(); ++i) {
    for (int j = i + 1; j < P_.cols(); ++j) {
      const double mean = 0.5 * (P_(i, j) + P_(j, i));
      P_(i, j) = mean;
      P_(j, i) = mean;
    }
  }
}

void HarmonicObserver::update(const Eigen::Ref<const Eigen::VectorXd>& y,
                              const Eigen::Ref<const Eigen::MatrixXd>& H) {
  checkH(H);
  if (y.size() != m_) {
    throw std::invalid_argument("HarmonicObserver::update: y must have " + std::to_string(m_) +
                                " entries (output_dim), got " + std::to_string(y.size()));
  }
  if (options_.gain == ObserverOptions::Gain::kKalman) {
    if (scale_ >= 0) refreshTransition();
    riccatiGain(H);
  } else if (!fixed_designed_) {
    designFixedGain(H);
  }
  // eq. 16 in filter form: the innovation is what the current estimate does not explain.
  if (channels_ == 1 && !output_dynamics_) {
    innovation_ = y - H.col(0) * M_.dot(x_.head(nh_));
  } else {
    channel_.noalias() = McG_ * x_;
    innovation_ = y;
    innovation_.noalias() -= H * channel_;
  }
  if (scale_ < 0) {
    next_.noalias() = F_ * x_;
  } else {
    // f(x): the blocks rotate at the estimated frequencies; bias and frequencies are held.
    next_.head(nz_).noalias() = F_.topLeftCorner(nz_, nz_) * x_.head(nz_);
    next_.tail(next_.size() - nz_) = x_.tail(x_.size() - nz_);
  }
  next_.noalias() += L_ * innovation_;
  x_.swap(next_);
  if (scale_ >= 0) clampFrequencies();
}

}  // namespace agtrack
