#include "agtrack/sim/shard_store.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "agtrack/io/path_loader.hpp"
#include "agtrack/io/run_output.hpp"
#include "agtrack/sim/batch.hpp"
#include "agtrack/sim/experiment.hpp"
#include "report_table.hpp"

namespace agtrack {

namespace fs = std::filesystem;

namespace {

constexpr const char* kDefinitionFile = "experiment.txt";
constexpr const char* kMetricsFile = "metrics.txt";
constexpr const char* kMarkerFile = "complete";
constexpr std::uintmax_t kMaxDefinitionBytes = 4u << 20;  // an effective ini is ~20 kB
constexpr std::uintmax_t kMaxMetricsBytes = 256u << 20;   // 100000 runs of ~40 metrics
constexpr std::uintmax_t kMaxMarkerBytes = 4096;

struct Marker {
  ShardSpec shard;
  std::string experiment_hash;
  int runs = 0;
  int total_runs = 0;
  std::string metrics_hash;
};

std::string markerText(const Marker& m) {
  return "agtrack shard " + describeShard(m.shard) + " complete: experiment " + m.experiment_hash +
         ", runs " + std::to_string(m.runs) + " of " + std::to_string(m.total_runs) + ", metrics " +
         m.metrics_hash + "\n";
}

// Only the exact text markerText writes parses.
std::optional<Marker> parseMarker(const std::string& text) {
  Marker m;
  char experiment[17] = {}, metrics[17] = {};
  if (std::sscanf(text.c_str(),
                  "agtrack shard %d/%d complete: experiment %16[0-9a-f], runs %d of %d, "
                  "metrics %16[0-9a-f]",
                  &m.shard.index, &m.shard.count, experiment, &m.runs, &m.total_runs,
                  metrics) != 6) {
    return std::nullopt;
  }
  m.experiment_hash = experiment;
  m.metrics_hash = metrics;
  const bool sane = m.shard.count >= 1 && m.shard.count <= kMaxShards && m.shard.index >= 0 &&
                    m.shard.index < m.shard.count && m.total_runs >= 0 &&
                    m.total_runs <= kMaxBatchRuns && m.runs >= 0 && m.runs <= m.total_runs;
  if (!sane || markerText(m) != text) return std::nullopt;
  return m;
}

// The whole file, or nullopt when it does not exist; DataError when larger than `cap`.
std::optional<std::string> readCapped(const fs::path& path, std::uintmax_t cap) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw DataError(path.string() + ": cannot read: " + ec.message());
  if (size > cap) {
    throw DataError(path.string() + ": " + std::to_string(size) + " bytes, more than the " +
                    std::to_string(cap) + " such a file can have");
  }
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  if (!in) throw DataError(path.string() + ": read error");
  return ss.str();
}

std::string metricsText(const std::vector<int>& runs, const std::vector<Metrics>& metrics) {
  std::string text;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    text += "run " + std::to_string(runs[k]) + "\n";
    for (const auto& [name, value] : metrics[k].values()) {
      text += name + " " + formatRoundTrip(value) + "\n";
    }
  }
  return text;
}

bool isMetricName(const std::string& s) {
  return !s.empty() && s.find_first_not_of(
                           "abcdefghijklmnopqrstuvwxyz"
                           "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") == std::string::npos;
}

// metrics.txt back to (run, metrics) pairs; DataError naming file:line.
std::vector<std::pair<int, Metrics>> parseMetrics(const std::string& text,
                                                  const std::string& where) {
  std::vector<std::pair<int, Metrics>> runs;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string at = where + ":" + std::to_string(number) + ": ";
    const std::size_t space = line.find(' ');
    const std::string name = line.substr(0, space),
                      value = space == std::string::npos ? "" : line.substr(space + 1);
    if (name == "run") {
      const int r = parsePlainIndex(value);
      if (r < 0 || (!runs.empty() && r <= runs.back().first)) {
        throw DataError(at + "'" + line + "': expected 'run R' with R increasing");
      }
      runs.emplace_back(r, Metrics());
      continue;
    }
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (runs.empty() || !isMetricName(name) || value.empty() ||
        end != value.c_str() + value.size()) {
      throw DataError(at + "'" + line + "': expected 'metric value' after a 'run R' line");
    }
    if (runs.back().second.has(name)) throw DataError(at + "metric '" + name + "' repeated");
    runs.back().second.add(name, v);
  }
  return runs;
}

