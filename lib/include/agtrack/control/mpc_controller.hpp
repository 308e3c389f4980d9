#pragma once
// The MPC with relaxing factor as a Controller: builds the reference preview and keeps
// u_m(k-1) for the input increments. Its output is the feedback part u_m of u = u_m - u_d.

#include <memory>
#include <vector>

#include "agtrack/control/controller.hpp"
#include "agtrack/mpc/mpc.hpp"

namespace agtrack {

enum class PreviewMode {
  kFull,           ///< the UAV's future trajectory is known over the horizon
  kConstantTwist,  ///< only the received state: predicted with eq. 2 at constant (v, w)
};

class MpcController final : public Controller {
 public:
  MpcController(const MpcOptions& options, double period_s, PreviewMode preview,
                std::unique_ptr<SolverBackend> backend = nullptr);
  Twist2 compute(const ControlContext& context, ControlDiagnostics& diagnostics) override;
  std::string name() const override;

 private:
  ModelPredictiveController mpc_;
  PreviewMode preview_mode_;
  double dt_pred_;
  std::vector<ReferenceSample> preview_;
  Twist2 u_prev_ = Twist2::Zero();
  bool first_ = true;
};

}  // namespace agtrack
