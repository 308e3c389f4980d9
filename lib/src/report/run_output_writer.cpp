// A run folder written while the run goes: run.csv and run.rawlog are streamed into staging
// files, and only a finished run with finite metrics moves them into place.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "agtrack/io/run_output.hpp"
#include "agtrack/io/run_plots.hpp"
#include "agtrack/io/run_table.hpp"

namespace agtrack {

namespace fs = std::filesystem;

namespace {

// Rows are formatted into this buffer and written in blocks of about this size.
constexpr std::size_t kCsvBlockBytes = 1 << 16;

// The legend name of a run folder's own plots.
std::string folderLabel(const std::string& out_dir) {
  const std::string label = fs::path(out_dir).lexically_normal().filename().string();
  return label.empty() ? "run" : label;
}

}  // namespace

struct RunOutputWriter::Impl {
  fs::path dir;
  std::string effective_ini;
  fs::path csv_tmp, rawlog_tmp;
  std::ofstream csv;
  std::string csv_block;
  std::vector<CsvColumn> columns;
  bool header_written = false;
  std::optional<RunRawlogWriter> rawlog;
  std::optional<RunTableRecorder> plot_table;
  bool finished = false;

  void writeBlock() {
    csv.write(csv_block.data(), static_cast<std::streamsize>(csv_block.size()));
    csv_block.clear();
    if (!csv) throw std::runtime_error((dir / "run.csv").string() + ": write failed (disk full?)");
  }

  // The header waits for the first step: its observer columns depend on the run.
  void addCsv(const StepRecord& r) {
    if (!header_written) {
      columns = csvColumnsFor(r.diagnostics.harmonics);
      csv_block += csvHeader(columns);
      header_written = true;
    }
    appendCsvRow(csv_block, columns, r);
    if (csv_block.size() >= kCsvBlockBytes) writeBlock();
  }

  void closeCsv() {
    if (!header_written) csv_block += csvHeader(csvColumns());
    writeBlock();
    csv.close();
    if (!csv) throw std::runtime_error((dir / "run.csv").string() + ": write failed (disk full?)");
  }

  void moveIntoPlace(const fs::path& from, const char* name) const {
    std::error_code ec;
    fs::rename(from, dir / name, ec);
    if (ec) {
      throw std::runtime_error((dir / name).string() + ": cannot rename from " + from.string() +
                               ": " + ec.message());
    }
  }
};

RunOutputWriter::RunOutputWriter(const std::string& out_dir, std::string effective_ini,
                                 bool write_rawlog, bool write_plots)
    : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.dir = out_dir;
  w.effective_ini = std::move(effective_ini);
  std::error_code ec;
  fs::create_directories(w.dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create output folder: " + ec.message());
  w.csv_tmp = w.dir / "run.csv.tmp";
  w.csv.open(w.csv_tmp, std::ios::binary | std::ios::trunc);
  if (!w.csv) throw std::runtime_error((w.dir / "run.csv").string() + ": cannot open for writing");
  w.csv_block.reserve(kCsvBlockBytes + 4096);
  if (write_rawlog) {
    w.rawlog_tmp = w.dir / "run.rawlog.tmp";
    w.rawlog.emplace(w.rawlog_tmp.string(), w.effective_ini);
  }
  if (write_plots) w.plot_table.emplace(folderLabel(out_dir));
}

RunOutputWriter::~RunOutputWriter() {
  if (impl_->finished) return;
  impl_->csv.close();
  impl_->rawlog.reset();
  std::error_code ec;
  fs::remove(impl_->csv_tmp, ec);
  if (!impl_->rawlog_tmp.empty()) fs::remove(impl_->rawlog_tmp, ec);
}

void RunOutputWriter::add(const StepRecord& record) {
  Impl& w = *impl_;
  w.addCsv(record);
  if (w.rawlog) w.rawlog->add(record);
  if (w.plot_table) w.plot_table->add(record);
}

void RunOutputWriter::finish(const Metrics& metrics) {
  Impl& w = *impl_;
  requireFiniteMetrics(metrics);
  w.closeCsv();
  if (w.rawlog) w.rawlog->close();
  // Stale outputs of an earlier run must not survive next to a new, partial one.
  std::error_code ec;
  for (const char* name : {"metrics.json", "run.csv", "run.rawlog", "config.ini"}) {
    fs::remove(w.dir / name, ec);
  }
  fs::remove_all(w.dir / "plots", ec);
  writeFileAtomically((w.dir / "config.ini").string(), w.effective_ini);
  w.moveIntoPlace(w.csv_tmp, "run.csv");
  if (w.rawlog) w.moveIntoPlace(w.rawlog_tmp, "run.rawlog");
  w.finished = true;  // what is in place stays, even if a plot fails below
  if (w.plot_table) {
    RunTable table = w.plot_table->finish();
    setPlotSettingsFromIni(table, w.effective_ini);
    writeRunPlots({table}, (w.dir / "plots").string());
  }
  // metrics.json last: its presence marks a complete run.
  writeFileAtomically((w.dir / "metrics.json").string(), metrics.toJson());
}

}  // namespace agtrack
