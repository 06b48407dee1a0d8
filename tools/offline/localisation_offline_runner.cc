#include "tools/offline/localisation_offline_runner.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>

namespace wsdf {
namespace {

double PeakRssMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // KiB on Linux
}

}  // namespace

LocalisationOfflineRunner::LocalisationOfflineRunner(
    const SlamState& map, const LocaliserOptions& options,
    std::unique_ptr<RelocalisationCandidateSource> candidates)
    : localiser_(map, options, std::move(candidates)) {}

void LocalisationOfflineRunner::Run(const carmen::CarmenLog& log, const LocalisationRunRequest& request) {
  const std::size_t total = std::min(log.scans.size(), request.max_scans);
  if (total == 0) return;
  const double first_s = log.scans[0].ipc_timestamp_s;
  data_duration_s_ = log.scans[total - 1].ipc_timestamp_s - first_s;
  if (request.initial_T_global_base.has_value()) localiser_.set_pose(*request.initial_T_global_base);
  for (int pass = 0; pass < std::max(1, request.repeat); ++pass) {
    trajectory_.clear();
    scans_to_recover_ = scans_to_lost_ = -1;
    if (pass > 0 && request.initial_T_global_base.has_value())
      localiser_.set_pose(*request.initial_T_global_base);
    LocalisationPassReport report;
    const auto start = std::chrono::steady_clock::now();
    bool odometry_held = false;  // after the kidnapping: odometry re-based to where it stopped
    Pose2D T_odom_held, T_odom_at_gap_end, last_T_odom;
    int after_gap = -1;  // scans since the gap (-1: before it)
    bool lost_after_gap = false;
    for (std::size_t i = 0; i < total; ++i) {
      const carmen::CarmenScan& scan = log.scans[i];
      const double t_s = scan.ipc_timestamp_s - first_s;
      if (request.kidnap_duration_s > 0.0 && t_s >= request.kidnap_at_s &&
          t_s < request.kidnap_at_s + request.kidnap_duration_s)
        continue;
      std::optional<Pose2D> T_odom_base = scan.odometry_pose;
      if (request.kidnap_duration_s > 0.0 && t_s >= request.kidnap_at_s + request.kidnap_duration_s) {
        if (after_gap < 0 && T_odom_base.has_value()) {
          odometry_held = true;
          T_odom_held = last_T_odom;
          T_odom_at_gap_end = *T_odom_base;
        }
        ++after_gap;
      }
      if (T_odom_base.has_value()) {
        if (odometry_held)
          T_odom_base = T_odom_held * (T_odom_at_gap_end.inverse() * *T_odom_base);
        else
          last_T_odom = *T_odom_base;
      }
      const LocalisationResult result = localiser_.AddScan(scan.scan, T_odom_base);
      if (result.status == LocalisationStatus::kTracking) ++report.tracked;
      if (after_gap >= 0) {
        if (result.status == LocalisationStatus::kLost && !lost_after_gap) {
          lost_after_gap = true;
          scans_to_lost_ = after_gap;
        }
        if (lost_after_gap && scans_to_recover_ < 0 && result.status == LocalisationStatus::kTracking)
          scans_to_recover_ = after_gap;
      }
      if (result.status != LocalisationStatus::kUninitialised)
        trajectory_.push_back({scan.ipc_timestamp_s, result.T_global_base});
    }
    report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.peak_rss_mib = PeakRssMiB();
    passes_.push_back(report);
  }
}

nlohmann::json LocalisationOfflineRunner::SummaryJson() const {
  const LocaliserStats& s = localiser_.stats();
  nlohmann::json passes = nlohmann::json::array();
  for (const LocalisationPassReport& p : passes_)
    passes.push_back({{"wall_s", p.wall_s}, {"peak_rss_mib", p.peak_rss_mib}, {"tracked", p.tracked}});
  return {{"scans", s.scans},
          {"tracked", s.tracked},
          {"lost_episodes", s.lost_episodes},
          {"relocalisation_searches", s.relocalisation_searches},
          {"relocalisations", s.relocalisations},
          {"relocalisations_dropped", s.relocalisations_dropped},
          {"scans_to_lost_after_kidnap", scans_to_lost_},
          {"scans_to_recover_after_kidnap", scans_to_recover_},
          {"data_duration_s", data_duration_s_},
          {"passes", passes}};
}

}  // namespace wsdf
