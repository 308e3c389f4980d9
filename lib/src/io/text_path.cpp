#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "agtrack/io/path_loader.hpp"

namespace agtrack {

namespace {

std::vector<double> numbersOf(const std::string& line, const std::string& where) {
  std::vector<double> out;
  std::istringstream in(line);
  std::string tok;
  while (in >> tok) {
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (end != tok.c_str() + tok.size()) {
      throw DataError(where + ": '" + tok + "' is not a number");
    }
    if (!std::isfinite(x)) throw DataError(where + ": non-finite value '" + tok + "'");
    out.push_back(x);
  }
  return out;
}

}  // namespace

void checkPathSamples(LoadedPath& path, const std::string& source, double max_gap_s,
                      const char* entry_word) {
  auto& s = path.samples;
  if (s.empty()) throw DataError(source + ": no path samples found");
  std::vector<TimedPosition> kept;
  std::vector<double> headings;
  std::vector<size_t> entries;
  kept.reserve(s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    const std::string entry = std::string(entry_word) + " " +
                              std::to_string(i < path.entries.size() ? path.entries[i] : i);
    const bool finite = std::isfinite(s[i].t) && std::isfinite(s[i].x) && std::isfinite(s[i].y);
    if (!finite) {
      throw DataError(source + ": " + entry + " has a non-finite time or position");
    }
    if (!kept.empty()) {
      const double dt = s[i].t - kept.back().t;
      if (dt == 0.0) {
        path.warnings.push_back(source + ": " + entry +
                                " repeats the timestamp of the previous one; dropped");
        continue;
      }
      if (dt < 0.0) {
        throw DataError(source + ": " + entry + " goes back in time by " + std::to_string(-dt) +
                        " s");
      }
      if (dt > max_gap_s) {
        throw DataError(source + ": gap of " + std::to_string(dt) + " s before " + entry +
                        " exceeds max_gap_s = " + std::to_string(max_gap_s));
      }
    }
    kept.push_back(s[i]);
    if (i < path.headings.size()) headings.push_back(path.headings[i]);
    if (i < path.entries.size()) entries.push_back(path.entries[i]);
  }
  if (kept.size() < 2) throw DataError(source + ": fewer than 2 distinct samples");
  s = std::move(kept);
  path.headings = std::move(headings);
  path.entries = std::move(entries);
}

LoadedPath loadTextPath(const std::string& path, const PathLoadOptions& options) {
  std::ifstream in(path);
  if (!in) throw DataError(path + ": cannot open path file");
  LoadedPath out;
  std::string line;
  int lineno = 0, columns = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#' || line[first] == '%') continue;
    const std::string where = path + ":" + std::to_string(lineno);
    const std::vector<double> v = numbersOf(line, where);
    if (columns == 0) columns = static_cast<int>(v.size());
    if (static_cast<int>(v.size()) != columns || (columns != 3 && columns != 4)) {
      throw DataError(where + ": expected 4 columns 't x y phi' (or 3 'x y phi'), got " +
                      std::to_string(v.size()));
    }
    if (columns == 3 && options.text_rate_hz <= 0) {
      throw DataError(where + ": rows 'x y phi' have no time; set reference.text_rate_hz");
    }
    const size_t k = out.samples.size();
    const double t = columns == 4 ? v[0] : static_cast<double>(k) / options.text_rate_hz;
    const size_t o = columns == 4 ? 1 : 0;
    out.samples.push_back({t, v[o], v[o + 1], 0.0});
    out.headings.push_back(v[o + 2]);
    out.entries.push_back(static_cast<size_t>(lineno));
  }
  if (in.bad()) throw DataError(path + ": read error");
  out.format = columns == 3 ? "text x y phi" : "text t x y phi";
  checkPathSamples(out, path, options.max_gap_s, "line");
  return out;
}

}  // namespace agtrack
