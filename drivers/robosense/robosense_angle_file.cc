#include "drivers/robosense/robosense_angle_file.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace wsdf::robosense {
namespace {

std::string_view Trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

bool ParseDouble(std::string_view text, double* value) {
  text = Trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return error == std::errc() && end == text.data() + text.size() && std::isfinite(*value);
}

std::string ParseLine(std::string_view line, std::size_t laser, RoboSenseCalibration* calibration) {
  const auto comma = line.find(',');
  double horizontal_deg = 0.0;
  if (!ParseDouble(line.substr(0, comma), &calibration->vertical_deg[laser]) ||
      (comma != std::string_view::npos && !ParseDouble(line.substr(comma + 1), &horizontal_deg))) {
    return "line " + std::to_string(laser + 1) + ": expected `vertical_deg[,horizontal_deg]`";
  }
  if (std::abs(horizontal_deg) >= 90.0) return "line " + std::to_string(laser + 1) + ": offset beyond 90°";
  calibration->horizontal_cdeg[laser] = static_cast<std::int32_t>(std::lround(horizontal_deg * 100.0));
  return {};
}

}  // namespace

AngleFileResult ParseAngleFile(std::string_view text) {
  RoboSenseCalibration calibration;
  std::size_t laser = 0;
  while (!text.empty()) {
    const auto newline = text.find('\n');
    const std::string_view line = Trim(text.substr(0, newline));
    text = newline == std::string_view::npos ? std::string_view{} : text.substr(newline + 1);
    if (line.empty()) continue;
    if (laser == kLaserCount) return {std::nullopt, "more than 16 angle lines"};
    if (std::string error = ParseLine(line, laser, &calibration); !error.empty()) {
      return {std::nullopt, error};
    }
    ++laser;
  }
  if (laser != kLaserCount) return {std::nullopt, "expected 16 angle lines, found " + std::to_string(laser)};
  if (std::string error = calibration.Validate(); !error.empty()) return {std::nullopt, error};
  return {calibration, {}};
}

AngleFileResult LoadAngleFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return {std::nullopt, "cannot open angle file " + path};
  std::ostringstream contents;
  contents << file.rdbuf();
  AngleFileResult result = ParseAngleFile(contents.str());
  if (!result.error.empty()) result.error = path + ": " + result.error;
  return result;
}

}  // namespace wsdf::robosense
