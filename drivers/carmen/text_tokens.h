#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace wsdf {

/// Splits a text line into whitespace-separated tokens (space, tab, CR, LF, VT, FF). The views point
/// into `line`, which must outlive them. Pure function; thread-safe.
std::vector<std::string_view> SplitTokens(std::string_view line);

/// Parses a whole token as a decimal floating-point number ("1.5", "-2e-3", "+7", "nan", "inf").
/// Returns std::nullopt when the token is empty, has trailing characters, or is not a number at all.
/// Pure function; locale-independent; thread-safe.
std::optional<double> ParseDouble(std::string_view token);

/// Parses a whole token as a decimal integer; std::nullopt if it is not one (or does not fit).
std::optional<long long> ParseInteger(std::string_view token);

}  // namespace wsdf
