// wsdf-lidar-dump: decodes a RoboSense capture and writes one ASCII PCD per assembled frame
// (fields x y z intensity ring time; metres, sensor frame), printing per-frame counts.
//
//   wsdf-lidar-dump CAPTURE.pcap [--model rs16|helios16p] --out DIR

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"  // GCC 12 flags CLI11's own string code.
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop

#include "daemon/version/build_info.h"
#include "drivers/robosense/lidar_pcd_writer.h"
#include "drivers/robosense/pcap_packet_source.h"
#include "drivers/robosense/robosense_angle_file.h"
#include "drivers/robosense/robosense_driver.h"

namespace {

using wsdf::robosense::RoboSenseDriver;
using wsdf::robosense::RoboSenseDriverOptions;

struct DumpArguments {
  std::string capture;
  std::string out_dir;
  std::string model = "rs16";
  std::string time_source = "host";
  bool complete_only = false;
  bool difop_first = true;
  RoboSenseDriverOptions driver;
};

// Feeds the capture's first DIFOP to the driver, so that every frame uses the unit's angles.
void PreloadDifop(const DumpArguments& args, RoboSenseDriver* driver) {
  wsdf::PcapSourceOptions options;
  options.rate = 0.0;
  options.ports = {args.driver.difop_port};
  std::string error;
  auto source = wsdf::PcapPacketSource::Open(args.capture, options, &error);
  if (!source) return;
  source->Run([&](wsdf::SensorTime t, std::uint16_t port, std::span<const std::uint8_t> payload) {
    driver->OnPacket(port, payload, t);
    if (driver->device_info()) source->Stop();
  });
}

class FrameDumper {
 public:
  explicit FrameDumper(const DumpArguments& args) : args_(args) {}

  void OnFrame(wsdf::LidarFrame&& frame, bool flushed) {
    const bool partial = !frame.starts_at_split || flushed;
    if (args_.complete_only && partial) return;
    char name[64];
    std::snprintf(name, sizeof(name), "frame_%06llu.pcd", static_cast<unsigned long long>(written_));
    const std::string path = (std::filesystem::path(args_.out_dir) / name).string();
    if (const std::string error = wsdf::WriteAsciiPcdFile(frame, path); !error.empty()) {
      std::fprintf(stderr, "error: %s\n", error.c_str());
      failed_ = true;
      return;
    }
    std::printf("%s  stamp %.6f s  points %zu  packets %u  gaps %u  temp %.2f C%s\n", name,
                wsdf::ToSeconds(frame.stamp), frame.points.size(), frame.packet_count, frame.packet_gaps,
                static_cast<double>(frame.temperature_c), partial ? "  (partial rotation)" : "");
    ++written_;
  }

  bool failed() const { return failed_; }
  std::uint64_t written() const { return written_; }

