#pragma once
// Robustness studies (`agtrack robustness STUDY`): every case (what the simulated world really
// does: plant truth) crossed with every controller (what the controller is told: its beliefs).
// Truth overrides may only touch the world's sections, beliefs only the controller's, so the
// table states the wall between them for every row.
//
// Study file (strict line grammar; `//` or `#` comments):
//   [study]
//   base = ../default.ini            // scenario config, relative to the study file
//   title = Observer robustness       // Markdown heading
//   reference = MPC                   // the controller the gains are relative to
//   set = metrics.steady_state_start_s=30  // (repeatable) every run; no controller belief
//   [case frequency +5 %]
//   truth = disturbance.frequency_scale=1.05   // (repeatable; none: the nominal world)
//   [controller MPC]
//   belief = observer.enabled=false            // (repeatable)
//   tell = actuator                            // (optional) assumed_* = the case's robot.*

#include <string>
#include <vector>

#include "agtrack/io/config.hpp"
#include "agtrack/sim/scenario.hpp"

namespace agtrack {

struct StudyCase {
  std::string name;
  std::vector<std::string> truth;  ///< "section.key=value", world sections only
};

struct StudyController {
  std::string name;
  std::vector<std::string> belief;  ///< "section.key=value", controller sections only
  /// `tell = actuator`: the controller is told the case's robot.lag_tau_s and robot.delay_s
  /// (as controller.assumed_*); `tell = pose_noise`: its pose filter is told the case's
  /// disturbance.pose_noise_* (estimator.type = kalman with those std. deviations; none when
  /// the case has no pose noise). The long table states the values told.
  bool tell_actuator = false;
  bool tell_pose_noise = false;
};

struct RobustnessStudy {
  std::string source;  ///< the study file
  std::string title;
  std::string base_path;            ///< resolved against the study file's folder
  std::vector<std::string> common;  ///< overrides of every run
  std::string reference;            ///< a controller name
  std::vector<StudyCase> cases;
  std::vector<StudyController> controllers;
};

/// Reads and checks a study file (size-capped, regular file). Throws ConfigError naming the file
/// and line: unknown section or key, a truth override of a controller key (or the reverse), an
/// override the config registry refuses, duplicate names, a missing reference.
RobustnessStudy loadRobustnessStudy(const std::string& path);

/// Sections a case may touch as plant truth / a controller as its belief ([metrics] and
/// [output] only through the study's common `set`).
bool isTruthSection(const std::string& section);
bool isBeliefSection(const std::string& section);

/// One config per (case, controller), case-major: the base, the common overrides, the case's
/// truth, the controller's belief (with what it is told). Every config is validated
/// (buildScenario) before returning.
std::vector<Config> studyConfigs(const RobustnessStudy& study);
/// The belief overrides of a controller in a case (its own, then what it is told).
std::vector<std::string> resolvedBelief(const RobustnessStudy& study, size_t case_index,
                                        size_t controller_index);
/// "case / controller" labels in the order of studyConfigs.
std::vector<std::string> studyLabels(const RobustnessStudy& study);

/// The report: a matrix (cases x controllers, steady-state RMS position error and the gain over
/// the reference controller) and the long table (every row with truth and belief stated).
std::string robustnessMarkdown(const RobustnessStudy& study, const std::vector<Metrics>& outcomes);
/// One row per run: case, truth, controller, belief, then metrics in SI units.
std::string robustnessCsv(const RobustnessStudy& study, const std::vector<Metrics>& outcomes);

}  // namespace agtrack
