// --shard I/N and agtrack merge through the CLI: the merged report equals the unsharded one byte
// for byte (output.record_timing=false), and unfinished shards stop the merge by name.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "agtrack/cli/app.hpp"
#include "test_util.hpp"

namespace agtrack {
namespace fs = std::filesystem;
namespace {

using Args = std::vector<std::string>;

int run(const Args& args, std::string* text = nullptr) {
  std::ostringstream out, err;
  const int code = runApp(args, out, err);
  if (text) *text = out.str() + err.str();
  return code;
}

Args with(Args head, const fs::path& out, const Args& tail = {}) {
  for (const char* s :
       {"--quiet", "--set", "simulation.duration_s=1", "--set", "metrics.steady_state_start_s=0.5",
        "--set", "output.record_timing=false"}) {
    head.emplace_back(s);
  }
  head.insert(head.end(), tail.begin(), tail.end());
  head.push_back("--out");
  head.push_back(out.string());
  return head;
}

// Every file under dir but the shards, by relative path.
std::map<std::string, std::string> report(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator();
       ++it) {
    if (it->path().filename() == "shards") {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file()) continue;
    std::ifstream f(it->path(), std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    files[fs::relative(it->path(), dir).string()] = ss.str();
  }
  return files;
}

void expectSameReport(const fs::path& want, const fs::path& got) {
  const auto a = report(want), b = report(got);
  ASSERT_FALSE(a.empty());
  std::vector<std::string> names_a, names_b;
  for (const auto& f : a) names_a.push_back(f.first);
  for (const auto& f : b) names_b.push_back(f.first);
  ASSERT_EQ(names_a, names_b) << got;
  for (const auto& [name, text] : a) EXPECT_TRUE(text == b.at(name)) << got / name << " differs";
}

const Args kSweep = {"sweep", "--set-grid", "mpc.horizon=5,8,12", "--set-grid",
                     "observer.enabled=true,false"};
const Args kMonteCarlo = {"montecarlo", "--runs", "5", "--random-phase", "--noise"};

class ShardCli : public ::testing::Test {
 protected:
  fs::path freshDir(const std::string& name) const { return scratch_.fresh(name); }

  // Runs `command` unsharded and as N = 1, 3 and 4 shards plus merge; every report is identical.
  void expectShardedEqualsUnsharded(const std::string& name, const Args& command,
                                    const std::string& table) const {
    const fs::path single = freshDir(name + "_single");
    std::string text;
    ASSERT_EQ(run(with(command, single), &text), kExitOk) << text;
    ASSERT_TRUE(fs::exists(single / table));
    for (int n : {1, 3, 4}) {
      const fs::path dir = freshDir(name + "_" + std::to_string(n));
      for (int i = n - 1; i >= 0; --i) {  // any order: a shard's runs do not depend on the others
        const std::string shard = std::to_string(i) + "/" + std::to_string(n);
        ASSERT_EQ(run(with(command, dir, {"--shard", shard}), &text), kExitOk) << text;
        EXPECT_NE(text.find("shard " + shard), std::string::npos) << text;
        EXPECT_FALSE(fs::exists(dir / table)) << "a shard writes no report";
      }
      ASSERT_EQ(run({"merge", dir.string()}, &text), kExitOk) << text;
      EXPECT_NE(text.find("merged " + std::to_string(n) + " shards"), std::string::npos) << text;
      expectSameReport(single, dir);
    }
  }

