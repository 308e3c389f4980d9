// The help text, apart from the application: the launcher (app/launcher.cpp) prints it without
// loading the simulator's libraries.
#include <string>

#include "agtrack/cli/app.hpp"

namespace agtrack {

std::string helpText() {
  return R"(agtrack - air-ground trajectory tracking: an AMR tracks a UAV's ground projection

Usage:
  agtrack run [CONFIG] [--set section.key=value]... [--out DIR] [--quiet]
      Simulate one closed-loop run. CONFIG is an ini file (default: the embedded
      config/default.ini). --set overrides one option (repeatable), validated like a
      file entry. Outputs go to DIR (default: results/<CONFIG name>): run.csv,
      run.rawlog, metrics.json, config.ini (the effective configuration) and the
      PNG plots in DIR/plots. Progress is printed on stderr unless --quiet.
  agtrack plot RUN [RUN...] [--out DIR]
      Re-create the plots of recorded runs from a run folder, its run.csv or its
      run.rawlog, without simulating. Several runs are overlaid with a legend.
      Default DIR: <first RUN folder>/plots.
  agtrack compare [CONFIG] [--variants a,b,...] [--set k=v]... [--out DIR] [--threads N]
                  [--shard I/N]
      Run controller variants on exactly the same reference, disturbance and initial
      state: mpc_do, mpc, polar_mpc_do, polar_mpc, kanayama, kanayama_do (default: all).
      Writes comparison.md, comparison.csv, one folder per variant and overlay plots
      in DIR/plots (default DIR: results/compare_<CONFIG name>).
  agtrack sweep [CONFIG] --set-grid section.key=v1,v2,... [--set-grid ...] [--set k=v]...
                [--out DIR] [--threads N] [--shard I/N]
      Run the Cartesian product of the grids; writes sweep.md, sweep.csv and pareto.png
      (error vs control effort vs solve time; default DIR: results/sweep_<CONFIG name>).
  agtrack montecarlo [CONFIG] [--runs N] [--seed S] [--pose-offset-m M]
                     [--heading-offset-deg D] [--random-phase] [--noise] [--set k=v]...
                     [--out DIR] [--threads N] [--shard I/N]
      N runs (default 20, at most 100000, as for a sweep grid) with seeded random
      initial-pose offsets (std 0.05 m, 5 deg by default), random disturbance phases
      (--random-phase) and a noise seed per run (--noise); mean, std and worst per
      metric in montecarlo.md / montecarlo.csv, per run in montecarlo_runs.csv (default DIR:
      results/montecarlo_<CONFIG name>). The tables do not depend on the thread count
      (default: one per core), except the measured solve times (--set
      output.record_timing=false zeroes them).
  agtrack robustness STUDY [--out DIR] [--threads N]
      Cross every [case] of a study file (plant truth: what the simulated world does)
      with every [controller] (what the controller is told); robustness.md states both
      for every row, with the gain over the study's reference controller
      (config/studies/*.ini; default DIR: results/robustness_<STUDY name>).
  compare, sweep, montecarlo and robustness show a progress bar on stderr unless --quiet.
  --shard I/N (0 <= I < N <= 10000) runs only shard I's share of the runs (run r is in
      shard r mod N; a run is the same whatever N) and stores their metrics in
      DIR/shards/I instead of writing the report; --shard auto/N takes I from
      SLURM_ARRAY_TASK_ID (a Slurm job array --array=0-(N-1); scripts: doc/cluster.md).
      Give every shard the same command line and DIR.
  agtrack merge DIR
      Join the shards in DIR/shards into the report the unsharded command writes (the
      same bytes with output.record_timing=false). Names every missing, incomplete,
      damaged or foreign shard and the ones to rerun, and exits with 2, when not all
      N shards of one experiment are complete.
  agtrack live [CONFIG] [--endpoints POSE,TARGET,COMMAND] [--set section.key=value]...
               [--out DIR]
      Run the controller in real time over ZeroMQ: subscribes to the AMR pose and the
      UAV state ([live] pose_endpoint, target_endpoint; MRPT observations), publishes
      CVehicleVelCmd_DiffDriven commands (command_endpoint) every simulation.period_s.
      Sends the stop command when no fresh input came for live.timeout_s, exits after
      live.give_up_s or on SIGINT/SIGTERM. Writes the outputs of 'run' as the controller
      saw the run (run.csv, run.rawlog, plots, config.ini), live.csv (ages, compute time
      per period) and metrics.json (deadline misses, latency percentiles, dropped
      messages) to DIR (default: results/live_<CONFIG name>). --endpoints sets the three
      live.*_endpoint options as HOST:PORT (an empty item keeps the config's; doc/live.md).
  agtrack plant [CONFIG] [--endpoints POSE,TARGET,COMMAND] [--set section.key=value]...
                [--out DIR]
      The simulated robot and target as live's peer: publishes pose and target each
      period in wall-clock time for simulation.duration_s and applies the commands
      received; writes the outputs of 'run' (default DIR: results/plant_<CONFIG name>).
  agtrack options
      Print the reference of every configuration option (Markdown).
  agtrack columns
      Print the run.csv column reference (Markdown).
  agtrack --help | -h      This text.
  agtrack --version        Version.

Exit codes: 0 success, 1 runtime failure, 2 usage, configuration or input-data error.
)";
}

}  // namespace agtrack
