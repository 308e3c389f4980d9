#include "agtrack/io/run_table.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "agtrack/io/config.hpp"
#include "agtrack/io/path_loader.hpp"
#include "agtrack/io/run_output.hpp"
#include "io/input_file.hpp"

namespace agtrack {

namespace fs = std::filesystem;

namespace {

// Whole-cell strtod: "1.5x", "" and " " are not numbers; nan and inf are (run.csv prints them),
// but a finite-looking cell that overflows (1e999) is not.
bool parseCell(const std::string& text, double& value) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())) != 0) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  // Underflow (a denormal like 1e-320) is a valid reading; only overflow is not a number.
  const bool overflow = errno == ERANGE && std::isinf(value);
  return end == text.c_str() + text.size() && !overflow;
}

std::optional<bool> parseBool(const std::string& text) {
  if (text == "true" || text == "1") return true;
  if (text == "false" || text == "0") return false;
  return std::nullopt;
}

void applyPlotSetting(RunTable& table, const std::string& name, const std::string& text) {
  double number = 0.0;
  const bool is_number = parseCell(text, number);
  if (is_number && name == "robot.v_max") table.v_max = number;
  if (is_number && name == "robot.w_max") table.w_max = number;
  if (is_number && name == "metrics.steady_state_start_s") table.steady_state_start_s = number;
  if (is_number && name == "disturbance.frequency_scale") table.frequency_scale = number;
  if (name == "disturbance.channel" && !text.empty()) table.disturbance_channel = text;
  if (name == "observer.model" && !text.empty()) table.observer_model = text;
  if (name == "observer.enabled" && parseBool(text)) table.observer_enabled = parseBool(text);
}

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();  // trailing empty cell
  return cells;
}

// The name a legend shows: the run folder for the standard file names, else the file's stem.
std::string labelFor(const fs::path& file, const char* standard_name) {
  if (file.filename() == standard_name) {
    const fs::path parent = fs::absolute(file).parent_path();
    if (!parent.filename().empty()) return parent.filename().string();
  }
  return file.stem().string();
}

void readHeader(const std::string& path, const std::string& line, RunTable& table) {
  const std::vector<std::string> names = splitCells(line);
  double unused = 0.0;
  if (!names.empty() && parseCell(trimBlanks(names.front()), unused)) {
    throw DataError(path +
                    ":1: missing header (the first line holds numbers, expected column "
                    "names like t,x,y,...)");
  }
  for (size_t c = 0; c < names.size(); ++c) {
    const std::string name = trimBlanks(names[c]);
    if (name.empty()) {
      throw DataError(path + ":1: header cell " + std::to_string(c + 1) + " is empty");
    }
    if (table.has(name)) throw DataError(path + ":1: duplicate column '" + name + "'");
    table.addColumn(name, {});
  }
}

void readRow(const std::string& path, size_t line_no, const std::string& line, RunTable& table) {
  const std::vector<std::string> cells = splitCells(line);
  const std::string where = path + ":" + std::to_string(line_no);
  if (cells.size() != table.columns.size()) {
    throw DataError(where + ": " + std::to_string(cells.size()) + " cells, the header has " +
                    std::to_string(table.columns.size()) + " (truncated or malformed row)");
  }
  for (size_t c = 0; c < cells.size(); ++c) {
    double value = 0.0;
    if (!parseCell(trimBlanks(cells[c]), value)) {
      throw DataError(where + ": column " + std::to_string(c + 1) + " '" + table.columns[c] +
                      "': '" + cells[c] + "' is not a number");
    }
    table.data[c].push_back(value);
  }
}

}  // namespace

bool RunTable::has(const std::string& name) const {
  for (const auto& c : columns) {
    if (c == name) return true;
  }
  return false;
}

const std::vector<double>& RunTable::col(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return data[i];
  }
  std::string present;
  for (const auto& c : columns) present += (present.empty() ? "" : ",") + c;
  throw std::runtime_error("run '" + label + "': no column '" + name +
                           "' (columns: " + (present.empty() ? "none" : present) + ")");
}

void RunTable::addColumn(const std::string& name, std::vector<double> values) {
  if (has(name))
    throw std::invalid_argument("run '" + label + "': duplicate column '" + name + "'");
  if (!data.empty() && values.size() != rows()) {
    throw std::invalid_argument("run '" + label + "': column '" + name + "' has " +
                                std::to_string(values.size()) + " rows, the table " +
                                std::to_string(rows()));
  }
  columns.push_back(name);
  data.push_back(std::move(values));
}

