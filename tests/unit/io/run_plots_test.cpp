#include "agtrack/io/run_plots.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "agtrack/plot/color.hpp"
#include "unit/io/run_plots_test_util.hpp"
#include "unit/plot/plot_test_util.hpp"

namespace agtrack {
namespace fs = std::filesystem;
namespace {

using run_plots_test::plotNamed;
using run_plots_test::tables;
using run_plots_test::withColumn;

const std::vector<std::string> kAllPlots = {
    "x_over_time.png", "y_over_time.png", "tracking_errors.png", "top_view.png", "flight_3d.png",
    "commands.png",    "disturbance.png", "slack.png",           "solver.png",   "overview.png"};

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
  // Tables without one finite non-zero value have no solver (no slack, no solver plot) and no
  // disturbance or observer (no disturbance plot) to show.
  std::vector<std::string> all_zero = kAllPlots;
  for (const char* name : {"disturbance.png", "slack.png", "solver.png"}) {
    all_zero.erase(std::find(all_zero.begin(), all_zero.end(), name));
  }
  const fs::path root = plot_test::freshDir();
  for (size_t i = 0; i < cases.size(); ++i) {
    const fs::path dir = root / std::to_string(i);
    std::vector<std::string> paths;
    ASSERT_NO_THROW(paths = writeRunPlots({cases[i]}, dir.string())) << "case " << i;
    EXPECT_EQ(fileNames(paths), i >= 3 ? all_zero : kAllPlots) << "case " << i;
    for (const auto& p : paths) {
      const cv::Mat img = cv::imread(p);
      ASSERT_FALSE(img.empty()) << p;
      EXPECT_GE(img.cols, 1200);
      EXPECT_GE(img.rows, 800);
    }
  }
}

TEST(RunPlots, AFileThatCannotBeWrittenIsNamedAndTheOthersAreStillWritten) {
  const fs::path dir = plot_test::freshDir();
  fs::create_directories(dir / "overview.png" / "occupied");  // a folder where a PNG should go
  try {
    writeRunPlots({tables().csv}, dir.string());
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("overview.png"), std::string::npos) << e.what();
  }
  for (const auto& name : kAllPlots) {
    if (name != "overview.png") {
      EXPECT_TRUE(fs::is_regular_file(dir / name)) << name;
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

}  // namespace
}  // namespace agtrack
