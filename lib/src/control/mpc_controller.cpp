#include "agtrack/control/mpc_controller.hpp"

#include "agtrack/mpc/preview.hpp"

namespace agtrack {

MpcController::MpcController(const MpcOptions& options, double period_s, PreviewMode preview,
                             std::unique_ptr<SolverBackend> backend)
    : mpc_(options, period_s, std::move(backend)),
      preview_mode_(preview),
      dt_pred_(options.predictionPeriod(period_s)),
      preview_(static_cast<size_t>(options.horizon)) {}

std::string MpcController::name() const {
  return mpc_.options().model == MpcModel::kPolar ? "mpc-polar" : "mpc-unicycle";
}

Twist2 MpcController::compute(const ControlContext& ctx, ControlDiagnostics& diag) {
  const int n = mpc_.options().horizon;
  if (preview_mode_ == PreviewMode::kFull && ctx.preview_source) {
    ctx.preview_source->preview(ctx.t, dt_pred_, n, preview_);
  } else {
    previewConstantTwist(ctx.reference, dt_pred_, n, preview_);
  }
  if (first_) {
    // Before the first solve the previous input is unknown: start from the last applied command
    // (zero at rest), so the increment bounds apply from the first step.
    u_prev_ = ctx.last_command;
    first_ = false;
  }
  MpcInput in;
  in.t = ctx.t;
  in.pose = ctx.pose;
  in.reference = ctx.reference;
  in.preview = &preview_;
  in.u_prev = u_prev_;
  in.velocity = ctx.velocity;
  if (ctx.forecast) {
    in.input_offset = &ctx.forecast->input;
    if (ctx.forecast->drift.cols() > 0) in.drift = &ctx.forecast->drift;
  }
  const MpcResult r = mpc_.step(in);
  u_prev_ = r.u_m;
  diag.solve_time_s = r.summary.solve_time_s;
  diag.solver_status = static_cast<int>(r.summary.status);
  diag.iterations = r.summary.evaluations;
  diag.cost = r.summary.cost;
  diag.slack = r.gamma;
  diag.fallback_rung = r.fallback_rung;
  return r.u_m;
}

}  // namespace agtrack
