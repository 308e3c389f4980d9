#pragma once
// The files of one shard of an experiment, and reading all shards back for `agtrack merge`.
// OUT/shards/I/ holds
//   experiment.txt  the experiment definition (experimentDefinition), written first
//   metrics.txt     the metrics of the shard's runs, lossless: "run r" (0-based) lines, each
//                   followed by "name value" lines with 17 significant digits
//   runs/<label>/   the runs' own folders (compare only)
//   complete        the completeness marker, written last
// Every file is written under a temporary name and renamed, so a shard folder without its marker
// holds no finished shard (interrupted, failed or still running).

#include <string>
#include <vector>

#include "agtrack/metrics/metrics.hpp"
#include "agtrack/sim/shard.hpp"

namespace agtrack {

/// out_dir/shards/<index>.
std::string shardDir(const std::string& out_dir, int index);

/// Prepares shard `s` in out_dir: creates its folder, removes an earlier marker first (so an
/// interrupted rerun never passes for a finished shard), then earlier results and run folders,
/// and writes experiment.txt. Throws std::runtime_error naming the path.
void beginShard(const std::string& out_dir, const ShardSpec& s, const std::string& definition);

/// Writes metrics.txt (metrics[k] is run runs[k] of `total_runs`) and then the marker: the shard,
/// the definition's hash, the run counts and the hash of metrics.txt. Throws std::runtime_error
/// naming the path; std::invalid_argument when `runs` is not shardRuns(total_runs, s).
void finishShard(const std::string& out_dir, const ShardSpec& s, const std::string& definition,
                 int total_runs, const std::vector<int>& runs, const std::vector<Metrics>& metrics);

/// The shards of one experiment, joined.
struct ShardSet {
  std::string definition;        ///< the experiment definition, the same in every shard
  int shard_count = 0;           ///< N
  std::vector<Metrics> metrics;  ///< every run's metrics, in run order
};

/// Reads out_dir/shards: shards 0..N-1 all present and complete, of one experiment (definition
/// hash) and one split (N and run count), each holding exactly its runs (shardRuns) with files
/// matching the hashes in its marker. Throws DataError listing every missing, incomplete, damaged
/// or foreign shard by folder, and saying how to rerun them. Files are read with size caps.
ShardSet readShards(const std::string& out_dir);

}  // namespace agtrack
