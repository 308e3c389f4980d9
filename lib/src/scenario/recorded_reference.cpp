#include <filesystem>

#include "agtrack/io/path_loader.hpp"
#include "agtrack/sim/scenario.hpp"

namespace agtrack {

std::unique_ptr<SampledReference> buildRecordedReference(
    const Config& c, std::vector<std::string>& warnings,
    const std::function<void(size_t)>& load_progress) {
  const std::string type = c.getString("reference", "type");
  const std::string file = c.getPath("reference", "file");
  if (file.empty()) {
    throw ConfigError(c.source() + " [reference] file: required for type = " + type);
  }
  if (!std::filesystem::exists(file)) {
    throw ConfigError(c.source() + " [reference] file = " + file + ": no such file");
  }
  PathLoadOptions o;
  o.label = c.getString("reference", "label");
  o.text_rate_hz = c.getDouble("reference", "text_rate_hz");
  o.rawlog_rate_hz = c.getDouble("reference", "rawlog_rate_hz");
  o.max_gap_s = c.getDouble("reference", "max_gap_s");
  o.progress = load_progress;
  LoadedPath path = type == "rawlog" ? loadRawlogPath(file, o) : loadTextPath(file, o);
  warnings.insert(warnings.end(), path.warnings.begin(), path.warnings.end());
  if (c.getBool("reference", "translate_to_start")) {
    const double dx = c.getDouble("reference", "x0") - path.samples.front().x;
    const double dy = c.getDouble("reference", "y0") - path.samples.front().y;
    for (auto& s : path.samples) {
      s.x += dx;
      s.y += dy;
    }
  }
  SampledReferenceOptions so;
  so.smoothing_s = c.getDouble("reference", "smoothing_s");
  so.stop_speed = c.getDouble("reference", "stop_speed_mps");
  const std::string desc =
      path.format + " from " + file + " (" + std::to_string(path.samples.size()) + " samples)";
  return std::make_unique<SampledReference>(std::move(path.samples), so, desc);
}

}  // namespace agtrack
