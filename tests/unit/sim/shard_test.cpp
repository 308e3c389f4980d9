#include "agtrack/sim/shard.hpp"

#include <gtest/gtest.h>

#include <numeric>

#include "agtrack/io/config.hpp"
#include "test_util.hpp"

namespace agtrack {
namespace {

using test::expectThrowWith;

TEST(ParseShardSpec, IndexAndCountAreRead) {
  const ShardSpec s = parseShardSpec("2/4", nullptr);
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(parseShardSpec("0/1", nullptr).count, 1);
  EXPECT_EQ(parseShardSpec("9999/10000", nullptr).index, 9999);
  EXPECT_EQ(describeShard(s), "2/4");
}

TEST(ParseShardSpec, AutoTakesTheIndexFromTheArrayTaskId) {
  EXPECT_EQ(parseShardSpec("auto/4", "3").index, 3);
  EXPECT_EQ(parseShardSpec("auto/4", "0").index, 0);
  expectThrowWith<ConfigError>([] { parseShardSpec("auto/4", nullptr); },
                               {"'auto/4'", "SLURM_ARRAY_TASK_ID is not set", "--shard 0/4"});
  expectThrowWith<ConfigError>([] { parseShardSpec("auto/4", "4"); },
                               {"SLURM_ARRAY_TASK_ID = '4'", "[0, 3]", "--array=0-3"});
  expectThrowWith<ConfigError>([] { parseShardSpec("auto/4", "x"); }, {"= 'x'"});
  expectThrowWith<ConfigError>([] { parseShardSpec("auto/4", ""); }, {"= ''"});
}

TEST(ParseShardSpec, MalformedOrOutOfRangeSpecsAreRejectedByName) {
  for (const char* bad :
       {"4/4", "5/4", "-1/4", "+1/4", " 1/4", "1 /4", "01/4", "1.0/4", "a/4", "/4", "1e0/4"}) {
    expectThrowWith<ConfigError>([&] { parseShardSpec(bad, nullptr); },
                                 {"'", "index I must be an integer in [0, 3]"});
  }
  for (const char* bad : {"0/0", "0/-1", "0/10001", "0/04", "0/", "0/4x", "0/4/2", "0/1e3"}) {
    expectThrowWith<ConfigError>([&] { parseShardSpec(bad, nullptr); },
                                 {bad, "count N must be an integer in [1, 10000]"});
  }
  for (const char* bad : {"", "4", "auto", "two of four"}) {
    expectThrowWith<ConfigError>([&] { parseShardSpec(bad, nullptr); }, {"expected I/N"});
  }
}

TEST(ShardRuns, ShardsPartitionTheRunsRoundRobin) {
  EXPECT_EQ(shardRuns(10, {1, 4}), (std::vector<int>{1, 5, 9}));
  EXPECT_EQ(shardRuns(10, {3, 4}), (std::vector<int>{3, 7}));
  EXPECT_EQ(shardRuns(2, {3, 4}), std::vector<int>{});  // more shards than runs: some are empty
  EXPECT_EQ(shardRuns(0, {0, 1}), std::vector<int>{});
  for (int n : {1, 2, 3, 7, 20}) {
    std::vector<int> seen(17, 0);
    for (int i = 0; i < n; ++i) {
      const auto runs = shardRuns(17, {i, n});
      EXPECT_TRUE(std::is_sorted(runs.begin(), runs.end()));
      for (int r : runs) ++seen[static_cast<std::size_t>(r)];
      // Balanced: sizes differ by at most one.
      EXPECT_LE(std::abs(static_cast<int>(runs.size()) * n - 17), n) << i << "/" << n;
    }
    EXPECT_EQ(seen, std::vector<int>(17, 1)) << "N = " << n;
  }
  std::vector<int> all(5);
  std::iota(all.begin(), all.end(), 0);
  EXPECT_EQ(shardRuns(5, {}), all);
  EXPECT_THROW(shardRuns(5, {0, 0}), std::invalid_argument);
  EXPECT_THROW(shardRuns(5, {2, 2}), std::invalid_argument);
}

TEST(ParsePlainIndex, OnlyCanonicalDecimalIndices) {
  EXPECT_EQ(parsePlainIndex("0"), 0);
  EXPECT_EQ(parsePlainIndex("123456789"), 123456789);
  for (const char* bad : {"", "-1", "+1", "01", " 1", "1 ", "1234567890", "0x1", "1.0"}) {
    EXPECT_EQ(parsePlainIndex(bad), -1) << bad;
  }
}

}  // namespace
}  // namespace agtrack
