// What the run plots show: log error panels with the steady-state window, units, v and w apart,
// no observer or solver traces where none ran, wrap-aware angles, method names in legends.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "agtrack/io/run_plots.hpp"
#include "agtrack/sim/variants.hpp"
#include "unit/io/run_plots_test_util.hpp"

namespace agtrack {
namespace {

using run_plots_test::hasPlot;
using run_plots_test::labels;
using run_plots_test::noObserverRun;
using run_plots_test::plotNamed;
using run_plots_test::tables;
using run_plots_test::withColumn;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const Series* findKind(const Axes& axes, Series::Kind kind) {
  for (const auto& s : axes.series()) {
    if (s.kind == kind) return &s;
  }
  return nullptr;
}

bool anyLabelContains(const Axes& axes, const std::string& part) {
  for (const auto& label : labels(axes)) {
    if (contains(label, part)) return true;
  }
  return false;
}

TEST(RunPlotsContent, PositionErrorIsLogScaledWithTheSteadyStateWindowAndItsRms) {
  const auto plots = buildRunPlots({tables().csv});
  for (const auto& [file, row, col] :
       {std::make_tuple("tracking_errors.png", 3, 0), std::make_tuple("overview.png", 0, 1)}) {
    SCOPED_TRACE(file);
    const Axes& axes = plotNamed(plots, file).axes(row, col);
    EXPECT_TRUE(axes.logY());
    EXPECT_EQ(axes.yLabel(), "|p - p_r| [mm]");
    const Series* window = findKind(axes, Series::Kind::kVSpan);
    ASSERT_NE(window, nullptr);
    EXPECT_EQ(window->x, (std::vector<double>{1.0, tables().csv.col("t").back()}));
    EXPECT_EQ(window->label, "steady state t >= 1 s");
    // The legend's RMS is the metric of the run (same window), in mm.
    char rms[32];
    std::snprintf(rms, sizeof rms, "%.3g mm",
                  tables().metrics.get("rms_position_error_m_ss") * 1e3);
    EXPECT_TRUE(anyLabelContains(axes, std::string("steady-state RMS ") + rms)) << rms;
  }
}

TEST(RunPlotsContent, NoSteadyStateWindowWhenItsStartIsUnknown) {
  RunTable run = tables().csv;
  run.steady_state_start_s = std::nan("");
  const auto plots = buildRunPlots({run});
  const Axes& axes = plotNamed(plots, "tracking_errors.png").axes(3, 0);
  EXPECT_EQ(findKind(axes, Series::Kind::kVSpan), nullptr);
  EXPECT_FALSE(anyLabelContains(axes, "RMS"));
}

TEST(RunPlotsContent, EveryTimeAxisAndValueAxisHasAUnit) {
  for (const RunTable& run : {tables().csv, noObserverRun()}) {
    for (const auto& plot : buildRunPlots({run})) {
      const Figure& f = plot.figure;
      for (int r = 0; r < f.rows(); ++r) {
        for (int c = 0; c < f.cols(); ++c) {
          const Axes& axes = f.axes(r, c);
          if (axes.empty() || axes.view3d()) continue;
          SCOPED_TRACE(plot.file + " panel " + std::to_string(r) + "," + std::to_string(c));
          EXPECT_TRUE(contains(axes.xLabel(), "[")) << axes.xLabel();
          EXPECT_TRUE(contains(axes.yLabel(), "[")) << axes.yLabel();
        }
      }
    }
  }
}

TEST(RunPlotsContent, VelocitiesHaveTheirOwnAxesInTheOverview) {
  const auto plots = buildRunPlots({tables().csv});
  const Figure& f = plotNamed(plots, "overview.png");
  EXPECT_EQ(f.rows(), 4);
  EXPECT_EQ(f.cols(), 2);
  EXPECT_GE(f.width(), 1800);
  EXPECT_GE(f.height(), 1600);
  for (int r = 0; r < f.rows(); ++r) {
    for (int c = 0; c < f.cols(); ++c) EXPECT_FALSE(f.axes(r, c).empty()) << r << "," << c;
  }
  EXPECT_EQ(f.axes(2, 0).yLabel(), "v [m/s]");
  EXPECT_EQ(f.axes(2, 1).yLabel(), "w [rad/s]");
  EXPECT_TRUE(anyLabelContains(f.axes(2, 0), "v applied"));
  EXPECT_FALSE(anyLabelContains(f.axes(2, 0), "w applied"));
  EXPECT_TRUE(anyLabelContains(f.axes(2, 1), "w applied"));
  EXPECT_FALSE(anyLabelContains(f.axes(2, 1), "v applied"));
}

TEST(RunPlotsContent, CommandsShowTheVelocityBoundsOfTheConfig) {
  const auto plots = buildRunPlots({tables().csv});
  const Figure& f = plotNamed(plots, "commands.png");
  std::vector<double> v_lines, w_lines;
  for (const auto& s : f.axes(0, 0).series()) {
    if (s.kind == Series::Kind::kHLine) v_lines.push_back(s.y[0]);
  }
  for (const auto& s : f.axes(1, 0).series()) {
    if (s.kind == Series::Kind::kHLine) w_lines.push_back(s.y[0]);
  }
  EXPECT_EQ(v_lines, (std::vector<double>{0.7, -0.7}));
  EXPECT_EQ(w_lines, (std::vector<double>{3.14159, -3.14159}));
  RunTable unknown = tables().csv;
  unknown.v_max = unknown.w_max = std::nan("");
  const auto unknown_plots = buildRunPlots({unknown});
  for (const auto& s : plotNamed(unknown_plots, "commands.png").axes().series()) {
    EXPECT_NE(s.kind, Series::Kind::kHLine);
  }
}

TEST(RunPlotsContent, RunsWithoutTheObserverDrawNoEstimateAndNoFeedForward) {
  const RunTable& run = noObserverRun();
  ASSERT_TRUE(run.observer_enabled.has_value());  // read from its config.ini
  const auto plots = buildRunPlots({run});
  for (const int row : {0, 1}) {
    EXPECT_FALSE(anyLabelContains(plotNamed(plots, "commands.png").axes(row, 0), "u_d"));
  }
  const Figure& d = plotNamed(plots, "disturbance.png");
  EXPECT_EQ(d.rows(), 1);  // no estimation-error row
  for (const int col : {0, 1}) {
    EXPECT_EQ(labels(d.axes(0, col)).size(), 1u);
    EXPECT_TRUE(anyLabelContains(d.axes(0, col), "(true)"));
  }
  const Figure& overview = plotNamed(plots, "overview.png");
  EXPECT_FALSE(anyLabelContains(overview.axes(3, 0), "dist_hat"));
  EXPECT_FALSE(anyLabelContains(overview.axes(2, 0), "u_d"));
  // With the observer the same panels have their estimate and feed-forward.
  const auto with_do = buildRunPlots({tables().csv});
  EXPECT_TRUE(anyLabelContains(plotNamed(with_do, "commands.png").axes(0, 0), "u_d_v"));
  EXPECT_EQ(plotNamed(with_do, "disturbance.png").rows(), 2);
  EXPECT_TRUE(anyLabelContains(plotNamed(with_do, "overview.png").axes(3, 0), "dist_hat_v"));
}

TEST(RunPlotsContent, NoDisturbancePlotWithoutADisturbanceOrAnObserver) {
  RunTable calm = noObserverRun();
  for (const char* name : {"dist_v", "dist_w"}) {
    calm = withColumn(calm, name, [](std::vector<double>& v) { v.assign(v.size(), 0.0); });
  }
  const auto plots = buildRunPlots({calm});
  EXPECT_FALSE(hasPlot(plots, "disturbance.png"));
  EXPECT_EQ(plotNamed(plots, "overview.png").axes(3, 0).title(), "Odometry drift |p_odo - p|");
  EXPECT_TRUE(hasPlot(buildRunPlots({noObserverRun()}), "disturbance.png"));
}

TEST(RunPlotsContent, ObserverDetectionWithoutAConfigUsesTheTable) {
  RunTable run = noObserverRun();
  run.observer_enabled.reset();  // e.g. a run.csv without its config.ini
  EXPECT_FALSE(anyLabelContains(plotNamed(buildRunPlots({run}), "commands.png").axes(0, 0), "u_d"));
  RunTable with_do = tables().csv;
  with_do.observer_enabled.reset();
  EXPECT_TRUE(
      anyLabelContains(plotNamed(buildRunPlots({with_do}), "commands.png").axes(0, 0), "u_d"));
}

TEST(RunPlotsContent, OverlayOfTheObserverAndNoObserverRunsDrawsOneEstimate) {
  const auto plots = buildRunPlots({tables().csv, noObserverRun()});
  const Axes& axes = plotNamed(plots, "disturbance.png").axes(0, 0);
  EXPECT_EQ(labels(axes), (std::vector<std::string>{"dist_hat_v (with_do)", "dist_v (true)"}));
}

TEST(RunPlotsContent, DisturbanceUnitsFollowTheChannel) {
  const auto unit = [](const std::string& channel) {
    RunTable run = tables().csv;
    run.disturbance_channel = channel;
    const auto plots = buildRunPlots({run});
    const Figure& f = plotNamed(plots, "disturbance.png");
    return f.axes(0, 0).yLabel() + " | " + f.axes(0, 1).yLabel();
  };
  EXPECT_EQ(unit("velocity"), "dist_v, dist_hat_v [m/s] | dist_w, dist_hat_w [rad/s]");
  EXPECT_EQ(unit("error_state"), "dist_v, dist_hat_v [m] | dist_w, dist_hat_w [rad]");
  EXPECT_EQ(unit(""),
            "dist_v, dist_hat_v [m/s; m in the error-state channel] | dist_w, dist_hat_w "
            "[rad/s; rad in the error-state channel]");
  const auto plots = buildRunPlots({tables().csv});
  const Axes& error = plotNamed(plots, "disturbance.png").axes(1, 0);
  EXPECT_TRUE(error.logY());
  EXPECT_EQ(error.yLabel(), "|dist_v - dist_hat_v| [m/s]");
}

TEST(RunPlotsContent, HeadingErrorsAreDrawnWrapAware) {
  const auto plots = buildRunPlots({tables().csv, tables().rawlog});
  for (const auto& [file, row, col] :
       {std::make_tuple("tracking_errors.png", 2, 0), std::make_tuple("overview.png", 1, 1)}) {
    const auto& series = plotNamed(plots, file).axes(row, col).series();
    ASSERT_EQ(series.size(), 2u) << file;
    for (const auto& s : series) EXPECT_DOUBLE_EQ(s.wrap_period, 2 * M_PI) << file;
  }
}

TEST(RunPlotsContent, FrequencyPlotOnlyWhenTheFrequenciesAreEstimated) {
  EXPECT_FALSE(hasPlot(buildRunPlots({tables().csv}), "frequencies.png"));  // nominal only
  RunTable adapted = withColumn(tables().csv, "frequency_scale_hat", [](std::vector<double>& s) {
    const double n = static_cast<double>(s.size()) - 1.0;
    for (size_t k = 0; k < s.size(); ++k) s[k] = 1.05 - 0.05 * (n - k) / n;  // ends at 1.05
  });
  adapted.observer_model = "disturbance";
  adapted.frequency_scale = 1.05;
  const auto plots = buildRunPlots({adapted});
  ASSERT_TRUE(hasPlot(plots, "frequencies.png"));
  const Figure& f = plotNamed(plots, "frequencies.png");
  const Series* truth = findKind(f.axes(0, 0), Series::Kind::kHLine);
  ASSERT_NE(truth, nullptr);
  EXPECT_EQ(truth->y[0], 1.05);
  EXPECT_TRUE(anyLabelContains(f.axes(0, 0), "s_hat (final 1.0500, +0 % from the plant's)"));
  EXPECT_TRUE(anyLabelContains(f.axes(1, 0), "omega_hat_1"));
  EXPECT_EQ(f.axes(1, 0).yLabel(), "omega_hat [rad/s]");
  // An observer with its own model: the plant's scale is not the truth of its estimate.
  adapted.observer_model = "own";
  const auto own_plots = buildRunPlots({adapted});
  const Figure& own = plotNamed(own_plots, "frequencies.png");
  EXPECT_EQ(findKind(own.axes(0, 0), Series::Kind::kHLine), nullptr);
}

TEST(RunPlotsContent, RunsWithoutASolverGetNoSolverOrSlackTraces) {
  RunTable kanayama = tables().csv;
  for (const char* name : {"solve_time_s", "iterations"}) {
    kanayama = withColumn(kanayama, name, [](std::vector<double>& v) { v.assign(v.size(), 0.0); });
  }
  kanayama.label = "kanayama_do";
  const auto alone = buildRunPlots({kanayama});
  EXPECT_FALSE(hasPlot(alone, "solver.png"));
  EXPECT_FALSE(hasPlot(alone, "slack.png"));
  EXPECT_EQ(plotNamed(alone, "overview.png").axes(3, 1).title(), "Solver time (no solver ran)");
  const auto both = buildRunPlots({tables().csv, kanayama});
  EXPECT_EQ(labels(plotNamed(both, "slack.png").axes(0, 0)), (std::vector<std::string>{"with_do"}));
}

TEST(RunPlotsContent, LegendsNameVariantsByTheirMethod) {
  EXPECT_EQ(runDisplayName("mpc_do"), "MPC + DO");
  EXPECT_EQ(runDisplayName("mpc"), "MPC");
  EXPECT_EQ(runDisplayName("polar_mpc_do"), "polar MPC + DO");
  EXPECT_EQ(runDisplayName("polar_mpc"), "polar MPC");
  EXPECT_EQ(runDisplayName("kanayama"), "Kanayama");
  EXPECT_EQ(runDisplayName("kanayama_do"), "Kanayama + DO");
  for (const auto& name : knownVariants()) EXPECT_NE(runDisplayName(name), name) << name;
  for (const std::string other : {"default", "with_do", "do", "mpc_fast", "polar", "", "mpc__do"}) {
    EXPECT_EQ(runDisplayName(other), other);
  }
  RunTable a = tables().csv, b = noObserverRun();
  a.label = "mpc_do";
  b.label = "mpc";
  const auto plots = buildRunPlots({a, b});
  EXPECT_EQ(labels(plotNamed(plots, "x_over_time.png").axes()),
            (std::vector<std::string>{"MPC + DO", "MPC", "x_r (target)"}));
  EXPECT_TRUE(anyLabelContains(plotNamed(plots, "overview.png").axes(0, 1), "MPC + DO ("));
}

}  // namespace
}  // namespace agtrack
