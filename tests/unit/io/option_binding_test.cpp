// Options bound to their structs (io/option_bindings.hpp): the struct's defaults are the
// registry's, a config without the keys reads back to them, and no reader names a bound key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "agtrack/io/config.hpp"
#include "agtrack/io/options.hpp"
#include "agtrack/setup/controller_setup.hpp"
#include "agtrack/sim/scenario.hpp"
#include "io/option_bindings.hpp"

namespace agtrack {
namespace {

using Keys = std::vector<std::string>;

// A config that sets nothing (a text without any section is refused as a likely mistake).
Config emptyConfig() { return Config::fromText("[simulation]\n", "<empty>"); }

template <class S>
Keys readFromEmpty(const OptionBindings<S>& bindings) {
  S s;
  bindings.read(emptyConfig(), s);
  return bindings.differences(s, S{});
}

TEST(OptionBinding, DefaultStructsAreWhatAnEmptyConfigReadsTo) {
  EXPECT_EQ(readFromEmpty(robotBindings()), Keys{});
  EXPECT_EQ(readFromEmpty(mpcBindings()), Keys{});
  EXPECT_EQ(readFromEmpty(kanayamaBindings()), Keys{});
  EXPECT_EQ(readFromEmpty(estimatorBindings()), Keys{});
  EXPECT_EQ(readFromEmpty(observerBindings()), Keys{});
  EXPECT_EQ(readFromEmpty(disturbanceBindings()), Keys{});
  EXPECT_EQ(readFromEmpty(unmodeledDisturbanceBindings()), Keys{});
  EXPECT_EQ(readFromEmpty(simulationBindings()), Keys{});
  EXPECT_EQ(readFromEmpty(controllerBindings()), Keys{});
  EXPECT_EQ(readFromEmpty(metricsBindings()), Keys{});
  EXPECT_EQ(readFromEmpty(outputBindings()), Keys{});
  EXPECT_EQ(readFromEmpty(referenceBindings()), Keys{});
  EXPECT_EQ(readFromEmpty(uavBindings()), Keys{});
  EXPECT_EQ(readFromEmpty(liveBindings()), Keys{});
}

TEST(OptionBinding, TheReadersOfAnEmptyConfigGiveTheDefaultStructs) {
  const Config c = emptyConfig();
  // [mpc] with u_min, u_max from the robot's default limits and no assumed lag.
  const MpcOptions mpc = mpcOptionsFromConfig(c);
  EXPECT_EQ(mpcBindings().differences(mpc, MpcOptions{}), Keys{});
  EXPECT_EQ(mpc.u_min, MpcOptions{}.u_min);
  EXPECT_EQ(mpc.u_max, MpcOptions{}.u_max);
  EXPECT_EQ(mpc.lag_tau_s, MpcOptions{}.lag_tau_s);
  // [disturbance]: no blocks, the default seed.
  const DisturbanceOptions d = disturbanceFromConfig(c, 0.02);
  EXPECT_EQ(disturbanceBindings().differences(d, DisturbanceOptions{}), Keys{});
  EXPECT_EQ(unmodeledDisturbanceBindings().differences(d.unmodeled, UnmodeledDisturbance{}),
            Keys{});
  EXPECT_TRUE(d.blocks.empty());
  EXPECT_EQ(d.seed, DisturbanceOptions{}.seed);
}

TEST(OptionBinding, ASetValueReachesItsMember) {
  Config c = emptyConfig();
  c.set("mpc.horizon=37");
  c.set("mpc.algorithm=slsqp");
  c.set("mpc.du_max=[0.5 0.25]");
  c.set("observer.frequency_band=[0.8 1.1]");
  c.set("disturbance.unmodeled_freq_radps=[3 4]");
  MpcOptions mpc;
  mpcBindings().read(c, mpc);
  EXPECT_EQ(mpc.horizon, 37);
  EXPECT_EQ(mpc.algorithm, MpcAlgorithm::kSlsqp);
  EXPECT_EQ(mpc.du_max, Eigen::Vector2d(0.5, 0.25));
  EXPECT_EQ(mpcBindings().differences(mpc, MpcOptions{}), (Keys{"horizon", "du_max", "algorithm"}));
  ObserverOptions o;
  observerBindings().read(c, o);
  EXPECT_EQ(o.frequency_min_ratio, 0.8);
  EXPECT_EQ(o.frequency_max_ratio, 1.1);
  UnmodeledDisturbance u;
  unmodeledDisturbanceBindings().read(c, u);
  EXPECT_EQ(u.unmodeled_freq_radps, Eigen::Vector2d(3, 4));
  c.set("simulation.seed=2147483647");
  c.set("controller.type=mpc");
  c.set("output.record_timing=false");
  EXPECT_EQ(simulationOptions(c).seed, 2147483647);
  EXPECT_EQ(controllerOptions(c).type, ControllerType::kMpc);
  EXPECT_FALSE(outputOptions(c).record_timing);
  EXPECT_EQ(outputBindings().differences(outputOptions(c), OutputOptions{}), Keys{"record_timing"});
  // A recorded path's file is read relative to the config file's folder.
  const auto dir = std::filesystem::temp_directory_path() / "agtrack_binding_file";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "a.ini") << "[reference]\ntype = text\nfile = path.txt\n";
  const ReferenceOptions r = referenceOptions(Config::fromFile((dir / "a.ini").string()));
  EXPECT_EQ(r.type, ReferenceType::kText);
  EXPECT_EQ(r.file, (dir / "path.txt").string());
  std::filesystem::remove_all(dir);
  // Lists of any length keep their shape: waypoints N x 3, frequencies a vector.
  c.set("uav.waypoints=[1 2 3; 4 5 6]");
  c.set("uav.wind_omega_radps=[0.5 1 2]");
  const UavOptions uav = uavOptions(c);
  EXPECT_EQ(uav.waypoints.rows(), 2);
  EXPECT_EQ(uav.waypoints(1, 2), 6.0);
  EXPECT_EQ(uav.wind_omega_radps.size(), 3);
}

TEST(OptionBinding, NumbersAreWrittenShortAndReadBackExactly) {
  EXPECT_EQ(formatOptionNumber(60), "60");
  EXPECT_EQ(formatOptionNumber(0.05), "0.05");
  EXPECT_EQ(formatOptionNumber(-0.05), "-0.05");
  EXPECT_EQ(formatOptionNumber(1e-3), "1e-3");
  EXPECT_EQ(formatOptionNumber(2e-4), "2e-4");
  EXPECT_EQ(formatOptionNumber(1e-10), "1e-10");
  EXPECT_EQ(formatOptionNumber(0), "0");
  EXPECT_EQ(formatOptionNumber(1e300), "1e300");
  for (const double x : {3.14159265358979323846, 0.1 + 0.2, -1.0 / 3.0, 6.02214076e23, 1e-300}) {
    EXPECT_EQ(parseNumber(formatOptionNumber(x), "x"), x) << formatOptionNumber(x);
  }
  EXPECT_EQ(formatOptionMatrix(Eigen::Matrix2d::Identity(), false), "[1 0; 0 1]");
  EXPECT_EQ(formatOptionMatrix(Eigen::Vector3d(-1, 0.5, 3), true), "[-1 0.5 3]");
}

// Every source file of the library, as text.
std::vector<std::pair<std::string, std::string>> librarySources() {
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(
           std::filesystem::path(AGTRACK_SOURCE_DIR) / "lib")) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".cpp" && ext != ".hpp") continue;
    std::ifstream f(entry.path());
    std::stringstream text;
    text << f.rdbuf();
    files.emplace_back(entry.path().string(), text.str());
  }
  return files;
}