RunTable runTableFromRecords(const std::vector<StepRecord>& records, const std::string& label) {
  RunTable table;
  table.label = label;
  for (const auto& column : csvColumnsFor(records)) {
    std::vector<double> values;
    values.reserve(records.size());
    for (const auto& r : records) values.push_back(column.value(r));
    table.addColumn(column.name, std::move(values));
  }
  return table;
}

RunTableRecorder::RunTableRecorder(std::string label, std::size_t max_rows)
    : label_(std::move(label)), max_rows_(std::max<std::size_t>(2, max_rows)) {}

void RunTableRecorder::keep(const StepRecord& r) {
  if (columns_.empty()) {
    columns_ = csvColumnsFor(r.diagnostics.harmonics);
    data_.resize(columns_.size());
    for (auto& d : data_) d.reserve(std::min<std::size_t>(max_rows_, 4096));
  }
  for (std::size_t c = 0; c < columns_.size(); ++c) data_[c].push_back(columns_[c].value(r));
}

void RunTableRecorder::add(const StepRecord& r) {
  const std::size_t k = steps_++;
  last_ = r;
  if (k % stride_ != 0) return;
  if (!data_.empty() && data_.front().size() == max_rows_) {
    for (auto& column : data_) {  // keep the even rows: the multiples of the doubled stride
      for (std::size_t i = 0; 2 * i < column.size(); ++i) column[i] = column[2 * i];
      column.resize((column.size() + 1) / 2);
    }
    stride_ *= 2;
    if (k % stride_ != 0) return;
  }
  keep(r);
}

RunTable RunTableRecorder::finish() {
  if (steps_ > 0 && (steps_ - 1) % stride_ != 0) keep(last_);  // the run's end is always drawn
  RunTable table;
  table.label = label_;
  if (columns_.empty()) columns_ = csvColumns();
  data_.resize(columns_.size());
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    table.addColumn(columns_[c].name, std::move(data_[c]));
  }
  columns_.clear();
  data_.clear();
  steps_ = 0;
  stride_ = 1;
  return table;
}

void setPlotSettingsFromIni(RunTable& table, const std::string& ini_text) {
  std::istringstream in(ini_text);
  std::string line, section;
  while (std::getline(in, line)) {
    const std::string text = trimBlanks(line.substr(0, line.find("//")));
    if (text.size() >= 2 && text.front() == '[' && text.back() == ']') {
      section = trimBlanks(text.substr(1, text.size() - 2));
      continue;
    }
    const auto eq = text.find('=');
    if (eq == std::string::npos) continue;
    applyPlotSetting(table, section + "." + trimBlanks(text.substr(0, eq)),
                     trimBlanks(text.substr(eq + 1)));
  }
}

RunTable readRunCsv(const std::string& path) {
  std::istringstream in(readInputFile(path, "a run CSV", kMaxRunCsvBytes, InputKind::kData));
  RunTable table;
  table.label = labelFor(path, "run.csv");
  std::string line;
  if (!std::getline(in, line) || trimBlanks(line).empty()) {
    throw DataError(path + ":1: empty file (expected a header line t,x,y,...)");
  }
  readHeader(path, line, table);
  size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    // Only the final newline may leave an empty line; an empty line inside the data is damage.
    if (line.empty() && in.peek() == std::char_traits<char>::eof()) break;
    readRow(path, line_no, line, table);
  }
  if (table.rows() == 0) throw DataError(path + ":2: header but no data rows");
  return table;
}

RunTable readRun(const std::string& dir_or_file) {
  const fs::path p(dir_or_file);
  std::error_code ec;
  fs::path file = p;
  if (fs::is_directory(p, ec)) {
    file = fs::exists(p / "run.csv") ? p / "run.csv" : p / "run.rawlog";
    if (!fs::exists(file)) {
      throw DataError(dir_or_file + ": no run.csv or run.rawlog in this folder");
    }
  } else if (!fs::exists(p, ec)) {
    throw DataError(dir_or_file + ": no such file or folder");
  } else {
    checkInputFile(dir_or_file, "a run folder, run.csv or run.rawlog", kMaxRawlogBytes,
                   InputKind::kData);
  }
  const std::string ext = file.extension().string();
  RunTable table;
  if (ext == ".csv") {
    table = readRunCsv(file.string());
  } else if (ext == ".rawlog") {
    table = readRunRawlog(file.string());
  } else {
    throw DataError(file.string() + ": unknown run file type '" + ext +
                    "' (expected a run folder, a .csv or a .rawlog)");
  }
  const fs::path ini = file.parent_path() / "config.ini";
  if (fs::exists(ini, ec)) {
    setPlotSettingsFromIni(table, readInputFile(ini.string(), "a run's config.ini", kMaxConfigBytes,
                                                InputKind::kData));
  }
  return table;
}

}  // namespace agtrack
