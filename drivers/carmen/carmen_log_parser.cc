#include "drivers/carmen/carmen_log_parser.h"

#include <cassert>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <optional>
#include <vector>

#include "drivers/carmen/text_tokens.h"

namespace wsdf::carmen {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr std::size_t kFlaserFixedTokens = 11;      // tag, n, 6 pose values, ipc time, host, logger time.
constexpr std::size_t kRobotLaserFixedTokens = 24;  // tag, 7 config, n, m, 6 poses, 5 motion, 3 trailer.
constexpr std::size_t kOdomTokens = 10;  // tag, x y theta tv rv accel, ipc time, host, logger time.

// Reads the tokens of one message in order; the first failure is kept in `error` and every later read
// returns a dummy value, so a parse function can read everything and check once at the end.
class FieldReader {
 public:
  FieldReader(std::string_view tag, const std::vector<std::string_view>& tokens)
      : tag_(tag), tokens_(tokens) {}

  // Any number, NaN and inf included (ranges).
  double Number(const char* field) { return Number(field, 0); }
  // As above; a non-zero `index` (1-based) is named in the error: `range 7 "x" is not a number`.
  double Number(const char* field, std::size_t index) {
    const std::string_view token = Next();
    const std::optional<double> value = ParseDouble(token);
    if (!value) {
      const std::string name =
          index == 0 ? std::string(field) : std::string(field) + " " + std::to_string(index);
      Fail(name + " \"" + std::string(token) + "\" is not a number");
    }
    return value.value_or(0.0);
  }
  // A number that must be finite (poses, timestamps, geometry).
  double Finite(const char* field) {
    const double value = Number(field);
    if (ok() && !std::isfinite(value)) Fail(std::string(field) + " is not finite");
    return value;
  }
  Pose2D Pose(const char* x, const char* y, const char* theta) {
    const double x_m = Finite(x), y_m = Finite(y), theta_rad = Finite(theta);
    return Pose2D(x_m, y_m, theta_rad);
  }
  void SkipHost() { Next(); }
  std::size_t position() const { return next_; }
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  void Fail(const std::string& what) {
    if (ok()) error_ = std::string(tag_) + ": " + what;
  }

 private:
  std::string_view Next() { return next_ < tokens_.size() ? tokens_[next_++] : std::string_view(); }

