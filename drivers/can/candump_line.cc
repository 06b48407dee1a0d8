#include "drivers/can/candump_line.h"

#include <cctype>
#include <cstdint>
#include <cstdio>

namespace wsdf::can {
namespace {

constexpr std::size_t kMaxInterfaceNameLength = 21;  // canplayer's limit.
constexpr std::uint32_t kErrorFlag = 0x20000000;     // CAN_ERR_FLAG in an 8-digit id.
constexpr char kHexDigits[] = "0123456789ABCDEF";
constexpr std::size_t kMaxSecondsDigits = 10;        // candump prints %010lu.
constexpr std::int64_t kMaxSeconds = 9'223'372'035;  // Largest whole second representable in int64 ns.

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

bool Fail(std::string* error, std::string message) {
  *error = std::move(message);
  return false;
}

bool ParseId(std::string_view id_text, CanFrame* frame, std::string* error) {
  if (id_text.size() != 3 && id_text.size() != 8) {
    return Fail(error, "CAN id must have 3 (standard) or 8 (extended) hex digits, got '" +
                           std::string(id_text) + "'");
  }
  std::uint32_t id = 0;
  for (char c : id_text) {
    const int v = HexValue(c);
    if (v < 0) return Fail(error, "invalid hex digit in CAN id '" + std::string(id_text) + "'");
    id = (id << 4) | static_cast<std::uint32_t>(v);
  }
  if (id_text.size() == 3) {
    if (id > CanFrame::kStandardIdMask)
      return Fail(error, "standard CAN id above 0x7FF: " + std::string(id_text));
    frame->id = id;
    return true;
  }
  if ((id & ~(CanFrame::kExtendedIdMask | kErrorFlag)) != 0) {
    return Fail(error, "extended CAN id has flag bits 30/31 set: " + std::string(id_text));
  }
  frame->error = (id & kErrorFlag) != 0;
  frame->extended = !frame->error;
  frame->id = id & CanFrame::kExtendedIdMask;
  return true;
}

bool ParseData(std::string_view text, std::size_t max_length, CanFrame* frame, std::string* error) {
  std::size_t length = 0;
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] == '.') {
      ++i;
      continue;
    }
    if (i + 1 >= text.size()) return Fail(error, "odd number of hex digits in CAN data");
    const int hi = HexValue(text[i]), lo = HexValue(text[i + 1]);
    if (hi < 0 || lo < 0) return Fail(error, "invalid hex digit in CAN data");
    if (length == max_length) return Fail(error, "more than " + std::to_string(max_length) + " data bytes");
    frame->data[length++] = static_cast<std::uint8_t>(hi * 16 + lo);
    i += 2;
  }
  frame->length = static_cast<std::uint8_t>(length);
  return true;
}

bool ParseClassicPayload(std::string_view text, CanFrame* frame, std::string* error) {
  if (!text.empty() && (text[0] == 'R' || text[0] == 'r')) {
    if (frame->error) return Fail(error, "an error frame cannot be a remote request");
    frame->remote = true;
    if (text.size() == 1) return true;
    const int len = HexValue(text[1]);
    if (text.size() != 2 || len < 0 || len > 8)
      return Fail(error, "remote frame length must be one digit 0..8");
    frame->length = static_cast<std::uint8_t>(len);
    return true;
  }
  const std::size_t underscore = text.find('_');
  if (!ParseData(text.substr(0, underscore), CanFrame::kMaxClassicLength, frame, error)) return false;
  if (underscore == std::string_view::npos) return true;
  const std::string_view dlc = text.substr(underscore + 1);
  const int value = dlc.size() == 1 ? HexValue(dlc[0]) : -1;
  if (frame->length != 8 || value < 9)
    return Fail(error, "len8_dlc suffix needs 8 data bytes and a digit 9..F");
  frame->len8_dlc = static_cast<std::uint8_t>(value);
  return true;
}

bool ParseFdPayload(std::string_view text, CanFrame* frame, std::string* error) {
  if (frame->error) return Fail(error, "an error frame cannot be a CAN FD frame");
  const int flags = text.empty() ? -1 : HexValue(text[0]);
  if (flags < 0) return Fail(error, "CAN FD frame needs a flags hex digit after '##'");
  frame->fd = true;
  frame->fd_flags =
      static_cast<std::uint8_t>(flags & (CanFrame::kFdBitRateSwitch | CanFrame::kFdErrorStateIndicator));
  if (!ParseData(text.substr(1), CanFrame::kMaxFdLength, frame, error)) return false;
  if (!IsValidFdLength(frame->length)) {
    return Fail(error, "invalid CAN FD data length " + std::to_string(frame->length));
  }
  return true;
}

