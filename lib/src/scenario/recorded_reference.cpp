#include <filesystem>

#include "agtrack/io/path_loader.hpp"
#include "agtrack/sim/scenario.hpp"
#include "io/option_bindings.hpp"

namespace agtrack {

std::unique_ptr<SampledReference> buildRecordedReference(
    const Config& c, std::vector<std::string>& warnings,
    const std::function<void(size_t)>& load_progress) {
  const ReferenceOptions r = referenceOptions(c);
  const bool rawlog = r.type == ReferenceType::kRawlog;
  if (r.file.empty()) {
    throw ConfigError(c.source() +
                      " [reference] file: required for type = " + (rawlog ? "rawlog" : "text"));
  }
  if (!std::filesystem::exists(r.file)) {
    throw ConfigError(c.source() + " [reference] file = " + r.file + ": no such file");
  }
  PathLoadOptions o;
  o.label = r.label;
  o.text_rate_hz = r.text_rate_hz;
  o.rawlog_rate_hz = r.rawlog_rate_hz;
  o.max_gap_s = r.max_gap_s;
  o.progress = load_progress;
  LoadedPath path = rawlog ? loadRawlogPath(r.file, o) : loadTextPath(r.file, o);
  warnings.insert(warnings.end(), path.warnings.begin(), path.warnings.end());
  if (r.translate_to_start) {
    const double dx = r.x0 - path.samples.front().x;
    const double dy = r.y0 - path.samples.front().y;
    for (auto& s : path.samples) {
      s.x += dx;
      s.y += dy;
    }
  }
  SampledReferenceOptions so;
  so.smoothing_s = r.smoothing_s;
  so.stop_speed = r.stop_speed_mps;
  const std::string desc =
      path.format + " from " + r.file + " (" + std::to_string(path.samples.size()) + " samples)";
  return std::make_unique<SampledReference>(std::move(path.samples), so, desc);
}

}  // namespace agtrack