  std::string_view tag_;
  const std::vector<std::string_view>& tokens_;
  std::size_t next_ = 1;  // Token 0 is the tag.
  std::string error_;
};

CarmenParseError Error(std::string_view tag, const std::string& what) {
  return CarmenParseError{std::string(tag) + ": " + what};
}

CarmenParseError TokenCountError(std::string_view tag, std::size_t expected, std::size_t got) {
  return Error(tag, "expected " + std::to_string(expected) + " tokens, got " + std::to_string(got));
}

CarmenParseError TooFewTokensError(std::string_view tag, std::size_t at_least, std::size_t got) {
  return Error(tag, "expected at least " + std::to_string(at_least) + " tokens, got " + std::to_string(got));
}

// Reads a reading count at `tokens[index]` (which the caller checked exists): a non-negative integer not
// above `max_readings`.
std::optional<std::size_t> ReadCount(const std::vector<std::string_view>& tokens, std::size_t index,
                                     const char* what, long long max_readings, std::string* error) {
  assert(index < tokens.size());
  const std::optional<long long> count = ParseInteger(tokens[index]);
  if (!count) {
    *error = std::string(what) + " \"" + std::string(tokens[index]) + "\" is not an integer";
  } else if (*count < 0) {
    *error = std::string(what) + " " + std::to_string(*count) + " is negative";
  } else if (*count > max_readings) {
    *error = std::string(what) + " " + std::to_string(*count) + " exceeds the limit of " +
             std::to_string(max_readings);
  } else {
    return static_cast<std::size_t>(*count);
  }
  return std::nullopt;
}

double FlaserIncrementRad(std::size_t beams) {
  if (beams == 180 || beams == 181) return 1.0 * kDegToRad;
  if (beams == 360 || beams == 361) return 0.5 * kDegToRad;
  if (beams == 400 || beams == 401) return 0.25 * kDegToRad;
  return beams > 1 ? std::numbers::pi / static_cast<double>(beams - 1) : 0.0;
}

void ReadRanges(FieldReader& reader, std::size_t count, std::vector<float>* ranges_m) {
  ranges_m->reserve(count);
  for (std::size_t i = 0; i < count && reader.ok(); ++i) {
    ranges_m->push_back(static_cast<float>(reader.Number("range", i + 1)));
  }
}

void ReadTimes(FieldReader& reader, CarmenLaserRecord* record) {
  record->ipc_timestamp_s = reader.Finite("ipc_timestamp");
  reader.SkipHost();
  record->logger_timestamp_s = reader.Finite("logger_timestamp");
  record->scan.stamp = SensorTimeFromSeconds(record->ipc_timestamp_s);
}

CarmenLine ParseFlaser(const std::vector<std::string_view>& tokens, const CarmenParserOptions& options) {
  constexpr std::string_view kTag = "FLASER";
  if (tokens.size() < 2) return TooFewTokensError(kTag, kFlaserFixedTokens + 1, tokens.size());
  std::string error;
  const std::optional<std::size_t> beams = ReadCount(tokens, 1, "beam count", options.max_readings, &error);
  if (!beams) return Error(kTag, error);
  if (*beams == 0) return Error(kTag, "beam count is 0");
  if (tokens.size() != *beams + kFlaserFixedTokens) {
    return TokenCountError(kTag, *beams + kFlaserFixedTokens, tokens.size());
  }
  CarmenLaserRecord record;
  record.type = CarmenLaserRecord::Type::kFlaser;
  record.scan.angle_min_rad = -std::numbers::pi / 2.0;
  record.scan.angle_increment_rad = FlaserIncrementRad(*beams);
  record.scan.range_max_m = options.flaser_max_range_m;
  FieldReader reader(kTag, tokens);
  reader.Number("beam count");  // Already checked; moves the reader past it.
  ReadRanges(reader, *beams, &record.scan.ranges_m);
  record.laser_pose = reader.Pose("x", "y", "theta");
  record.robot_pose = reader.Pose("odom_x", "odom_y", "odom_theta");
  ReadTimes(reader, &record);
  if (!reader.ok()) return CarmenParseError{reader.error()};
  return record;
}

// Checks the reading and remission counts of a ROBOTLASER1 line against its token count.
std::optional<CarmenParseError> CheckRobotLaserCounts(const std::vector<std::string_view>& tokens,
                                                      long long max_readings, std::size_t* beams,
                                                      std::size_t* remissions) {
  constexpr std::string_view kTag = "ROBOTLASER1";
  constexpr std::size_t kBeamCountIndex = 8;
  if (tokens.size() <= kBeamCountIndex) return TooFewTokensError(kTag, kRobotLaserFixedTokens, tokens.size());
  std::string error;
  const std::optional<std::size_t> beam_count =
      ReadCount(tokens, kBeamCountIndex, "beam count", max_readings, &error);
  if (!beam_count) return Error(kTag, error);
  const std::size_t remission_index = kBeamCountIndex + 1 + *beam_count;
  if (tokens.size() <= remission_index) {
    return TooFewTokensError(kTag, kRobotLaserFixedTokens + *beam_count, tokens.size());
  }
  const std::optional<std::size_t> remission_count =
      ReadCount(tokens, remission_index, "remission count", max_readings, &error);
  if (!remission_count) return Error(kTag, error);
  const std::size_t expected = kRobotLaserFixedTokens + *beam_count + *remission_count;
  if (tokens.size() != expected) return TokenCountError(kTag, expected, tokens.size());
  *beams = *beam_count;
  *remissions = *remission_count;
  return std::nullopt;
}

CarmenLine ParseRobotLaser(const std::vector<std::string_view>& tokens, const CarmenParserOptions& options) {
  std::size_t beams = 0, remissions = 0;
  if (auto error = CheckRobotLaserCounts(tokens, options.max_readings, &beams, &remissions)) return *error;
  constexpr std::string_view kTag = "ROBOTLASER1";
  CarmenLaserRecord record;
  record.type = CarmenLaserRecord::Type::kRobotLaser1;
  FieldReader reader(kTag, tokens);
  reader.Number("laser_type");
  record.scan.angle_min_rad = reader.Finite("start_angle");
  reader.Finite("field_of_view");
  record.scan.angle_increment_rad = reader.Finite("angular_resolution");
  record.scan.range_max_m = reader.Finite("maximum_range");
  reader.Number("accuracy");
  reader.Number("remission_mode");
  reader.Number("beam count");
  ReadRanges(reader, beams, &record.scan.ranges_m);
  reader.Number("remission count");
  for (std::size_t i = 0; i < remissions && reader.ok(); ++i) reader.Number("remission", i + 1);
  record.laser_pose = reader.Pose("laser_pose_x", "laser_pose_y", "laser_pose_theta");
  record.robot_pose = reader.Pose("robot_pose_x", "robot_pose_y", "robot_pose_theta");
  for (const char* field : {"laser_tv", "laser_rv", "forward_safety_dist", "side_safety_dist", "turn_axis"}) {
    reader.Number(field);
  }
  ReadTimes(reader, &record);
  if (!reader.ok()) return CarmenParseError{reader.error()};
  return record;
}

CarmenLine ParseOdom(const std::vector<std::string_view>& tokens) {
  constexpr std::string_view kTag = "ODOM";
  if (tokens.size() != kOdomTokens) return TokenCountError(kTag, kOdomTokens, tokens.size());
  CarmenOdomRecord record;
  FieldReader reader(kTag, tokens);
  record.pose = reader.Pose("x", "y", "theta");
  record.tv_m_per_s = reader.Number("tv");
  record.rv_rad_per_s = reader.Number("rv");
  record.accel_m_per_s2 = reader.Number("accel");
  record.ipc_timestamp_s = reader.Finite("ipc_timestamp");
  reader.SkipHost();
  record.logger_timestamp_s = reader.Finite("logger_timestamp");
  if (!reader.ok()) return CarmenParseError{reader.error()};
  return record;
}

}  // namespace

std::string CarmenParserOptions::Validate() const {
  if (!std::isfinite(flaser_max_range_m) || flaser_max_range_m <= 0.0) {
    return "flaser_max_range_m must be positive and finite";
  }
  if (max_readings < 1) return "max_readings must be at least 1";
  return {};
}

CarmenLine ParseCarmenLine(std::string_view line, const CarmenParserOptions& options) {
  const std::vector<std::string_view> tokens = SplitTokens(line);
  if (tokens.empty()) return CarmenSkippedLine{CarmenSkippedLine::Reason::kBlank};
  const std::string_view tag = tokens.front();
  if (tag.front() == '#') return CarmenSkippedLine{CarmenSkippedLine::Reason::kComment};
  if (tag == "FLASER") return ParseFlaser(tokens, options);
  if (tag == "ROBOTLASER1") return ParseRobotLaser(tokens, options);
  if (tag == "ODOM") return ParseOdom(tokens);
  return CarmenSkippedLine{CarmenSkippedLine::Reason::kOtherMessage};
}

}  // namespace wsdf::carmen
