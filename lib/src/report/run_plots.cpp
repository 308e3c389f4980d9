#include "agtrack/io/run_plots.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "agtrack/plot/figure.hpp"
#include "run_plots_panels.hpp"

namespace agtrack {

namespace rp = run_plots;

namespace {

// One output file: the columns it needs (in at least one run), an optional further condition on
// the runs, its grid and how to fill it.
struct PlotSpec {
  const char* file;
  std::vector<std::string> needs;
  bool (*wanted)(const rp::Runs&);
  int rows, cols, width, height;
  std::function<void(Figure&, const rp::Runs&)> draw;
};

// A panel shows `fill` when some run has `needs`, else a titled empty panel that says the data
// was not recorded (a rawlog has no observer or solver data).
void panelOr(Axes& axes, const rp::Runs& runs, const std::vector<std::string>& needs,
             const std::string& title, const std::function<void(Axes&)>& fill) {
  if (rp::anyHas(runs, needs)) {
    fill(axes);
  } else {
    axes.setTitle(title + " (not recorded)");
  }
}

void errors(Figure& f, const rp::Runs& runs) {
  rp::timeSeries(f.axes(0, 0), runs, "e_long", "Longitudinal tracking error (reference frame)",
                 "e_long", "m");
  rp::timeSeries(f.axes(1, 0), runs, "e_lat", "Lateral tracking error (reference frame)", "e_lat",
                 "m");
  rp::headingError(f.axes(2, 0), runs);
  panelOr(f.axes(3, 0), runs, {"t", "e_pos"}, "Position error",
          [&](Axes& a) { rp::positionErrorLog(a, runs); });
}

void commands(Figure& f, const rp::Runs& runs) {
  rp::command(f.axes(0, 0), runs, true);
  rp::command(f.axes(1, 0), runs, false);
}

// Channels side by side; their estimation errors below when an observer ran.
void disturbances(Figure& f, const rp::Runs& runs) {
  for (const bool linear : {true, false}) {
    const int col = linear ? 0 : 1;
    rp::disturbance(f.axes(0, col), runs, linear);
    if (f.rows() > 1) rp::disturbanceError(f.axes(1, col), runs, linear);
  }
}

// Without an observer only the true disturbance is drawn, and nothing when it is zero.
bool disturbanceWithoutObserver(const rp::Runs& runs) {
  return !rp::anyObserverRan(runs) && rp::anyDisturbance(runs);
}

void frequencies(Figure& f, const rp::Runs& runs) {
  rp::frequencyScale(f.axes(0, 0), runs);
  rp::blockFrequencies(f.axes(1, 0), runs);
}

void slack(Figure& f, const rp::Runs& runs) {
  rp::timeSeries(f.axes(0, 0), runs, "slack_v", "Relaxing factor gamma, linear channel",
                 "gamma_v (slack_v)", "-", 1.0, rp::solverRan);
  rp::timeSeries(f.axes(1, 0), runs, "slack_w", "Relaxing factor gamma, angular channel",
                 "gamma_w (slack_w)", "-", 1.0, rp::solverRan);
}

void overview(Figure& f, const rp::Runs& runs) {
  panelOr(f.axes(0, 0), runs, {"x", "y"}, "Top view", [&](Axes& a) { rp::topView(a, runs); });
  panelOr(f.axes(0, 1), runs, {"t", "e_pos"}, "Position error",
          [&](Axes& a) { rp::positionErrorLog(a, runs); });
  panelOr(f.axes(1, 0), runs, {"t", "x"}, "Position over time", [&](Axes& a) {
    rp::timeSeriesMulti(a, runs, {"x", "y"}, {"x_r", "y_r"}, "Position over time", "x, y", "m");
  });
  panelOr(f.axes(1, 1), runs, {"t", "e_theta"}, "Heading error",
          [&](Axes& a) { rp::headingError(a, runs); });
  panelOr(f.axes(2, 0), runs, {"t", "v"}, "Linear velocity",
          [&](Axes& a) { rp::command(a, runs, true); });
  panelOr(f.axes(2, 1), runs, {"t", "w"}, "Angular velocity",
          [&](Axes& a) { rp::command(a, runs, false); });
  // The disturbance, or where there is none to see (a rawlog, a disturbance-free replay), the
  // odometry drift.
  if (rp::anyDisturbance(runs) && rp::anyHas(runs, {"t", "dist_v"})) {
    rp::disturbance(f.axes(3, 0), runs, true);
  } else if (rp::anyHas(runs, {"t", "x", "y", "x_odo", "y_odo"})) {
    rp::odometryDrift(f.axes(3, 0), runs);
  } else {
    f.axes(3, 0).setTitle("Disturbance (not recorded)");
  }
  if (rp::anySolverRan(runs)) {
    rp::solveTime(f.axes(3, 1), runs);
  } else {
    const bool recorded = rp::anyHas(runs, {"t", "solve_time_s"});
    f.axes(3, 1).setTitle(recorded ? "Solver time (no solver ran)" : "Solver time (not recorded)");
  }
  std::string names;
  for (size_t i = 0; i < runs.size(); ++i) {
    names += (names.empty() ? "" : " vs ") + rp::runName(runs, i);
  }
  f.setSuptitle("Run overview: " + names);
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
      {"x_over_time.png", {"t", "x", "x_r"}, nullptr, 1, 1, 1400, 900, xOverTime},
      {"y_over_time.png", {"t", "y", "y_r"}, nullptr, 1, 1, 1400, 900, yOverTime},
      {"tracking_errors.png", {"t", "e_long", "e_lat", "e_theta"}, nullptr, 4, 1, 1400, 1500, errors},
      {"top_view.png", {"x", "y"}, nullptr, 1, 1, 1400, 1000, topView},
      {"flight_3d.png", {"x", "y", "x_r", "y_r", "z_uav"}, nullptr, 1, 1, 1400, 1000, flight},
      {"commands.png", {"t", "v", "w"}, nullptr, 2, 1, 1400, 1000, commands},
      {"disturbance.png", {"t", "dist_v", "dist_w"}, rp::anyObserverRan, 2, 2, 1400, 1000,
       disturbances},
      {"disturbance.png", {"t", "dist_v", "dist_w"}, disturbanceWithoutObserver, 1, 2, 1400, 800,
       disturbances},
      {"frequencies.png", {"t", "frequency_scale_hat", "omega_hat_1"}, rp::anyAdaptsFrequency,
       2, 1, 1400, 1000, frequencies},
      {"slack.png", {"t", "slack_v", "slack_w"}, rp::anySolverRan, 2, 1, 1400, 1000, slack},
      {"solver.png", {"t", "solve_time_s", "fallback"}, rp::anySolverRan, 1, 1, 1400, 900, solver},
      {"overview.png", {"x", "y"}, nullptr, 4, 2, 1920, 1760, overview},
  };
  return kSpecs;
}
// clang-format on

bool specWanted(const PlotSpec& spec, const rp::Runs& runs) {
  return rp::anyHas(runs, spec.needs) && (!spec.wanted || spec.wanted(runs));
}

RunPlot drawSpec(const PlotSpec& spec, const rp::Runs& runs) {
  RunPlot plot{spec.file, Figure(spec.rows, spec.cols, spec.width, spec.height)};
  spec.draw(plot.figure, runs);
  return plot;
}

// The figures are independent, and drawing, rendering and PNG encoding are all of their cost:
// they are spread over the cores, each figure drawn by the thread that saves it and dropped once
// saved, so only one figure per thread is in memory. Every file is the same whatever the thread
// count.
void saveAll(const std::vector<const PlotSpec*>& wanted, const rp::Runs& runs,
             const std::vector<std::string>& paths) {
  std::vector<std::exception_ptr> errors(wanted.size());
  std::atomic<size_t> next{0};
  const auto work = [&] {
    for (size_t i = next++; i < wanted.size(); i = next++) {
      try {
        drawSpec(*wanted[i], runs).figure.savePng(paths[i]);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const size_t threads = std::min<size_t>(std::thread::hardware_concurrency(), wanted.size());
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: the ones running (and this one) do the rest
    }
  }
  work();
  for (auto& thread : pool) thread.join();
  for (const auto& error : errors) {
    if (error) std::rethrow_exception(error);
  }
}

}  // namespace

std::vector<RunPlot> buildRunPlots(const std::vector<RunTable>& runs) {
  if (runs.empty()) throw std::invalid_argument("run plots: no runs to plot");
  std::vector<RunPlot> plots;
  for (const auto& spec : specs()) {
    if (specWanted(spec, runs)) plots.push_back(drawSpec(spec, runs));
  }
  return plots;
}

std::vector<std::string> writeRunPlots(const std::vector<RunTable>& runs,
                                       const std::string& out_dir) {
  if (runs.empty()) throw std::invalid_argument("run plots: no runs to plot");
  std::vector<const PlotSpec*> wanted;
  for (const auto& spec : specs()) {
    if (specWanted(spec, runs)) wanted.push_back(&spec);
  }
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create plot folder: " + ec.message());
  std::vector<std::string> written;
  for (const PlotSpec* spec : wanted) {
    written.push_back((std::filesystem::path(out_dir) / spec->file).string());
  }
  saveAll(wanted, runs, written);
  return written;
}

}  // namespace agtrack
