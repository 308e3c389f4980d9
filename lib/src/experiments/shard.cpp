#include "agtrack/sim/shard.hpp"

#include <algorithm>
#include <stdexcept>

#include "agtrack/io/config.hpp"

namespace agtrack {

int parsePlainIndex(const std::string& text) {
  if (text.empty() || text.size() > 9 || (text.size() > 1 && text[0] == '0')) return -1;
  if (!std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return -1;
  }
  return std::stoi(text);
}

ShardSpec parseShardSpec(const std::string& text, const char* array_task_id) {
  const std::string where = "--shard '" + text + "'";
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) {
    throw ConfigError(where + ": expected I/N (shard I of N, 0 <= I < N) or auto/N");
  }
  const std::string index_text = text.substr(0, slash);
  ShardSpec s;
  s.count = parsePlainIndex(text.substr(slash + 1));
  if (s.count < 1 || s.count > kMaxShards) {
    throw ConfigError(where + ": the shard count N must be an integer in [1, " +
                      std::to_string(kMaxShards) + "]");
  }
  if (index_text == "auto") {
    if (array_task_id == nullptr) {
      throw ConfigError(where + ": SLURM_ARRAY_TASK_ID is not set (auto is for the tasks of a " +
                        "Slurm job array; outside one give the index, e.g. --shard 0/" +
                        std::to_string(s.count) + ")");
    }
    s.index = parsePlainIndex(array_task_id);
    if (s.index < 0 || s.index >= s.count) {
      throw ConfigError(where + ": SLURM_ARRAY_TASK_ID = '" + array_task_id +
                        "' is not a shard index in [0, " + std::to_string(s.count - 1) +
                        "] (submit the array with --array=0-" + std::to_string(s.count - 1) + ")");
    }
    return s;
  }
  s.index = parsePlainIndex(index_text);
  if (s.index < 0 || s.index >= s.count) {
    throw ConfigError(where + ": the shard index I must be an integer in [0, " +
                      std::to_string(s.count - 1) + "] (shards are numbered from 0)");
  }
  return s;
}

std::vector<int> shardRuns(int runs, const ShardSpec& s) {
  if (s.count < 1 || s.index < 0 || s.index >= s.count) {
    throw std::invalid_argument("shardRuns: no shard " + describeShard(s));
  }
  std::vector<int> mine;
  for (int r = s.index; r < runs; r += s.count) mine.push_back(r);
  return mine;
}

std::string describeShard(const ShardSpec& s) {
  return std::to_string(s.index) + "/" + std::to_string(s.count);
}

}  // namespace agtrack
