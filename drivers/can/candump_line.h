#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "drivers/can/can_frame.h"

namespace wsdf::can {

/// One line of a can-utils candump log: `(1700000000.123456) can0 123#DEADBEEF`.
struct CandumpRecord {
  std::string interface;  ///< Interface name as logged, e.g. "can0" (1..21 characters).
  CanFrame frame;         ///< The frame; `frame.stamp` is the logged timestamp.
};

/// Parses one candump log line (can-utils `candump -L` / `-l` format, see docs/PROTOCOLS.md §2.8):
/// a timestamp with 6 (µs) or 9 (ns) decimals, an interface name, and the compact frame string —
/// `<3 hex id>#<data>` or `<8 hex id>#<data>` (extended; 0x20000000 set = error frame), optional `.`
/// between data bytes, `#R[len]` for remote frames, `_<9..F>` for len8_dlc, `##<flags><data>` for CAN FD;
/// an optional trailing ` R` / ` T` (candump -x) is accepted. Hex digits may be upper or lower case.
/// Returns nullopt and sets `*error` (without position prefix) on any malformed input. Thread-safe.
std::optional<CandumpRecord> ParseCandumpLine(std::string_view line, std::string* error);

/// Parses only the compact frame string (`123#DEADBEEF`), as cansend takes it. Thread-safe.
std::optional<CanFrame> ParseCandumpFrame(std::string_view text, std::string* error);

/// Formats a record exactly as `candump -L` prints it (no trailing newline): µs timestamp (truncated),
/// uppercase hex, no dots. Nullopt for a stamp before the epoch or an interface name that is empty, longer
/// than 21 characters or contains whitespace. Thread-safe.
std::optional<std::string> FormatCandumpLine(const CandumpRecord& record);

/// The compact frame string of `frame` (`123#DEADBEEF`, `12345678##1AABB`, `123#R`). Thread-safe.
std::string FormatCandumpFrame(const CanFrame& frame);

}  // namespace wsdf::can
