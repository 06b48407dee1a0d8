#include "drivers/carmen/carmen_log_reader.h"

#include <type_traits>
#include <utility>
#include <variant>

#include "drivers/carmen/gzip_line_reader.h"
#include "drivers/carmen/odom_increment_accumulator.h"

namespace wsdf::carmen {
namespace {

// A scan with both odometry candidates; which one is kept is decided at the end of the file (in auto
// mode it depends on whether the log has ODOM lines at all).
struct PendingScan {
  CarmenScan scan;
  Pose2D laser_message_odometry;
  std::optional<Pose2D> odom_message_odometry;
};

// Consumes the parsed lines of one log in order.
class LogBuilder {
 public:
  void Add(const CarmenLine& line) {
    std::visit([this](const auto& record) { Add(record); }, line);
  }
  CarmenLog Finish(CarmenOdometryMode mode);
  std::size_t lines = 0;

 private:
  void Add(const CarmenSkippedLine&) { ++log_.skipped_lines; }
  void Add(const CarmenParseError&) {}  // Handled by the caller.
  void Add(const CarmenOdomRecord& odom) {
    ++log_.odom_messages;
    accumulator_.AddOdom(odom.pose);
  }
  void Add(const CarmenLaserRecord& laser) {
    if (!pending_.empty() && laser.ipc_timestamp_s < pending_.back().scan.ipc_timestamp_s) {
      ++log_.non_monotonic_stamps;
    }
    PendingScan pending;
    pending.scan.scan = laser.scan;
    pending.scan.ipc_timestamp_s = laser.ipc_timestamp_s;
    pending.scan.logged_pose = laser.laser_pose;
    pending.laser_message_odometry = laser.robot_pose;
    pending.odom_message_odometry = accumulator_.AddLaser(laser.laser_pose);
    pending_.push_back(std::move(pending));
  }

  CarmenLog log_;
  std::vector<PendingScan> pending_;
  OdomIncrementAccumulator accumulator_;
};

CarmenLog::OdometrySource ResolveSource(CarmenOdometryMode mode, std::size_t odom_messages) {
  switch (mode) {
    case CarmenOdometryMode::kAuto:
      return odom_messages > 0 ? CarmenLog::OdometrySource::kOdomMessages
                               : CarmenLog::OdometrySource::kLaserMessage;
    case CarmenOdometryMode::kLaser:
      return CarmenLog::OdometrySource::kLaserMessage;
    case CarmenOdometryMode::kOdom:
      return CarmenLog::OdometrySource::kOdomMessages;
    case CarmenOdometryMode::kNone:
      break;
  }
  return CarmenLog::OdometrySource::kNone;
}

CarmenLog LogBuilder::Finish(CarmenOdometryMode mode) {
  log_.lines = lines;
  log_.reanchored_odom_messages = accumulator_.reanchorings();
  log_.odometry_source = ResolveSource(mode, log_.odom_messages);
  log_.scans.reserve(pending_.size());
  for (PendingScan& pending : pending_) {
    switch (log_.odometry_source) {
      case CarmenLog::OdometrySource::kLaserMessage:
        pending.scan.odometry_pose = pending.laser_message_odometry;
        break;
      case CarmenLog::OdometrySource::kOdomMessages:
        pending.scan.odometry_pose = pending.odom_message_odometry;
        break;
      case CarmenLog::OdometrySource::kNone:
        break;
    }
    log_.scans.push_back(std::move(pending.scan));
  }
  pending_.clear();
  return std::move(log_);
}

}  // namespace

std::optional<CarmenOdometryMode> ParseCarmenOdometryMode(std::string_view name) {
  if (name == "auto") return CarmenOdometryMode::kAuto;
  if (name == "laser") return CarmenOdometryMode::kLaser;
  if (name == "odom") return CarmenOdometryMode::kOdom;
  if (name == "none") return CarmenOdometryMode::kNone;
  return std::nullopt;
}

std::string CarmenReaderOptions::Validate() const {
  const std::string parser_error = parser.Validate();
  return parser_error.empty() ? std::string() : "parser: " + parser_error;
}

CarmenLog ReadCarmenLog(const std::filesystem::path& path, const CarmenReaderOptions& options) {
  const std::string file = path.string();
  if (const std::string error = options.Validate(); !error.empty()) {
    throw CarmenLogError(file, 0, "invalid options: " + error);
  }
  GzipLineReader reader(path);
  if (!reader.is_open()) throw CarmenLogError(file, 0, reader.error());
  LogBuilder builder;
  std::string text;
  while (true) {
    const GzipLineReader::Status status = reader.ReadLine(&text);
    if (status == GzipLineReader::Status::kEndOfFile) break;
    if (status == GzipLineReader::Status::kError) {
      throw CarmenLogError(file, builder.lines + 1, reader.error());
    }
    ++builder.lines;
    const CarmenLine line = ParseCarmenLine(text, options.parser);
    if (const auto* error = std::get_if<CarmenParseError>(&line)) {
      throw CarmenLogError(file, builder.lines, error->message);
    }
    builder.Add(line);
  }
  CarmenLog log = builder.Finish(options.odometry);
  log.gzip_compressed = reader.gzip_compressed();
  return log;
}

}  // namespace wsdf::carmen
