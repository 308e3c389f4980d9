#include "agtrack/observer/harmonic_observer.hpp"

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

}  // namespace

void ObserverOptions::validate() const {
  if (gain != Gain::kKalman && gain != Gain::kFixed) {
    failOption("gain", static_cast<double>(gain), "must be kalman or fixed");
  }
  if (!std::isfinite(process_std) || process_std < 0.0) {
    failOption("process_std", process_std, "must be finite and >= 0");
  }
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
}

HarmonicObserver::HarmonicObserver(const Exosystem& model, int output_dim, ObserverOptions options)
    : options_(options),
      m_(output_dim),
      num_blocks_(model.numBlocks()),
      Z_(model.Z()),
      M_(model.M()) {
  options_.validate();
  if (output_dim < 1) {
    throw std::invalid_argument("HarmonicObserver: output_dim = " + std::to_string(output_dim) +
                                " must be >= 1");
  }
  checkObservable(model);
  const int n = model.size();
  zeta_hat_ = Eigen::VectorXd::Zero(n);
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
  if (options_.gain == ObserverOptions::Gain::kFixed) {
    // The modal gain depends only on (Z, M); H enters through its pseudo-inverse later.
    fixed_l_ = placeObserverPoles(model, options_.pole_radius);
  }
  reset();
}

void HarmonicObserver::reset() {
  zeta_hat_.setZero();
  P_.setIdentity();
  P_ *= options_.initial_std * options_.initial_std;
}

double HarmonicObserver::harmonicEstimate(int i) const {
  if (i < 0 || i >= num_blocks_) {
    throw std::out_of_range("HarmonicObserver::harmonicEstimate: block index " + std::to_string(i) +
                            " not in [0, " + std::to_string(num_blocks_) + ")");
  }
  return M_.segment<2>(2 * i).dot(zeta_hat_.segment<2>(2 * i));
}

void HarmonicObserver::checkH(const Eigen::Ref<const Eigen::MatrixXd>& H) const {
  if (H.rows() != m_ || H.cols() != 1) {
    throw std::invalid_argument("HarmonicObserver: H must be " + std::to_string(m_) +
                                " x 1 (output_dim x 1), got " + std::to_string(H.rows()) + " x " +
                                std::to_string(H.cols()));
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
  // Predictor-form Riccati recursion for zeta(k+1) = Z zeta + w, y = C zeta + v, C = H M.
  C_.noalias() = H * M_;
  PCt_.noalias() = P_ * C_.transpose();
  S_.noalias() = C_ * PCt_;
  S_.diagonal().array() += options_.measurement_std * options_.measurement_std;
  llt_.compute(S_);
  if (llt_.info() != Eigen::Success) {
    throw std::runtime_error(
        "HarmonicObserver: innovation covariance not positive definite "
        "(non-finite H or diverged covariance)");
  }
  K_.noalias() = Z_ * PCt_;
  // L = K S^-1, solved as S L' = K' (S is symmetric).
  Lt_ = K_.transpose();
  if (Lt_.cols() > 0) llt_.solveInPlace(Lt_);  // Eigen binds a null reference for 0 columns
  L_ = Lt_.transpose();
  // P <- Z P Z' + Q - L S L', and L S L' = L K'.
  ZP_.noalias() = Z_ * P_;
  P_.noalias() = ZP_ * Z_.transpose();
  P_.noalias() -= L_ * K_.transpose();
  P_.diagonal().array() += options_.process_std * options_.process_std;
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
    riccatiGain(H);
  } else if (!fixed_designed_) {
    designFixedGain(H);
  }
  // eq. 16 in filter form: the innovation is what the current estimate does not explain.
  innovation_ = y - H.col(0) * M_.dot(zeta_hat_);
  next_.noalias() = Z_ * zeta_hat_;
  next_.noalias() += L_ * innovation_;
  zeta_hat_.swap(next_);
}

}  // namespace agtrack
