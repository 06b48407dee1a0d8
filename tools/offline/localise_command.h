#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/slam/slam_system.h"
#include "daemon/files/output_set.h"
#include "daemon/localisation_config.h"
#include "drivers/carmen/carmen_log_reader.h"

namespace wsdf {

/// wsdf-offline --load-state FILE --localise: the command-line request of the localisation-only mode.
struct LocaliseCommand {
  std::string load_state;
  bool localise = false;
  std::vector<double> initial_pose;  ///< x_m y_m yaw_deg; empty: --initial-pose-from-map or a global search
  bool initial_pose_from_map = false;
  double kidnap_at_s = 0.0;
  double kidnap_duration_s = 0.0;
  int repeat = 1;
  std::string relocalise_vocabulary;  ///< Non-empty: relocalise by appearance with this vocabulary.

  bool enabled() const { return localise; }
};

/// Adds --load-state, --localise, --initial-pose, --initial-pose-from-map, --kidnap-at, --kidnap-duration
/// --repeat and --relocalise-vocabulary to wsdf-offline's command line (--localise excludes --slam).
void AddLocaliseOptions(CLI::App& app, CLI::Option* slam_flag, LocaliseCommand* command);

/// Loads the state file, localises the log against it (LocalisationOfflineRunner with the `localisation`
/// options), stages the trajectory (TUM) and the summary JSON in `outputs`, commits them and prints the
/// summary. `configured` is what --slam would run (its submap settings included): a saved map of another
/// shape is said so. Returns the exit status.
int RunLocaliseCommand(const LocaliseCommand& command, const carmen::CarmenLog& log,
                       const SlamSystemOptions& configured, const LocalisationConfig& localisation,
                       std::size_t max_scans, const std::string& trajectory_path,
                       const std::string& summary_json, OutputSet* outputs);

}  // namespace wsdf
