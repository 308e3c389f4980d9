#include "agtrack/io/run_plots.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "../plot/plot_test_util.hpp"
#include "agtrack/io/config.hpp"
#include "agtrack/io/run_output.hpp"
#include "agtrack/plot/color.hpp"
#include "agtrack/sim/scenario.hpp"

namespace agtrack {
namespace fs = std::filesystem;
namespace {

const std::vector<std::string> kAllPlots = {
    "x_over_time.png", "y_over_time.png", "tracking_errors.png", "top_view.png", "flight_3d.png",
    "commands.png",    "disturbance.png", "slack.png",           "solver.png",   "overview.png"};

// A short simulated run written by the real writer; csv and rawlog are read back once.
struct Tables {
  RunTable csv, rawlog;
};

const Tables& tables() {
  static const Tables kTables = [] {
    Config c = Config::embeddedDefault();
    c.set("simulation.duration_s=3");
    c.set("metrics.steady_state_start_s=1");
    const RunOutcome run = runScenario(c);
    const fs::path dir = fs::temp_directory_path() / "agtrack_run_plots_test" / "with_do";
    fs::remove_all(dir);
    writeRunOutputs(dir.string(), run.records, run.metrics, c.effectiveIni(), true);
    return Tables{readRun((dir / "run.csv").string()), readRun((dir / "run.rawlog").string())};
  }();
  return kTables;
}

std::vector<std::string> fileNames(const std::vector<std::string>& paths) {
  std::vector<std::string> names;
  for (const auto& p : paths) names.push_back(fs::path(p).filename().string());
  return names;
}

// Decodes at the size the quality bar asks for, with ink but mostly white paper, and with
// more colours than the black of text and frame.
void expectReadablePlot(const std::string& path, int min_width = 1200, int min_height = 800) {
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty()) << path;
  EXPECT_GE(img.cols, min_width) << path;
  EXPECT_GE(img.rows, min_height) << path;
  const double ink = plot_test::nonWhiteFraction(img);
  EXPECT_GT(ink, 0.01) << path;
  EXPECT_LT(ink, 0.6) << path;
  EXPECT_GT(plot_test::countColor(img, paletteColor(0)), 300) << path;
  EXPECT_GT(plot_test::countColor(img, Color{20, 20, 20}, 30), 300) << path;
}

TEST(RunPlots, WritesEveryPlotForASimulatedRun) {
  const fs::path dir = plot_test::freshDir();
  const auto paths = writeRunPlots({tables().csv}, dir.string());
  EXPECT_EQ(fileNames(paths), kAllPlots);
  for (const auto& p : paths) {
    EXPECT_EQ(fs::path(p).parent_path(), dir);
    expectReadablePlot(p);
  }
  const cv::Mat overview = cv::imread((dir / "overview.png").string());
  EXPECT_GE(overview.cols, 1800);
  EXPECT_GE(overview.rows, 1200);
}

TEST(RunPlots, SkipsSolverPlotsForARawlogOnlyRun) {
  const fs::path dir = plot_test::freshDir();
  const auto paths = writeRunPlots({tables().rawlog}, dir.string());
  const std::vector<std::string> expected = {
      "x_over_time.png", "y_over_time.png", "tracking_errors.png", "top_view.png",
      "flight_3d.png",   "commands.png",    "overview.png"};
  EXPECT_EQ(fileNames(paths), expected);
  for (const auto& p : paths) expectReadablePlot(p);
  EXPECT_FALSE(fs::exists(dir / "solver.png"));
}

TEST(RunPlots, OverlaysTwoRunsInDistinctColours) {
  RunTable shifted = tables().csv;
  shifted.label = "shifted";
  for (size_t c = 0; c < shifted.columns.size(); ++c) {
    if (shifted.columns[c] == "x") {
      for (double& x : shifted.data[c]) x += 0.2;
    }
  }
  const fs::path dir = plot_test::freshDir();
  const fs::path single = dir / "single", both = dir / "both";
  writeRunPlots({tables().csv}, single.string());
  const auto paths = writeRunPlots({tables().csv, shifted}, both.string());
  EXPECT_EQ(fileNames(paths), kAllPlots);
  const Color second = paletteColor(1);
  const cv::Mat one = cv::imread((single / "x_over_time.png").string());
  const cv::Mat two = cv::imread((both / "x_over_time.png").string());
  // The single run draws x in the first colour only; the overlay adds the second run's.
  EXPECT_LT(plot_test::countColor(one, second), 50);
  EXPECT_GT(plot_test::countColor(two, second), 1000);
  EXPECT_GT(plot_test::countColor(two, paletteColor(0)), 1000);
  for (const auto& p : paths) expectReadablePlot(p);
}

RunTable syntheticTable(size_t rows, const std::function<double(size_t, size_t)>& value) {
  RunTable table;
  table.label = "synthetic";
  for (size_t c = 0; c < csvColumns().size(); ++c) {
    std::vector<double> v(rows);
    for (size_t r = 0; r < rows; ++r) v[r] = value(c, r);
    table.addColumn(csvColumns()[c].name, v);
  }
  return table;
}

TEST(RunPlots, SurvivesNanSingleRowConstantAndEmptyTables) {
  const std::vector<RunTable> cases = {
      syntheticTable(1, [](size_t c, size_t) { return 0.1 * c; }),
      syntheticTable(50, [](size_t, size_t) { return 1.0; }),
      syntheticTable(50, [](size_t c, size_t r) { return r % 3 == 0 ? std::nan("") : c + r; }),
      syntheticTable(50, [](size_t, size_t) { return std::nan(""); }),
      syntheticTable(0, [](size_t, size_t) { return 0.0; }),
  };
  const fs::path root = plot_test::freshDir();
  for (size_t i = 0; i < cases.size(); ++i) {
    const fs::path dir = root / std::to_string(i);
    std::vector<std::string> paths;
    ASSERT_NO_THROW(paths = writeRunPlots({cases[i]}, dir.string())) << "case " << i;
    EXPECT_EQ(fileNames(paths), kAllPlots) << "case " << i;
    for (const auto& p : paths) {
      const cv::Mat img = cv::imread(p);
      ASSERT_FALSE(img.empty()) << p;
      EXPECT_GE(img.cols, 1200);
      EXPECT_GE(img.rows, 800);
    }
  }
}

TEST(RunPlots, ThrowsForNoRunsAndSkipsEverythingWithoutColumns) {
  const fs::path dir = plot_test::freshDir();
  EXPECT_THROW(writeRunPlots({}, dir.string()), std::invalid_argument);
  RunTable only_time;
  only_time.addColumn("t", {0.0, 0.02});
  EXPECT_TRUE(writeRunPlots({only_time}, dir.string()).empty());
}

const Figure& plotNamed(const std::vector<RunPlot>& plots, const std::string& file) {
  for (const auto& p : plots) {
    if (p.file == file) return p.figure;
  }
  throw std::runtime_error("no plot " + file);
}

RunTable withColumn(RunTable table, const std::string& name,
                    const std::function<void(std::vector<double>&)>& edit) {
  for (size_t c = 0; c < table.columns.size(); ++c) {
    if (table.columns[c] == name) edit(table.data[c]);
  }
  return table;
}

TEST(RunPlots, OverlayDrawsTheFirstRunSolidAndLaterRunsDashedUnderTheirLabels) {
  RunTable other = tables().csv;
  other.label = "without_do";
  const auto plots = buildRunPlots({tables().csv, other});
  const auto& series = plotNamed(plots, "x_over_time.png").axes().series();
  ASSERT_EQ(series.size(), 3u);  // two runs and one shared target (identical in both)
  EXPECT_EQ(series[0].label, "with_do");
  EXPECT_FALSE(series[0].dashed);
  EXPECT_EQ(series[1].label, "without_do");
  EXPECT_TRUE(series[1].dashed);
  EXPECT_NE(series[0].color, series[1].color);
  EXPECT_EQ(series[2].label, "x_r (target)");
}

TEST(RunPlots, OverlayDrawsATargetAgainWhenARunsTargetDiffers) {
  RunTable other = withColumn(tables().csv, "x_r", [](std::vector<double>& v) {
    for (double& x : v) x += 0.1;
  });
  other.label = "moved";
  const auto plots = buildRunPlots({tables().csv, other});
  const auto& series = plotNamed(plots, "x_over_time.png").axes().series();
  ASSERT_EQ(series.size(), 4u);
  EXPECT_EQ(series[3].label, "x_r (target) (moved)");
}

TEST(RunPlots, TopViewHasEqualAspectAndStartMarkers) {
  const auto plots = buildRunPlots({tables().csv});
  const Figure& f = plotNamed(plots, "top_view.png");
  EXPECT_TRUE(f.axes().equalAspect());
  const PanelLayout l = f.layout(0, 0);
  const double mx = (l.limits.x_hi - l.limits.x_lo) / l.width;
  const double my = (l.limits.y_hi - l.limits.y_lo) / l.height;
  EXPECT_NEAR(mx / my, 1.0, 1e-6);
  int markers = 0;
  for (const auto& s : f.axes().series()) markers += s.kind == Series::Kind::kScatter;
  EXPECT_EQ(markers, 2);
}

TEST(RunPlots, CommandsShowTheVelocityBoundsOfTheConfig) {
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

TEST(RunPlots, SolverPlotMarksFallbacksAndTheControlPeriod) {
  const RunTable run = withColumn(tables().csv, "fallback", [](std::vector<double>& v) {
    v[10] = 1.0;
    v[20] = 2.0;
  });
  const auto plots = buildRunPlots({run});
  const auto& series = plotNamed(plots, "solver.png").axes().series();
  bool found_events = false, found_period = false;
  for (const auto& s : series) {
    if (s.kind == Series::Kind::kVLines) {
      found_events = true;
      EXPECT_EQ(s.x, (std::vector<double>{run.col("t")[10], run.col("t")[20]}));
      EXPECT_EQ(s.label, "fallback (2 steps)");
    }
    if (s.kind == Series::Kind::kHLine) {
      found_period = true;
      EXPECT_NEAR(s.y[0], 20.0, 1e-9);  // T = 0.02 s in ms
    }
  }
  EXPECT_TRUE(found_events);
  EXPECT_TRUE(found_period);
}

TEST(RunPlots, OverviewIsAThreeByTwoSheetOfAtLeast1800By1200) {
  const auto plots = buildRunPlots({tables().csv});
  const Figure& f = plotNamed(plots, "overview.png");
  EXPECT_EQ(f.rows(), 3);
  EXPECT_EQ(f.cols(), 2);
  EXPECT_GE(f.width(), 1800);
  EXPECT_GE(f.height(), 1200);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 2; ++c) EXPECT_FALSE(f.axes(r, c).empty()) << r << "," << c;
  }
}

}  // namespace
}  // namespace agtrack
