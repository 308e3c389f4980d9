// agtrack compare / sweep / montecarlo through the CLI (short runs).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "agtrack/cli/app.hpp"

namespace agtrack {
namespace fs = std::filesystem;
namespace {

int run(const std::vector<std::string>& args, std::string* out_text = nullptr) {
  std::ostringstream out, err;
  const int code = runApp(args, out, err);
  if (out_text) *out_text = out.str() + err.str();
  return code;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

const std::vector<std::string> kShort = {"--quiet",
                                         "--set",
                                         "simulation.duration_s=3",
                                         "--set",
                                         "metrics.steady_state_start_s=2",
                                         "--set",
                                         "output.record_timing=false"};

std::vector<std::string> cmd(std::vector<std::string> head, const fs::path& out) {
  head.insert(head.end(), kShort.begin(), kShort.end());
  head.push_back("--out");
  head.push_back(out.string());
  return head;
}

TEST(CompareCli, WritesTablesPerVariantFoldersAndOverlayPlots) {
  const fs::path dir = fs::temp_directory_path() / "agtrack_cli_compare";
  fs::remove_all(dir);
  std::string text;
  ASSERT_EQ(run(cmd({"compare", "--variants", "mpc_do,kanayama"}, dir), &text), kExitOk) << text;
  const std::string md = slurp(dir / "comparison.md");
  EXPECT_NE(md.find("| 1 | mpc_do |"), std::string::npos) << md;
  EXPECT_NE(slurp(dir / "comparison.csv").find("kanayama"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "mpc_do" / "run.csv"));
  EXPECT_TRUE(fs::exists(dir / "plots" / "top_view.png"));
  EXPECT_EQ(run(cmd({"compare", "--variants", "mpc_do,bogus"}, dir), &text), kExitUsage);
  EXPECT_NE(text.find("bogus"), std::string::npos) << text;
}

TEST(SweepCli, WritesTheGridTableAndParetoPlot) {
  const fs::path dir = fs::temp_directory_path() / "agtrack_cli_sweep";
  fs::remove_all(dir);
  std::string text;
  ASSERT_EQ(run(cmd({"sweep", "--set-grid", "mpc.horizon=5,10"}, dir), &text), kExitOk) << text;
  const std::string md = slurp(dir / "sweep.md");
  EXPECT_NE(md.find("| 5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 10 |"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(dir / "pareto.png"));
  EXPECT_EQ(run(cmd({"sweep"}, dir), &text), kExitUsage);
  EXPECT_EQ(run(cmd({"sweep", "--set-grid", "mpc.horizon=0,5"}, dir), &text), kExitUsage);
  EXPECT_NE(text.find("mpc.horizon"), std::string::npos) << text;
}

TEST(MonteCarloCli, TablesAreIdenticalWithOneAndTwoThreads) {
  const fs::path a = fs::temp_directory_path() / "agtrack_cli_mc1";
  const fs::path b = fs::temp_directory_path() / "agtrack_cli_mc2";
  for (const auto& [dir, threads] : {std::pair{a, "1"}, std::pair{b, "2"}}) {
    fs::remove_all(dir);
    std::string text;
    ASSERT_EQ(
        run(cmd({"montecarlo", "--runs", "4", "--random-phase", "--noise", "--threads", threads},
                dir),
            &text),
        kExitOk)
        << text;
  }
  EXPECT_EQ(slurp(a / "montecarlo.csv"), slurp(b / "montecarlo.csv"));
  EXPECT_EQ(slurp(a / "montecarlo_runs.csv"), slurp(b / "montecarlo_runs.csv"));
  EXPECT_FALSE(slurp(a / "montecarlo.md").empty());
  std::string text;
  EXPECT_EQ(run(cmd({"montecarlo", "--runs", "x"}, a), &text), kExitUsage);
  EXPECT_EQ(run(cmd({"montecarlo", "--runs", "0"}, a), &text), kExitUsage);
}

}  // namespace
}  // namespace agtrack
