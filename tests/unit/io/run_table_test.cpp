#include "agtrack/io/run_table.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "agtrack/io/config.hpp"
#include "agtrack/io/path_loader.hpp"
#include "agtrack/io/run_output.hpp"
#include "agtrack/sim/scenario.hpp"

namespace agtrack {
namespace fs = std::filesystem;
namespace {

// This process's scratch folder: ctest runs the tests of this file in parallel processes, which
// must not share (and delete) each other's files.
fs::path scratchRoot() {
  return fs::temp_directory_path() / ("agtrack_run_table_test_" + std::to_string(::getpid()));
}

// One short closed-loop run written with the real writer, shared by the tests (the simulation
// is the slow part).
struct WrittenRun {
  std::vector<StepRecord> records;
  fs::path dir;
};

const WrittenRun& writtenRun() {
  static const WrittenRun kRun = [] {
    Config c = Config::embeddedDefault();
    c.set("simulation.duration_s=3");
    c.set("metrics.steady_state_start_s=1");
    const RunOutcome run = runScenario(c);
    WrittenRun w{run.records, scratchRoot() / "sim_run"};
    fs::remove_all(w.dir);
    writeRunOutputs(w.dir.string(), run.records, run.metrics, c.effectiveIni(), true);
    return w;
  }();
  return kRun;
}

fs::path writeFile(const std::string& name, const std::string& text) {
  const fs::path dir = scratchRoot() / "files";
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << text;
  return dir / name;
}

// Expects a DataError whose message contains every one of `parts`.
void expectDataError(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const DataError& e) {
    for (const auto& part : parts)
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
          << "'" << part << "' not in: " << e.what();
  }
}

TEST(RunTable, FromRecordsHasTheCsvColumnsAndValues) {
  const auto& records = writtenRun().records;
  const RunTable table = runTableFromRecords(records, "sim");
  const auto columns = csvColumnsFor(records);
  ASSERT_EQ(table.columns.size(), columns.size());
  ASSERT_EQ(columns.size(), csvColumns().size() + 18);  // + zeta_hat, omega_hat of 6 blocks
  for (size_t c = 0; c < columns.size(); ++c) EXPECT_EQ(table.columns[c], columns[c].name);
  EXPECT_EQ(table.columns.back(), "omega_hat_6");
  ASSERT_EQ(table.rows(), records.size());
  EXPECT_EQ(records.size(), 150u);
  EXPECT_EQ(table.col("x")[10], records[10].pose(0));
  EXPECT_EQ(table.col("d_hat")[100], records[100].diagnostics.d_hat);
  EXPECT_TRUE(std::isnan(table.v_max));
}

TEST(RunTableRecorder, EqualsTheTableOfTheRecordsUpToItsRowCap) {
  const auto& records = writtenRun().records;
  RunTableRecorder recorder("sim", records.size());
  for (const auto& r : records) recorder.add(r);
  EXPECT_EQ(recorder.stride(), 1u);
  const RunTable streamed = recorder.finish();
  const RunTable whole = runTableFromRecords(records, "sim");
  EXPECT_EQ(streamed.label, whole.label);
  EXPECT_EQ(streamed.columns, whole.columns);
  EXPECT_EQ(streamed.data, whole.data);
}

TEST(RunTableRecorder, KeepsTheMultiplesOfItsStrideAndTheLastStepBeyondTheCap) {
  const auto& records = writtenRun().records;  // 150 steps
  RunTableRecorder recorder("sim", 16);
  for (const auto& r : records) recorder.add(r);
  const std::size_t stride = recorder.stride();
  EXPECT_EQ(stride, 16u);  // 150 steps in at most 16 rows: 0, 16, ..., 144
  const RunTable table = recorder.finish();
  ASSERT_EQ(table.rows(), 11u);  // 10 multiples of 16 below 150, and step 149
  for (std::size_t i = 0; i + 1 < table.rows(); ++i) {
    EXPECT_EQ(table.col("t")[i], records[i * stride].t) << i;
    EXPECT_EQ(table.col("x")[i], records[i * stride].pose(0)) << i;
  }
  EXPECT_EQ(table.col("t").back(), records.back().t);
  EXPECT_EQ(table.col("omega_hat_6").back(), records.back().diagnostics.omega_hat[5]);
}

TEST(RunTable, ColThrowsNamingTheMissingColumn) {
  const RunTable table = runTableFromRecords(writtenRun().records, "sim");
  try {
    table.col("no_such");
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no column 'no_such'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'sim'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(table.has("no_such"));
  EXPECT_TRUE(table.has("solve_time_s"));
}

TEST(RunTable, CsvReadBackMatchesTheRecords) {
  const auto& run = writtenRun();
  const RunTable table = readRunCsv((run.dir / "run.csv").string());
  EXPECT_EQ(table.label, "sim_run");
  ASSERT_EQ(table.rows(), run.records.size());
  EXPECT_EQ(table.columns.size(), csvColumnsFor(run.records).size());
  for (size_t k = 0; k < run.records.size(); k += 7) {
    const auto& r = run.records[k];
    // run.csv prints 10 significant digits.
    EXPECT_NEAR(table.col("t")[k], r.t, 1e-9);
    EXPECT_NEAR(table.col("x")[k], r.pose(0), 1e-9 * (1 + std::abs(r.pose(0))));
    EXPECT_NEAR(table.col("e_lat")[k], r.error(1), 1e-9 * (1 + std::abs(r.error(1))));
    EXPECT_NEAR(table.col("d_hat")[k], r.diagnostics.d_hat, 1e-9);
    EXPECT_NEAR(table.col("solve_time_s")[k], r.diagnostics.solve_time_s, 1e-9);
  }
}

TEST(RunTable, RawlogReadBackMatchesTheRecordsAndConfig) {
  const auto& run = writtenRun();
  const RunTable table = readRunRawlog((run.dir / "run.rawlog").string());
  ASSERT_EQ(table.rows(), run.records.size());
  for (const char* name : {"t", "x", "y", "theta", "x_r", "y_r", "theta_r", "z_uav", "x_odo",
                           "y_odo", "theta_odo", "v", "w", "e_long", "e_lat", "e_theta", "e_pos"}) {
    EXPECT_TRUE(table.has(name)) << name;
  }
  EXPECT_FALSE(table.has("solve_time_s"));
  for (size_t k = 0; k < run.records.size(); k += 7) {
    const auto& r = run.records[k];
    EXPECT_NEAR(table.col("t")[k], r.t, 1e-6);
    EXPECT_NEAR(table.col("x")[k], r.pose(0), 1e-12);
    EXPECT_NEAR(table.col("theta")[k], r.pose(2), 1e-9);
    EXPECT_NEAR(table.col("x_r")[k], r.reference.x, 1e-12);
    EXPECT_NEAR(table.col("z_uav")[k], r.reference.z, 1e-12);
    EXPECT_NEAR(table.col("x_odo")[k], r.odometry(0), 1e-12);
    EXPECT_NEAR(table.col("v")[k], r.odometry_velocity(0), 1e-12);
    EXPECT_NEAR(table.col("w")[k], r.odometry_velocity(1), 1e-12);
    EXPECT_NEAR(table.col("e_long")[k], r.error(0), 1e-9);
    EXPECT_NEAR(table.col("e_theta")[k], r.error(2), 1e-9);
    EXPECT_NEAR(table.col("e_pos")[k], r.position_error, 1e-9);
  }
  EXPECT_EQ(table.v_max, 0.7);
  EXPECT_EQ(table.w_max, 3.14159);
}

TEST(RunTable, ReadRunPrefersTheCsvAndReadsLimitsFromConfigIni) {
  const RunTable table = readRun(writtenRun().dir.string());
  EXPECT_TRUE(table.has("solve_time_s"));
  EXPECT_EQ(table.v_max, 0.7);
  EXPECT_EQ(table.w_max, 3.14159);
}

TEST(RunTable, ReadRunFallsBackToTheRawlogWhenTheFolderHasNoCsv) {
  const fs::path dir = scratchRoot() / "rawlog_only";
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(writtenRun().dir / "run.rawlog", dir / "run.rawlog");
  const RunTable table = readRun(dir.string());
  EXPECT_EQ(table.label, "rawlog_only");
  EXPECT_TRUE(table.has("x_r"));
  EXPECT_FALSE(table.has("solve_time_s"));
  EXPECT_EQ(table.rows(), writtenRun().records.size());
}

TEST(RunTable, ReadRunRejectsMissingPathsEmptyFoldersAndUnknownFiles) {
  expectDataError([] { readRun("/nonexistent/agtrack/run"); },
                  {"/nonexistent/agtrack/run", "no such file"});
  const fs::path empty = scratchRoot() / "empty_dir";
  fs::create_directories(empty);
  expectDataError([&] { readRun(empty.string()); }, {"no run.csv or run.rawlog"});
  const fs::path txt = writeFile("notes.txt", "hello\n");
  expectDataError([&] { readRun(txt.string()); }, {"notes.txt", "'.txt'"});
}

TEST(RunTable, CsvRejectsATruncatedRowNamingTheLine) {
  const auto p = writeFile("truncated.csv", "t,x,y\n0,1,2\n0.02,1.1\n");
  expectDataError([&] { readRunCsv(p.string()); }, {"truncated.csv:3:", "2 cells", "header has 3"});
}

TEST(RunTable, CsvRejectsANonNumericCellNamingLineAndColumn) {
  const auto p = writeFile("text_cell.csv", "t,x,y\n0,1,2\n0.02,abc,2\n");
  expectDataError([&] { readRunCsv(p.string()); }, {"text_cell.csv:3:", "column 2 'x'", "'abc'"});
  const auto q = writeFile("suffix_cell.csv", "t,x\n0,1.5m\n");
  expectDataError([&] { readRunCsv(q.string()); }, {"suffix_cell.csv:2:", "'1.5m'"});
  const auto r = writeFile("empty_cell.csv", "t,x\n0,\n");
  expectDataError([&] { readRunCsv(r.string()); }, {"empty_cell.csv:2:", "column 2 'x'"});
}

TEST(RunTable, CsvRejectsAMissingHeader) {
  const auto p = writeFile("no_header.csv", "0,1,2\n0.02,1.1,2\n");
  expectDataError([&] { readRunCsv(p.string()); }, {"no_header.csv:1:", "missing header"});
}

TEST(RunTable, CsvRejectsEmptyFilesHeaderOnlyFilesAndBlankLines) {
  const auto p = writeFile("empty.csv", "");
  expectDataError([&] { readRunCsv(p.string()); }, {"empty.csv:1:", "empty file"});
  const auto q = writeFile("header_only.csv", "t,x,y\n");
  expectDataError([&] { readRunCsv(q.string()); }, {"header_only.csv", "no data rows"});
  const auto r = writeFile("blank_line.csv", "t,x\n0,1\n\n0.02,1\n");
  expectDataError([&] { readRunCsv(r.string()); }, {"blank_line.csv:3:"});
}

TEST(RunTable, CsvAcceptsNanAndCrLfLineEnds) {
  const auto p = writeFile("nan.csv", "t,x\r\n0,nan\r\n0.02,1.5\r\n");
  const RunTable table = readRunCsv(p.string());
  ASSERT_EQ(table.rows(), 2u);
  EXPECT_TRUE(std::isnan(table.col("x")[0]));
  EXPECT_EQ(table.col("x")[1], 1.5);
  EXPECT_EQ(table.label, "nan");
}

TEST(RunTable, CsvAcceptsUnderflowButRejectsOverflow) {
  const auto p = writeFile("tiny.csv", "t,x\n0,1e-320\n");
  const RunTable table = readRunCsv(p.string());
  EXPECT_GT(table.col("x")[0], 0.0);
  EXPECT_LT(table.col("x")[0], 1e-300);
  const auto q = writeFile("huge.csv", "t,x\n0,1e999\n");
  expectDataError([&] { readRunCsv(q.string()); }, {"huge.csv:2:", "'1e999'"});
}

TEST(RunTable, LimitsComeOnlyFromTheRobotSection) {
  RunTable table;
  setPlotSettingsFromIni(table,
                         "[mpc]\nv_max = 5\n[robot]\nv_max      = 0.5  // |v| [m/s]\n"
                         "w_max = 2\n[other]\nw_max = 9\n");
  EXPECT_EQ(table.v_max, 0.5);
  EXPECT_EQ(table.w_max, 2.0);
  RunTable untouched;
  setPlotSettingsFromIni(untouched, "[robot]\nv_max = fast\n");
  EXPECT_TRUE(std::isnan(untouched.v_max));
}

TEST(RunTable, PlotSettingsComeFromTheirSectionsAndIgnoreMalformedValues) {
  RunTable table;
  setPlotSettingsFromIni(table,
                         "[metrics]\nsteady_state_start_s = 30  // [s]\n"
                         "[disturbance]\nchannel = error_state\nfrequency_scale = 1.05\n"
                         "[observer]\nenabled = false\nmodel = own  // the observer's model\n"
                         "[mpc]\nenabled = true\nmodel = polar\n");
  EXPECT_EQ(table.steady_state_start_s, 30.0);
  EXPECT_EQ(table.disturbance_channel, "error_state");
  EXPECT_EQ(table.frequency_scale, 1.05);
  ASSERT_TRUE(table.observer_enabled.has_value());
  EXPECT_FALSE(*table.observer_enabled);
  EXPECT_EQ(table.observer_model, "own");
  RunTable untouched;
  setPlotSettingsFromIni(untouched,
                         "[metrics]\nsteady_state_start_s = soon\n[observer]\nenabled = maybe\n"
                         "model =\n[disturbance]\nchannel =  // empty\n");
  EXPECT_TRUE(std::isnan(untouched.steady_state_start_s));
  EXPECT_FALSE(untouched.observer_enabled.has_value());
  EXPECT_TRUE(untouched.observer_model.empty());
  EXPECT_TRUE(untouched.disturbance_channel.empty());
}

TEST(RunTable, ReadRunTakesThePlotSettingsFromTheEffectiveConfig) {
  const RunTable table = readRun(writtenRun().dir.string());
  EXPECT_EQ(table.steady_state_start_s, 1.0);
  EXPECT_EQ(table.disturbance_channel, "velocity");
  ASSERT_TRUE(table.observer_enabled.has_value());
  EXPECT_EQ(table.observer_model, "disturbance");
}

TEST(RunTable, RawlogRejectsATruncatedFileNamingTheEntry) {
  std::ifstream in(writtenRun().dir / "run.rawlog", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto p = writeFile("half.rawlog", bytes.substr(0, bytes.size() / 2));
  expectDataError([&] { readRunRawlog(p.string()); }, {"half.rawlog", "rawlog entry"});
}

TEST(RunTable, AddColumnRejectsDuplicatesAndLengthMismatch) {
  RunTable table;
  table.addColumn("t", {0.0, 1.0});
  EXPECT_THROW(table.addColumn("t", {0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(table.addColumn("x", {0.0}), std::invalid_argument);
  table.addColumn("x", {2.0, 3.0});
  EXPECT_EQ(table.rows(), 2u);
  EXPECT_EQ(table.col("x")[1], 3.0);
}

}  // namespace
}  // namespace agtrack
