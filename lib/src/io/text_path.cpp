#include <cmath>
#include <sstream>
#include <stdexcept>

#include "agtrack/io/path_loader.hpp"
#include "input_file.hpp"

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

// The row layouts of MRPT's pose text files (CPose2D, CPose3D, with or without a time column).
struct TextLayout {
  int columns;
  bool timed;  // the first column is t
  bool z;      // x y z yaw pitch roll (pitch and roll ignored: the target moves on the ground)
  const char* name;
};
constexpr TextLayout kLayouts[] = {{4, true, false, "t x y phi"},
                                   {3, false, false, "x y phi"},
                                   {7, true, true, "t x y z yaw pitch roll"},
                                   {6, false, true, "x y z yaw pitch roll"}};
constexpr const char* kLayoutList =
    "4 columns 't x y phi', 3 'x y phi', 7 't x y z yaw pitch roll' or 6 'x y z yaw pitch roll'";

const TextLayout* layoutOf(int columns) {
  for (const auto& l : kLayouts) {
    if (l.columns == columns) return &l;
  }
  return nullptr;
}

}  // namespace

// Times beyond this are no recording of a robot or a UAV: 1e10 s covers UNIX time (coordinates:
// kMaxPathCoordinate).
constexpr double kMaxPathTime = 1e10;
// Samples closer than this in time count as a repeated timestamp.
constexpr double kMinSampleSpacing = 1e-6;

void checkMagnitudes(const TimedPosition& p, const std::string& where) {
  if (std::abs(p.t) > kMaxPathTime) {
    throw DataError(where + ": time " + std::to_string(p.t) + " s is out of range (|t| <= 1e10 s)");
  }
  for (const double c : {p.x, p.y, p.z}) {
    if (std::abs(c) > kMaxPathCoordinate) {
      std::ostringstream o;
      o << where << ": coordinate " << c << " m is out of range (|x|, |y|, |z| <= 1e7 m)";
      throw DataError(o.str());
    }
  }
}

void checkPathSamples(LoadedPath& path, const std::string& source, double max_gap_s,
                      const char* entry_word) {
  auto& s = path.samples;
  if (s.empty()) throw DataError(source + ": no path samples found");
  if (s.size() > kMaxPathSamples) {
    throw DataError(source + ": more than " + std::to_string(kMaxPathSamples) +
                    " path samples (thin the recording)");
  }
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
    checkMagnitudes(s[i], source + ": " + entry);
    if (!kept.empty()) {
      const double dt = s[i].t - kept.back().t;
      if (std::abs(dt) < kMinSampleSpacing) {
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
  return parseTextPath(readInputFile(path, "a text path file", kMaxTextPathBytes, InputKind::kData),
                       path, options);
}

LoadedPath parseTextPath(const std::string& text, const std::string& path,
                         const PathLoadOptions& options) {
  LoadedPath out;
  int columns = 0;
  size_t lineno = 0;
  for (size_t from = 0; from < text.size();) {
    const size_t nl = text.find('\n', from);
    const std::string line = text.substr(from, nl == std::string::npos ? nl : nl - from);
    from = nl == std::string::npos ? text.size() : nl + 1;
    ++lineno;
    const std::string where = path + ":" + std::to_string(lineno);
    if (line.find('\0') != std::string::npos) {
      throw DataError(where + ": NUL byte: binary data, not a text path");
    }
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#' || line[first] == '%') continue;
    const std::vector<double> v = numbersOf(line, where);
    if (columns == 0) columns = static_cast<int>(v.size());
    const TextLayout* layout = layoutOf(columns);
    if (static_cast<int>(v.size()) != columns || !layout) {
      throw DataError(where + ": expected " + kLayoutList + ", got " + std::to_string(v.size()) +
                      " columns");
    }
    if (!layout->timed && options.text_rate_hz <= 0) {
      throw DataError(where + ": rows '" + layout->name + "' have no time; set " +
                      "reference.text_rate_hz");
    }
    if (out.samples.size() >= kMaxPathSamples) {
      throw DataError(where + ": more than " + std::to_string(kMaxPathSamples) +
                      " path samples (thin the recording)");
    }
    const size_t k = out.samples.size();
    const double t = layout->timed ? v[0] : static_cast<double>(k) / options.text_rate_hz;
    const size_t o = layout->timed ? 1 : 0;
    out.samples.push_back({t, v[o], v[o + 1], layout->z ? v[o + 2] : 0.0});
    checkMagnitudes(out.samples.back(), where);
    out.headings.push_back(v[o + (layout->z ? 3 : 2)]);  // phi, or yaw of a CPose3D row
    out.entries.push_back(lineno);
  }
  if (const TextLayout* layout = layoutOf(columns))
    out.format = std::string("text ") + layout->name;
  checkPathSamples(out, path, options.max_gap_s, "line");
  return out;
}

}  // namespace agtrack