// A numbered folder under shards/ and its marker (nullopt: none, or not one agtrack writes).
struct FoundShard {
  fs::path dir;
  bool has_marker_file = false;
  std::optional<Marker> marker;
};

std::map<int, FoundShard> scanShards(const fs::path& root) {
  std::map<int, FoundShard> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(root, ec)) {
    const std::string name = entry.path().filename().string();
    const int index = parsePlainIndex(name);
    if (!entry.is_directory() || index < 0) continue;  // not a shard folder
    FoundShard f;
    f.dir = entry.path();
    const auto text = readCapped(f.dir / kMarkerFile, kMaxMarkerBytes);
    f.has_marker_file = text.has_value();
    if (text) f.marker = parseMarker(*text);
    found[index] = f;
  }
  if (ec) throw DataError(root.string() + ": cannot list: " + ec.message());
  return found;
}

// Checks one shard against the reference marker and stores its metrics; DataError says why not.
void readShard(const FoundShard& f, int index, const Marker& ref, ShardSet& set) {
  if (!f.has_marker_file) {
    throw DataError("incomplete: no '" + std::string(kMarkerFile) +
                    "' marker (interrupted, failed or still running)");
  }
  if (!f.marker) throw DataError("damaged: its '" + std::string(kMarkerFile) + "' is unreadable");
  const Marker& m = *f.marker;
  if (m.shard.index != index)
    throw DataError("damaged: its marker is for shard " + describeShard(m.shard));
  if (m.shard.count != ref.shard.count || m.total_runs != ref.total_runs ||
      m.experiment_hash != ref.experiment_hash) {
    throw DataError("from another experiment or split (shard " + describeShard(m.shard) +
                    " of experiment " + m.experiment_hash + " with " +
                    std::to_string(m.total_runs) + " runs; shard " + describeShard(ref.shard) +
                    " is of experiment " + ref.experiment_hash + " with " +
                    std::to_string(ref.total_runs) + " runs)");
  }
  const auto definition = readCapped(f.dir / kDefinitionFile, kMaxDefinitionBytes);
  if (!definition || textHash(*definition) != m.experiment_hash) {
    throw DataError("damaged: " + std::string(kDefinitionFile) +
                    " is missing or does not match the marker");
  }
  const auto text = readCapped(f.dir / kMetricsFile, kMaxMetricsBytes);
  if (!text || textHash(*text) != m.metrics_hash) {
    throw DataError("damaged: " + std::string(kMetricsFile) +
                    " is missing, truncated or edited (it does not match the marker)");
  }
  const auto runs = parseMetrics(*text, (f.dir / kMetricsFile).string());
  std::vector<int> indices;
  for (const auto& r : runs) indices.push_back(r.first);
  if (indices != shardRuns(m.total_runs, m.shard) || static_cast<int>(runs.size()) != m.runs) {
    throw DataError("damaged: " + std::string(kMetricsFile) +
                    " does not hold exactly the shard's runs");
  }
  set.definition = *definition;
  for (const auto& [r, metrics] : runs) set.metrics[static_cast<std::size_t>(r)] = metrics;
}

// The split most complete shards agree on (N, experiment, run count; ties: the lowest shard's), so
// one stray shard of another experiment is the one named, not all the others. nullptr: none.
const Marker* referenceMarker(const std::map<int, FoundShard>& found) {
  std::map<std::string, int> votes;
  auto key = [](const Marker& m) {
    return std::to_string(m.shard.count) + " " + std::to_string(m.total_runs) + " " +
           m.experiment_hash;
  };
  for (const auto& entry : found) {
    if (entry.second.marker) ++votes[key(*entry.second.marker)];
  }
  const Marker* best = nullptr;
  for (const auto& entry : found) {
    const auto& m = entry.second.marker;
    if (m && (!best || votes[key(*m)] > votes[key(*best)])) best = &*m;
  }
  return best;
}

// "0-3,7,9-10": the form of sbatch --array.
std::string indexRanges(const std::vector<int>& indices) {
  std::string out;
  for (std::size_t k = 0; k < indices.size();) {
    std::size_t end = k;
    while (end + 1 < indices.size() && indices[end + 1] == indices[end] + 1) ++end;
    out += (out.empty() ? "" : ",") + std::to_string(indices[k]);
    if (end > k) out += "-" + std::to_string(indices[end]);
    k = end + 1;
  }
  return out;
}

