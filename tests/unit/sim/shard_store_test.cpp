#include "agtrack/sim/shard_store.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "agtrack/io/path_loader.hpp"
#include "test_util.hpp"

namespace agtrack {
namespace fs = std::filesystem;
namespace {

using test::expectThrowWith;

constexpr int kRuns = 7;

// Values that a printf with fewer digits, or a parser, would get wrong.
Metrics metricsOfRun(int r) {
  Metrics m;
  m.add("rms_position_error_m_ss", 0.1 * r + 1.0 / 3.0);
  m.add("tiny", 4.9406564584124654e-324 * (r + 1));  // subnormal
  m.add("negative_zero", -0.0);
  m.add("missing_value", std::numeric_limits<double>::quiet_NaN());
  m.add("unbounded",
        r % 2 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity());
  m.add("steps", 3000.0 + r);
  return m;
}

void writeShard(const fs::path& out, int index, int count, const std::string& definition = "def\n",
                int runs = kRuns) {
  const ShardSpec s{index, count};
  beginShard(out.string(), s, definition);
  const std::vector<int> mine = shardRuns(runs, s);
  std::vector<Metrics> metrics;
  for (int r : mine) metrics.push_back(metricsOfRun(r));
  finishShard(out.string(), s, definition, runs, mine, metrics);
}

void writeAll(const fs::path& out, int count) {
  for (int i = 0; i < count; ++i) writeShard(out, i, count);
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

class ShardStore : public ::testing::Test {
 protected:
  fs::path freshDir(const std::string& name) const { return scratch_.fresh(name); }

 private:
  test::ScratchDir scratch_{"agtrack_shard_store_"};
};

TEST_F(ShardStore, MetricsReadBackBitForBitForAnyShardCount) {
  for (int count : {1, 3, 4, 9}) {
    const fs::path out = freshDir("roundtrip" + std::to_string(count));
    writeAll(out, count);
    const ShardSet set = readShards(out.string());
    EXPECT_EQ(set.definition, "def\n");
    EXPECT_EQ(set.shard_count, count);
    ASSERT_EQ(set.metrics.size(), static_cast<std::size_t>(kRuns));
    for (int r = 0; r < kRuns; ++r) {
      const Metrics expected = metricsOfRun(r);
      const auto& want = expected.values();
      const auto& got = set.metrics[static_cast<std::size_t>(r)].values();
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t k = 0; k < want.size(); ++k) {
        EXPECT_EQ(got[k].first, want[k].first);
        if (std::isnan(want[k].second)) {
          EXPECT_TRUE(std::isnan(got[k].second));
        } else {
          EXPECT_TRUE(sameBits(got[k].second, want[k].second)) << want[k].first << " run " << r;
        }
      }
    }
  }
}

TEST_F(ShardStore, MissingIncompleteAndDamagedShardsAreAllNamedAndRerunFixesThem) {
  const fs::path out = freshDir("broken");
  writeAll(out, 4);
  fs::remove_all(out / "shards" / "1");
  fs::remove(out / "shards" / "2" / "complete");
  {
    std::ofstream truncate(out / "shards" / "3" / "metrics.txt", std::ios::trunc);
    truncate << "run 3\nsteps 30";
  }
  expectThrowWith<DataError>(
      [&] { readShards(out.string()); },
      {"cannot merge the 4 shards", "shard 1/4 (", "shards/1): missing", "shard 2/4 (",
       "incomplete: no 'complete' marker", "shard 3/4 (", "damaged: metrics.txt",
       "rerun shard(s) 1-3", "--shard I/4", "--array=1-3"});
  const std::string msg = test::errorMessage<DataError>([&] { readShards(out.string()); });
  EXPECT_EQ(msg.find("shard 0/4"), std::string::npos) << msg;
  for (int i : {1, 2, 3}) writeShard(out, i, 4);
  EXPECT_EQ(readShards(out.string()).metrics.size(), static_cast<std::size_t>(kRuns));
}

TEST_F(ShardStore, AShardOfAnotherExperimentOrSplitIsNamed) {
  const fs::path out = freshDir("foreign");
  writeAll(out, 4);
  writeShard(out, 2, 4, "another experiment\n");
  expectThrowWith<DataError>(
      [&] { readShards(out.string()); },
      {"shard 2/4 (", "from another experiment or split", "rerun shard(s) 2"});
  writeShard(out, 2, 4, "def\n", kRuns + 1);  // same definition text, other run count
  expectThrowWith<DataError>([&] { readShards(out.string()); }, {"shard 2/4 (", "8 runs"});
  writeShard(out, 2, 4);
  writeShard(out, 4, 5);  // left over from a split into 5
  expectThrowWith<DataError>([&] { readShards(out.string()); },
                             {"shards/4: not one of the 4 shards"});
  fs::remove_all(out / "shards" / "4");
  EXPECT_NO_THROW(readShards(out.string()));
}

TEST_F(ShardStore, ManyMissingShardsAreListedUpToTwentyWithTheArrayToRerun) {
  const fs::path out = freshDir("many");
  writeShard(out, 0, 30);
  writeShard(out, 5, 30);
  const std::string msg = test::errorMessage<DataError>([&] { readShards(out.string()); });
  EXPECT_NE(msg.find("shard 21/30 ("), std::string::npos) << msg;  // the 20th problem
  EXPECT_EQ(msg.find("shard 22/30 ("), std::string::npos) << msg;
  EXPECT_NE(msg.find("... and 8 more"), std::string::npos) << msg;
  EXPECT_NE(msg.find("--array=1-4,6-29 "), std::string::npos) << msg;
}

TEST_F(ShardStore, ARestartedShardIsIncompleteUntilItFinishes) {
  const fs::path out = freshDir("restart");
  writeAll(out, 2);
  beginShard(out.string(), {1, 2}, "def\n");  // interrupted before finishShard
  expectThrowWith<DataError>([&] { readShards(out.string()); }, {"shard 1/2 (", "incomplete"});
  EXPECT_FALSE(fs::exists(out / "shards" / "1" / "metrics.txt"));
}

TEST_F(ShardStore, EditedFilesAndOversizedMarkersAreRejected) {
  const fs::path out = freshDir("edited");
  writeAll(out, 2);
  {
    std::ofstream def(out / "shards" / "1" / "experiment.txt", std::ios::app);
    def << "x";
  }
  expectThrowWith<DataError>([&] { readShards(out.string()); },
                             {"shard 1/2 (", "damaged: experiment.txt"});
  writeShard(out, 1, 2);
  {
    std::ofstream marker(out / "shards" / "1" / "complete", std::ios::trunc);
    marker << "agtrack shard 1/2 complete: experiment 0, runs 3 of 7\n";
  }
  expectThrowWith<DataError>([&] { readShards(out.string()); },
                             {"shard 1/2 (", "damaged: its 'complete' is unreadable"});
  {
    std::ofstream marker(out / "shards" / "1" / "complete", std::ios::trunc);
    marker << std::string(5000, 'x');
  }
  expectThrowWith<DataError>([&] { readShards(out.string()); },
                             {"complete: 5000 bytes, more than the 4096"});
}

TEST_F(ShardStore, NothingToMergeIsAnErrorNamingTheFolder) {
  const fs::path out = freshDir("empty");
  expectThrowWith<DataError>([&] { readShards(out.string()); }, {"nothing to merge", "shards"});
  beginShard(out.string(), {0, 2}, "def\n");
  expectThrowWith<DataError>([&] { readShards(out.string()); },
                             {"no complete shard", "1 shard folders"});
}

TEST_F(ShardStore, FinishShardRejectsRunsOfAnotherShard) {
  const fs::path out = freshDir("wrongruns");
  beginShard(out.string(), {1, 2}, "def\n");
  EXPECT_THROW(finishShard(out.string(), {1, 2}, "def\n", 4, {0, 2}, {Metrics(), Metrics()}),
               std::invalid_argument);
  EXPECT_THROW(finishShard(out.string(), {1, 2}, "def\n", 4, {1, 3}, {Metrics()}),
               std::invalid_argument);
}

}  // namespace
}  // namespace agtrack
