#pragma once
// Splitting an experiment's runs into shards (`--shard I/N`), e.g. one per task of a Slurm job
// array, each run by its own process; `agtrack merge` joins them into one report.

#include <string>
#include <vector>

namespace agtrack {

/// The most shards one experiment can be split into.
inline constexpr int kMaxShards = 10000;

/// Shard `index` of `count` (0 <= index < count <= kMaxShards).
struct ShardSpec {
  int index = 0;
  int count = 1;
};

/// "I/N" (decimal digits without sign or leading zeros), or "auto/N" with I taken from
/// `array_task_id`, the value of SLURM_ARRAY_TASK_ID (nullptr when the variable is unset). Throws
/// ConfigError naming the text and the rule it broke: not of the form I/N, N outside [1,
/// kMaxShards], I outside [0, N), or "auto" without a task id.
ShardSpec parseShardSpec(const std::string& text, const char* array_task_id);

/// The runs (0-based, increasing) of shard `s` among `runs` runs: run r belongs to shard r mod N.
/// Round robin rather than contiguous blocks, so a sweep whose slowest axis changes the cost of a
/// run (a longer horizon) still gives every shard a similar load. A run's config, seed and
/// outputs do not depend on N: the shards only split the list.
std::vector<int> shardRuns(int runs, const ShardSpec& s);

/// "I/N".
std::string describeShard(const ShardSpec& s);

/// An index as --shard and the shard files write it: decimal digits without sign, blanks or
/// leading zeros, at most 9 of them. -1 for anything else.
int parsePlainIndex(const std::string& text);

}  // namespace agtrack