// One message for every problem (the first kMaxListed of them), and the shards to rerun.
[[noreturn]] void throwMergeError(const std::string& out_dir, const fs::path& root, int count,
                                  const std::vector<std::string>& problems,
                                  const std::vector<int>& rerun) {
  constexpr std::size_t kMaxListed = 20;
  std::string msg =
      out_dir + ": cannot merge the " + std::to_string(count) + " shards in " + root.string() + ":";
  for (std::size_t k = 0; k < problems.size() && k < kMaxListed; ++k) msg += "\n  " + problems[k];
  if (problems.size() > kMaxListed) {
    msg += "\n  ... and " + std::to_string(problems.size() - kMaxListed) + " more";
  }
  if (!rerun.empty()) {
    msg += "\nrerun shard(s) " + indexRanges(rerun) + " with the same command and --shard I/" +
           std::to_string(count) + " (on Slurm: sbatch --array=" + indexRanges(rerun) +
           " ...), then merge again";
  }
  throw DataError(msg);
}

}  // namespace

std::string shardDir(const std::string& out_dir, int index) {
  return (fs::path(out_dir) / "shards" / std::to_string(index)).string();
}

void beginShard(const std::string& out_dir, const ShardSpec& s, const std::string& definition) {
  const fs::path dir = shardDir(out_dir, s.index);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error(dir.string() + ": cannot create the shard folder: " + ec.message());
  for (const char* name : {kMarkerFile, kMetricsFile, "runs"}) {  // the marker first
    fs::remove_all(dir / name, ec);
    if (ec) throw std::runtime_error((dir / name).string() + ": cannot remove: " + ec.message());
  }
  writeFileAtomically((dir / kDefinitionFile).string(), definition);
}

void finishShard(const std::string& out_dir, const ShardSpec& s, const std::string& definition,
                 int total_runs, const std::vector<int>& runs,
                 const std::vector<Metrics>& metrics) {
  if (runs != shardRuns(total_runs, s) || metrics.size() != runs.size()) {
    throw std::invalid_argument("finishShard: the runs are not those of shard " + describeShard(s));
  }
  const fs::path dir = shardDir(out_dir, s.index);
  const std::string text = metricsText(runs, metrics);
  writeFileAtomically((dir / kMetricsFile).string(), text);
  const Marker m{s, textHash(definition), static_cast<int>(runs.size()), total_runs,
                 textHash(text)};
  writeFileAtomically((dir / kMarkerFile).string(), markerText(m));
}

ShardSet readShards(const std::string& out_dir) {
  const fs::path root = fs::path(out_dir) / "shards";
  std::error_code ec;
  if (!fs::is_directory(root, ec)) {
    throw DataError(out_dir + ": nothing to merge: no folder " + root.string() +
                    " (run the experiment with --shard I/N --out " + out_dir + " first)");
  }
  const std::map<int, FoundShard> found = scanShards(root);
  const Marker* ref = referenceMarker(found);
  if (!ref) {
    throw DataError(root.string() + ": no complete shard to merge (" +
                    std::to_string(found.size()) + " shard folders, none with a '" + kMarkerFile +
                    "' marker)");
  }
  ShardSet set;
  set.shard_count = ref->shard.count;
  set.metrics.resize(static_cast<std::size_t>(ref->total_runs));
  std::vector<std::string> problems;
  std::vector<int> rerun;
  for (int i = 0; i < set.shard_count; ++i) {
    const std::string name = "shard " + std::to_string(i) + "/" + std::to_string(set.shard_count) +
                             " (" + shardDir(out_dir, i) + "): ";
    const auto it = found.find(i);
    try {
      if (it == found.end()) throw DataError("missing");
      readShard(it->second, i, *ref, set);
    } catch (const DataError& e) {
      problems.push_back(name + e.what());
      rerun.push_back(i);
    }
  }
  for (const auto& [i, f] : found) {
    if (i >= set.shard_count) {
      problems.push_back(f.dir.string() + ": not one of the " + std::to_string(set.shard_count) +
                         " shards (left from another split? remove it)");
    }
  }
  if (!problems.empty()) throwMergeError(out_dir, root, set.shard_count, problems, rerun);
  return set;
}

}  // namespace agtrack
