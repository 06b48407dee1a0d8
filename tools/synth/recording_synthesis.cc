#include "tools/synth/recording_synthesis.h"

#include <algorithm>
#include <exception>
#include <memory>

#include "daemon/config/can_config_loader.h"
#include "daemon/files/output_set.h"
#include "drivers/carmen/carmen_log_reader.h"
#include "drivers/robosense/pcap_writer.h"

namespace wsdf::synth {
namespace {

bool ReadScans(const SynthesisRequest& request, std::vector<carmen::CarmenScan>* scans, std::string* error) {
  try {
    carmen::CarmenLog log = carmen::ReadCarmenLog(request.carmen_log);
    *scans = std::move(log.scans);
  } catch (const std::exception& e) {  // CarmenLogError: a malformed or unreadable log.
    *error = e.what();
    return false;
  }
  scans->erase(scans->begin(),
               scans->begin() + static_cast<std::ptrdiff_t>(std::min(request.first_scan, scans->size())));
  if (request.max_scans > 0 && scans->size() > request.max_scans) scans->resize(request.max_scans);
  if (scans->size() < 2) {
    *error = request.carmen_log.string() + ": fewer than two laser scans";
    return false;
  }
  for (const carmen::CarmenScan& scan : *scans) {
    if (!scan.odometry_pose) {
      *error = request.carmen_log.string() + ": a scan has no odometry (needed for the CAN log)";
      return false;
    }
  }
  return true;
}

bool WritePcap(const std::vector<LaserScan>& scans, const SynthesisRequest& request,
               const std::filesystem::path& staging_path, SynthesisReport* report, std::string* error) {
  Rs16RecordingSynthesiser lidar(request.lidar);
  std::unique_ptr<PcapWriter> writer = PcapWriter::Open(staging_path.string(), PcapWriterOptions{}, error);
  if (!writer) return false;
  if (!lidar.Write(scans, writer.get(), error)) return false;
  if (!writer->Flush()) {
    *error = "cannot write " + request.pcap.string();
    return false;
  }
  report->lidar = lidar.stats();
  return true;
}

}  // namespace

std::string SynthesisRequest::Validate() const {
  if (carmen_log.empty() || pcap.empty() || candump.empty() || can_map.empty()) {
    return "the log, the capture, the candump log and the CAN map must all be given";
  }
  if (std::string e = lidar.Validate(); !e.empty()) return e;
  return can.Validate();
}

bool SynthesiseRecording(const SynthesisRequest& request, SynthesisReport* report, std::string* error) {
  if (std::string e = request.Validate(); !e.empty()) {
    *error = e;
    return false;
  }
  // Both outputs are reserved before any work and committed together: a failed run leaves neither.
  OutputSet outputs;
  if (!outputs.Add(request.pcap, error) || !outputs.Add(request.candump, error)) return false;
  std::vector<std::string> errors;
  const std::optional<CanConfig> config = LoadCanConfig(request.can_map, &errors);
  if (!config) {
    *error = errors.empty() ? "cannot load the CAN map" : errors.front();
    return false;
  }
  std::vector<carmen::CarmenScan> carmen_scans;
  if (!ReadScans(request, &carmen_scans, error)) return false;
  std::vector<LaserScan> scans;
  std::vector<StampedOdometry> odometry;
  for (const carmen::CarmenScan& s : carmen_scans) {
    scans.push_back(s.scan);
    odometry.push_back({s.scan.stamp, *s.odometry_pose});
  }
  report->scans_used = scans.size();
  const CarmenMotionProfile profile(odometry);
  report->skipped_odometry_intervals = profile.skipped_intervals();
  CanRecordingSynthesiser can(*config, request.can);
  const std::optional<std::string> candump = can.Synthesise(profile, error);
  if (!candump) return false;
  report->can = can.stats();
  return WritePcap(scans, request, outputs.StagingPath(request.pcap), report, error) &&
         outputs.Stage(request.candump, *candump, error) && outputs.Commit(error);
}

}  // namespace wsdf::synth
