#pragma once
// Live mode (private to the CLI): the tracking controller as a real-time process and the
// simulated plant as its peer, over ZeroMQ with MRPT-serialized messages (see doc/live.md).

#include <atomic>
#include <ostream>
#include <string>

#include "agtrack/io/config.hpp"

namespace agtrack::live {

/// Runs the controller (agtrack::Tracker) at simulation.period_s on the wall clock until `stop`
/// is set or no fresh pose or target arrived for live.give_up_s; writes run.csv, metrics.json
/// and config.ini into `out_dir`. Returns 0, or 1 when it gave up without ever receiving both.
int runController(const Config& config, const std::string& out_dir, const std::atomic<bool>& stop,
                  std::ostream& err);

/// Runs the simulated plant and target for simulation.duration_s of wall-clock time (or until
/// `stop`), publishing pose and target each period and applying the latest command received;
/// writes the usual run outputs into `out_dir`. Returns 0.
int runPlant(const Config& config, const std::string& out_dir, const std::atomic<bool>& stop,
             std::ostream& err);

}  // namespace agtrack::live