bool ParseTimestamp(std::string_view text, SensorTime* stamp, std::string* error) {
  const std::size_t dot = text.find('.');
  if (dot == std::string_view::npos || dot == 0 || dot > kMaxSecondsDigits) {
    return Fail(error, "timestamp must be '(<seconds>.<fraction>)'");
  }
  const std::string_view fraction = text.substr(dot + 1);
  if (fraction.size() != 6 && fraction.size() != 9)
    return Fail(error, "timestamp fraction must have 6 or 9 digits");
  std::int64_t seconds = 0, fraction_value = 0;
  for (char c : text.substr(0, dot)) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return Fail(error, "non-digit in timestamp seconds");
    seconds = seconds * 10 + (c - '0');
  }
  for (char c : fraction) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return Fail(error, "non-digit in timestamp fraction");
    fraction_value = fraction_value * 10 + (c - '0');
  }
  if (seconds > kMaxSeconds) return Fail(error, "timestamp beyond the year 2262");
  const std::int64_t ns = fraction.size() == 6 ? fraction_value * 1000 : fraction_value;
  *stamp = SensorTime(SensorDuration(seconds * 1'000'000'000 + ns));
  return true;
}

}  // namespace

std::optional<CanFrame> ParseCandumpFrame(std::string_view text, std::string* error) {
  CanFrame frame;
  const std::size_t hash = text.find('#');
  if (hash == std::string_view::npos) {
    Fail(error, "CAN frame '" + std::string(text.substr(0, 32)) + "' has no '#'");
    return std::nullopt;
  }
  if (!ParseId(text.substr(0, hash), &frame, error)) return std::nullopt;
  const std::string_view payload = text.substr(hash + 1);
  const bool ok = !payload.empty() && payload[0] == '#' ? ParseFdPayload(payload.substr(1), &frame, error)
                                                        : ParseClassicPayload(payload, &frame, error);
  if (!ok) return std::nullopt;
  return frame;
}

std::optional<CandumpRecord> ParseCandumpLine(std::string_view line, std::string* error) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (line.empty() || line[0] != '(') {
    Fail(error, "line does not start with '(' timestamp");
    return std::nullopt;
  }
  const std::size_t close = line.find(')');
  if (close == std::string_view::npos || close + 1 >= line.size() || line[close + 1] != ' ') {
    Fail(error, "timestamp must be followed by ') '");
    return std::nullopt;
  }
  CandumpRecord record;
  if (!ParseTimestamp(line.substr(1, close - 1), &record.frame.stamp, error)) return std::nullopt;
  std::string_view rest = line.substr(close + 2);
  const std::size_t space = rest.find(' ');
  if (space == std::string_view::npos || space == 0 || space > kMaxInterfaceNameLength) {
    Fail(error, "expected '<interface> <frame>' after the timestamp (interface 1..21 characters)");
    return std::nullopt;
  }
  record.interface = std::string(rest.substr(0, space));
  rest = rest.substr(space + 1);
  if (rest.size() >= 2 && rest[rest.size() - 2] == ' ' && (rest.back() == 'R' || rest.back() == 'T')) {
    rest.remove_suffix(2);
  }
  std::optional<CanFrame> frame = ParseCandumpFrame(rest, error);
  if (!frame) return std::nullopt;
  frame->stamp = record.frame.stamp;
  record.frame = *frame;
  return record;
}

std::string FormatCandumpFrame(const CanFrame& frame) {
  char id[16];
  if (frame.extended || frame.error) {
    const std::uint32_t value = (frame.id & CanFrame::kExtendedIdMask) | (frame.error ? kErrorFlag : 0u);
    std::snprintf(id, sizeof id, "%08X", static_cast<unsigned>(value));
  } else {
    std::snprintf(id, sizeof id, "%03X", static_cast<unsigned>(frame.id & CanFrame::kStandardIdMask));
  }
  std::string text = std::string(id) + '#';
  if (frame.fd) text += std::string("#") + kHexDigits[frame.fd_flags & 0x0F];
  if (frame.remote && !frame.fd) {
    text += 'R';
    if (frame.length > 0 && frame.length <= 8) text += kHexDigits[frame.length];
    return text;
  }
  for (std::size_t i = 0; i < frame.length; ++i) {
    text += kHexDigits[frame.data[i] >> 4];
    text += kHexDigits[frame.data[i] & 0x0F];
  }
  if (!frame.fd && frame.length == 8 && frame.len8_dlc > 8 && frame.len8_dlc <= 15) {
    text += '_';
    text += kHexDigits[frame.len8_dlc];
  }
  return text;
}

std::optional<std::string> FormatCandumpLine(const CandumpRecord& record) {
  const std::int64_t ns = record.frame.stamp.time_since_epoch().count();
  if (ns < 0 || record.interface.empty() || record.interface.size() > kMaxInterfaceNameLength ||
      record.interface.find_first_of(" \t\r\n") != std::string::npos) {
    return std::nullopt;
  }
  char stamp[40];
  std::snprintf(stamp, sizeof stamp, "(%010lld.%06lld) ", static_cast<long long>(ns / 1'000'000'000),
                static_cast<long long>((ns % 1'000'000'000) / 1000));
  return std::string(stamp) + record.interface + ' ' + FormatCandumpFrame(record.frame);
}

}  // namespace wsdf::can