template <class S>
void expectNamedOnlyByItsBinding(const OptionBindings<S>& bindings,
                                 const std::vector<std::pair<std::string, std::string>>& files) {
  for (const std::string& key : bindings.boundKeys()) {
    const std::string call = "\"" + bindings.section() + "\", \"" + key + "\"";
    for (const auto& [path, text] : files) {
      EXPECT_EQ(text.find(call), std::string::npos)
          << path << " reads " << bindings.section() << "." << key
          << " by name: it is bound to its struct (io/option_bindings.cpp)";
    }
  }
}

TEST(OptionBinding, NoReaderNamesABoundOption) {
  // A bound option is declared once, in its binding; a reader that fetched it by section and
  // key again would be a second declaration of its type and meaning.
  const auto files = librarySources();
  ASSERT_GT(files.size(), 100u);
  expectNamedOnlyByItsBinding(robotBindings(), files);
  expectNamedOnlyByItsBinding(mpcBindings(), files);
  expectNamedOnlyByItsBinding(kanayamaBindings(), files);
  expectNamedOnlyByItsBinding(estimatorBindings(), files);
  expectNamedOnlyByItsBinding(observerBindings(), files);
  expectNamedOnlyByItsBinding(disturbanceBindings(), files);
  expectNamedOnlyByItsBinding(unmodeledDisturbanceBindings(), files);
  expectNamedOnlyByItsBinding(simulationBindings(), files);
  expectNamedOnlyByItsBinding(controllerBindings(), files);
  expectNamedOnlyByItsBinding(metricsBindings(), files);
  expectNamedOnlyByItsBinding(outputBindings(), files);
  expectNamedOnlyByItsBinding(referenceBindings(), files);
  expectNamedOnlyByItsBinding(uavBindings(), files);
  expectNamedOnlyByItsBinding(liveBindings(), files);
}

TEST(OptionBinding, EveryRegistryRowIsDeclaredOnce) {
  std::map<std::string, int> seen;
  for (const OptionDef& d : optionDefinitions()) ++seen[d.section + "." + d.key];
  for (const auto& [key, count] : seen) EXPECT_EQ(count, 1) << key;
}

}  // namespace
}  // namespace agtrack
