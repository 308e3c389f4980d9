#include "agtrack/io/run_plots.hpp"

#include <filesystem>
#include <functional>
#include <stdexcept>

#include "agtrack/plot/figure.hpp"
#include "run_plots_panels.hpp"

namespace agtrack {

namespace rp = run_plots;

namespace {

// One output file: the columns it needs (in at least one run), its grid and how to fill it.
struct PlotSpec {
  const char* file;
  std::vector<std::string> needs;
  int rows, cols, width, height;
  std::function<void(Figure&, const rp::Runs&)> draw;
};

void errors(Figure& f, const rp::Runs& runs) {
  rp::timeSeries(f.axes(0, 0), runs, "e_long", "Longitudinal tracking error (reference frame)",
                 "e_long", "m");
  rp::timeSeries(f.axes(1, 0), runs, "e_lat", "Lateral tracking error (reference frame)", "e_lat",
                 "m");
  rp::timeSeries(f.axes(2, 0), runs, "e_theta", "Heading error theta - theta_r", "e_theta", "rad");
}

void commands(Figure& f, const rp::Runs& runs) {
  rp::command(f.axes(0, 0), runs, "v", "u_d_v", true, "m/s");
  rp::command(f.axes(1, 0), runs, "w", "u_d_w", false, "rad/s");
}

void disturbances(Figure& f, const rp::Runs& runs) {
  rp::disturbance(f.axes(0, 0), runs);
  rp::disturbanceError(f.axes(1, 0), runs);
}

void slack(Figure& f, const rp::Runs& runs) {
  rp::timeSeries(f.axes(0, 0), runs, "slack_v", "Relaxing factor gamma, linear channel",
                 "gamma_v (slack_v)", "-");
  rp::timeSeries(f.axes(1, 0), runs, "slack_w", "Relaxing factor gamma, angular channel",
                 "gamma_w (slack_w)", "-");
}

// An overview panel shows `fill` when some run has `needs`, else `alternative` when some run
// has `alt_needs` (a rawlog has no observer or solver data, but its poses say more), else a
// titled empty panel that says the data was not recorded.
void panelOr(Axes& axes, const rp::Runs& runs, const std::vector<std::string>& needs,
             const std::string& title, const std::function<void(Axes&)>& fill,
             const std::vector<std::string>& alt_needs = {},
             const std::function<void(Axes&)>& alternative = {}) {
  if (rp::anyHas(runs, needs)) {
    fill(axes);
  } else if (alternative && rp::anyHas(runs, alt_needs)) {
    alternative(axes);
  } else {
    axes.setTitle(title + " (not recorded)");
  }
}

void overview(Figure& f, const rp::Runs& runs) {
  panelOr(f.axes(0, 0), runs, {"x", "y"}, "Top view", [&](Axes& a) { rp::topView(a, runs); });
  panelOr(f.axes(0, 1), runs, {"t", "e_pos"}, "Position error", [&](Axes& a) {
    rp::timeSeries(a, runs, "e_pos", "Position error |p - p_r|", "e_pos", "m");
  });
  panelOr(f.axes(1, 0), runs, {"t", "x"}, "Position over time", [&](Axes& a) {
    rp::timeSeriesMulti(a, runs, {"x", "y"}, {"x_r", "y_r"}, "Position over time", "x, y [m]");
  });
  panelOr(f.axes(1, 1), runs, {"t", "v"}, "Commands", [&](Axes& a) {
    const char* title = rp::anyHas(runs, {"v_cmd"}) ? "Applied commands" : "Odometry velocities";
    rp::timeSeriesMulti(a, runs, {"v", "w"}, {}, title, "v [m/s], w [rad/s]");
  });
  panelOr(
      f.axes(2, 0), runs, {"t", "d", "d_hat"}, "Disturbance",
      [&](Axes& a) { rp::disturbance(a, runs); }, {"t", "e_theta"},
      [&](Axes& a) {
        rp::timeSeries(a, runs, "e_theta", "Heading error theta - theta_r", "e_theta", "rad");
      });
  panelOr(
      f.axes(2, 1), runs, {"t", "solve_time_s"}, "Solver time",
      [&](Axes& a) { rp::solveTime(a, runs); }, {"t", "x", "y", "x_odo", "y_odo"},
      [&](Axes& a) { rp::odometryDrift(a, runs); });
  std::string names;
  for (const auto& run : runs) names += (names.empty() ? "" : " vs ") + run.label;
  f.setSuptitle("Run overview" + (names.empty() ? std::string() : ": " + names));
}

void xOverTime(Figure& f, const rp::Runs& runs) {
  rp::timeVsTarget(f.axes(), runs, "x", "x_r", "x position: AMR and target (UAV projection)");
}

void yOverTime(Figure& f, const rp::Runs& runs) {
  rp::timeVsTarget(f.axes(), runs, "y", "y_r", "y position: AMR and target (UAV projection)");
}

void topView(Figure& f, const rp::Runs& runs) { rp::topView(f.axes(), runs); }
void flight(Figure& f, const rp::Runs& runs) { rp::flight3d(f.axes(), runs); }
void solver(Figure& f, const rp::Runs& runs) { rp::solveTime(f.axes(), runs); }

// clang-format off
const std::vector<PlotSpec>& specs() {
  static const std::vector<PlotSpec> kSpecs = {
      {"x_over_time.png", {"t", "x", "x_r"}, 1, 1, 1400, 900, xOverTime},
      {"y_over_time.png", {"t", "y", "y_r"}, 1, 1, 1400, 900, yOverTime},
      {"tracking_errors.png", {"t", "e_long", "e_lat", "e_theta"}, 3, 1, 1400, 1200, errors},
      {"top_view.png", {"x", "y"}, 1, 1, 1400, 1000, topView},
      {"flight_3d.png", {"x", "y", "x_r", "y_r", "z_uav"}, 1, 1, 1400, 1000, flight},
      {"commands.png", {"t", "v", "w"}, 2, 1, 1400, 1000, commands},
      {"disturbance.png", {"t", "d", "d_hat"}, 2, 1, 1400, 1000, disturbances},
      {"slack.png", {"t", "slack_v", "slack_w"}, 2, 1, 1400, 1000, slack},
      {"solver.png", {"t", "solve_time_s", "fallback"}, 1, 1, 1400, 900, solver},
      {"overview.png", {"x", "y"}, 3, 2, 1920, 1350, overview},
  };
  return kSpecs;
}
// clang-format on

}  // namespace

std::vector<RunPlot> buildRunPlots(const std::vector<RunTable>& runs) {
  if (runs.empty()) throw std::invalid_argument("run plots: no runs to plot");
  std::vector<RunPlot> plots;
  for (const auto& spec : specs()) {
    if (!rp::anyHas(runs, spec.needs)) continue;
    RunPlot plot{spec.file, Figure(spec.rows, spec.cols, spec.width, spec.height)};
    spec.draw(plot.figure, runs);
    plots.push_back(std::move(plot));
  }
  return plots;
}

std::vector<std::string> writeRunPlots(const std::vector<RunTable>& runs,
                                       const std::string& out_dir) {
  const std::vector<RunPlot> plots = buildRunPlots(runs);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create plot folder: " + ec.message());
  std::vector<std::string> written;
  for (const auto& plot : plots) {
    const std::string path = (std::filesystem::path(out_dir) / plot.file).string();
    plot.figure.savePng(path);
    written.push_back(path);
  }
  return written;
}

}  // namespace agtrack