 private:
  const DumpArguments& args_;
  std::uint64_t written_ = 0;
  bool failed_ = false;
};

void PrintStats(const wsdf::robosense::RoboSenseDriverStats& s, const wsdf::PcapSourceStats& p) {
  std::printf(
      "capture: %llu records, %llu delivered, %llu malformed\n"
      "driver: %llu MSOP, %llu DIFOP, rejected MSOP (length %llu, header %llu, block flag %llu, azimuth %llu,"
      " timestamp %llu), rejected DIFOP %llu, other port %llu, packet gaps %llu, points %llu, out of range "
      "%llu\n",
      static_cast<unsigned long long>(p.records), static_cast<unsigned long long>(p.delivered),
      static_cast<unsigned long long>(p.malformed), static_cast<unsigned long long>(s.msop_packets),
      static_cast<unsigned long long>(s.difop_packets), static_cast<unsigned long long>(s.msop_wrong_length),
      static_cast<unsigned long long>(s.msop_wrong_header),
      static_cast<unsigned long long>(s.msop_bad_block_flag),
      static_cast<unsigned long long>(s.msop_bad_azimuth),
      static_cast<unsigned long long>(s.msop_bad_timestamp),
      static_cast<unsigned long long>(s.difop_rejected), static_cast<unsigned long long>(s.unknown_port),
      static_cast<unsigned long long>(s.packet_gaps), static_cast<unsigned long long>(s.points),
      static_cast<unsigned long long>(s.dropped_out_of_range));
}

std::optional<std::string> ResolveOptions(DumpArguments* args) {
  const auto model = wsdf::robosense::ParseModelName(args->model);
  if (!model) return "unknown model " + args->model;
  args->driver.model = *model;
  args->driver.time_source = args->time_source == "packet" ? wsdf::robosense::TimeSource::kPacket
                                                           : wsdf::robosense::TimeSource::kHost;
  if (std::string error = args->driver.Validate(); !error.empty()) return error;
  std::error_code ec;
  std::filesystem::create_directories(args->out_dir, ec);
  if (ec) return "cannot create " + args->out_dir + ": " + ec.message();
  return std::nullopt;
}

int Dump(DumpArguments& args) {
  if (auto error = ResolveOptions(&args)) {
    std::fprintf(stderr, "error: %s\n", error->c_str());
    return 2;
  }
  std::optional<wsdf::robosense::RoboSenseCalibration> calibration;
  if (!args.driver.calibration_file.empty()) {
    auto loaded = wsdf::robosense::LoadAngleFile(args.driver.calibration_file);
    if (!loaded.calibration) {
      std::fprintf(stderr, "error: %s\n", loaded.error.c_str());
      return 2;
    }
    calibration = loaded.calibration;
  }
  wsdf::PcapSourceOptions pcap_options;
  pcap_options.rate = 0.0;
  pcap_options.ports = {args.driver.msop_port, args.driver.difop_port};
  std::string error;
  auto source = wsdf::PcapPacketSource::Open(args.capture, pcap_options, &error);
  if (!source) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  FrameDumper dumper(args);
  bool flushing = false;
  RoboSenseDriver driver(
      args.driver, [&](wsdf::LidarFrame&& f) { dumper.OnFrame(std::move(f), flushing); }, calibration);
  if (args.difop_first) PreloadDifop(args, &driver);
  error = source->Run([&](wsdf::SensorTime t, std::uint16_t port, std::span<const std::uint8_t> payload) {
    driver.OnPacket(port, payload, t);
  });
  flushing = true;
  driver.Flush();
  PrintStats(driver.stats(), source->stats());
  std::printf("%llu PCD files written to %s\n", static_cast<unsigned long long>(dumper.written()),
              args.out_dir.c_str());
  if (!error.empty()) std::fprintf(stderr, "warning: %s\n", error.c_str());
  if (driver.stats().msop_packets == 0 && driver.stats().msop_wrong_header > 0) {
    std::fprintf(stderr, "error: no MSOP packet has the %s header; is --model right?\n", args.model.c_str());
    return 1;
  }
  return dumper.failed() ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Decode a RoboSense RS-16 / Helios-16P capture into one ASCII PCD per frame"};
  app.set_version_flag("--version", wsdf::VersionLine("wsdf-lidar-dump"));
  DumpArguments args;
  app.add_option("capture", args.capture, "pcap/pcapng capture (Ethernet link type)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--out", args.out_dir, "output directory (created)")->required();
  app.add_option("--model", args.model, "rs16 | helios16p")->check(CLI::IsMember({"rs16", "helios16p"}));
  app.add_option("--angles", args.driver.calibration_file,
                 "angle file: one `vertical_deg[,horizontal_deg]` per laser");
  app.add_option("--min-range", args.driver.min_range_m, "drop closer returns, m (0 = model default)");
  app.add_option("--max-range", args.driver.max_range_m, "drop farther returns, m (0 = model default)");
  app.add_option("--split-deg", args.driver.split_azimuth_deg, "frame split azimuth, degrees");
  app.add_option("--msop-port", args.driver.msop_port, "MSOP UDP port");
  app.add_option("--difop-port", args.driver.difop_port, "DIFOP UDP port");
  app.add_option("--time-source", args.time_source, "host (capture time) | packet (LiDAR clock)")
      ->check(CLI::IsMember({"host", "packet"}));
  app.add_flag("--complete-only", args.complete_only, "skip the partial first and last rotations");
  app.add_flag("!--no-difop-first", args.difop_first,
               "do not apply the capture's first DIFOP before decoding");
  CLI11_PARSE(app, argc, argv);
  return Dump(args);
}