 private:
  test::ScratchDir scratch_{"agtrack_shard_cli_"};
};

TEST_F(ShardCli, MergedSweepEqualsTheUnshardedSweepForOneThreeAndFourShards) {
  expectShardedEqualsUnsharded("sweep", kSweep, "sweep.md");
}

TEST_F(ShardCli, MergedMonteCarloEqualsTheUnshardedRunForOneThreeAndFourShards) {
  expectShardedEqualsUnsharded("mc", kMonteCarlo, "montecarlo.md");
}

TEST_F(ShardCli, MergedCompareEqualsTheUnshardedCompareWithRunFoldersAndPlots) {
  const Args compare = {"compare", "--variants", "mpc_do,kanayama,mpc"};
  const fs::path single = freshDir("compare_single"), dir = freshDir("compare_2");
  std::string text;
  ASSERT_EQ(run(with(compare, single), &text), kExitOk) << text;
  for (const char* shard : {"0/2", "1/2"}) {
    ASSERT_EQ(run(with(compare, dir, {"--shard", shard}), &text), kExitOk) << text;
  }
  ASSERT_EQ(run({"merge", dir.string()}, &text), kExitOk) << text;
  expectSameReport(single, dir);
  EXPECT_TRUE(fs::exists(dir / "kanayama" / "run.csv"));
  EXPECT_TRUE(fs::exists(dir / "plots" / "top_view.png"));
}

TEST_F(ShardCli, AMissingOrHalfWrittenShardFailsTheMergeByNameUntilItIsRerun) {
  const fs::path single = freshDir("rerun_single"), dir = freshDir("rerun_4");
  std::string text;
  ASSERT_EQ(run(with(kMonteCarlo, single), &text), kExitOk) << text;
  for (int i : {0, 1, 3}) {  // shard 2 never ran
    ASSERT_EQ(run(with(kMonteCarlo, dir, {"--shard", std::to_string(i) + "/4"}), &text), kExitOk);
  }
  fs::remove(dir / "shards" / "1" / "complete");  // shard 1 died before its marker
  EXPECT_EQ(run({"merge", dir.string()}, &text), kExitUsage);
  for (const char* frag : {"shard 1/4", "incomplete", "shard 2/4", "missing", "--array=1-2"}) {
    EXPECT_NE(text.find(frag), std::string::npos) << "'" << text << "' lacks '" << frag << "'";
  }
  EXPECT_EQ(text.find("shard 0/4"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(dir / "montecarlo.md"));
  ASSERT_EQ(run(with(kMonteCarlo, dir, {"--shard", "2/4"}), &text), kExitOk) << text;
  EXPECT_EQ(run({"merge", dir.string()}, &text), kExitUsage);  // shard 1 still unfinished
  EXPECT_NE(text.find("shard 1/4"), std::string::npos) << text;
  {
    std::ofstream half(dir / "shards" / "3" / "metrics.txt", std::ios::trunc);
    half << "run 3\n";  // a file cut short
  }
  EXPECT_EQ(run({"merge", dir.string()}, &text), kExitUsage);
  EXPECT_NE(text.find("shard 3/4"), std::string::npos) << text;
  EXPECT_NE(text.find("damaged"), std::string::npos) << text;
  for (const char* shard : {"1/4", "3/4"}) {
    ASSERT_EQ(run(with(kMonteCarlo, dir, {"--shard", shard}), &text), kExitOk) << text;
  }
  ASSERT_EQ(run({"merge", dir.string()}, &text), kExitOk) << text;
  expectSameReport(single, dir);
}

TEST_F(ShardCli, ShardsOfAnotherExperimentAreRefused) {
  const fs::path dir = freshDir("mixed");
  std::string text;
  ASSERT_EQ(run(with(kMonteCarlo, dir, {"--shard", "0/2"}), &text), kExitOk) << text;
  ASSERT_EQ(run(with({"montecarlo", "--runs", "5", "--seed", "2"}, dir, {"--shard", "1/2"}), &text),
            kExitOk);
  EXPECT_EQ(run({"merge", dir.string()}, &text), kExitUsage);
  EXPECT_NE(text.find("from another experiment"), std::string::npos) << text;
}

TEST_F(ShardCli, AutoTakesTheShardIndexFromTheSlurmArrayTask) {
  const fs::path dir = freshDir("auto");
  std::string text;
  ASSERT_EQ(setenv("SLURM_ARRAY_TASK_ID", "1", 1), 0);
  EXPECT_EQ(run(with(kMonteCarlo, dir, {"--shard", "auto/2"}), &text), kExitOk) << text;
  EXPECT_NE(text.find("shard 1/2"), std::string::npos) << text;
  EXPECT_TRUE(fs::exists(dir / "shards" / "1" / "complete"));
  ASSERT_EQ(setenv("SLURM_ARRAY_TASK_ID", "2", 1), 0);
  EXPECT_EQ(run(with(kMonteCarlo, dir, {"--shard", "auto/2"}), &text), kExitUsage);
  EXPECT_NE(text.find("SLURM_ARRAY_TASK_ID = '2'"), std::string::npos) << text;
  ASSERT_EQ(unsetenv("SLURM_ARRAY_TASK_ID"), 0);
  EXPECT_EQ(run(with(kMonteCarlo, dir, {"--shard", "auto/2"}), &text), kExitUsage);
  EXPECT_NE(text.find("SLURM_ARRAY_TASK_ID is not set"), std::string::npos) << text;
}

TEST_F(ShardCli, BadShardSpecsAndMergeArgumentsAreUsageErrors) {
  const fs::path dir = freshDir("usage");
  std::string text;
  EXPECT_EQ(run(with(kMonteCarlo, dir, {"--shard", "4/4"}), &text), kExitUsage);
  EXPECT_NE(text.find("--shard '4/4'"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(dir)) << "nothing written for a bad --shard";
  EXPECT_EQ(run(with(kSweep, dir, {"--shard", "0/0"}), &text), kExitUsage);
  EXPECT_EQ(run({"merge"}, &text), kExitUsage);
  EXPECT_NE(text.find("exactly one OUT folder"), std::string::npos) << text;
  EXPECT_EQ(run({"merge", "a", "b"}, &text), kExitUsage);
  EXPECT_EQ(run({"merge", dir.string(), "--set", "mpc.horizon=5"}, &text), kExitUsage);
  EXPECT_EQ(run({"merge", dir.string()}, &text), kExitUsage);
  EXPECT_NE(text.find("nothing to merge"), std::string::npos) << text;
}

}  // namespace
}  // namespace agtrack
