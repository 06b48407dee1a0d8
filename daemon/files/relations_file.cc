#include "daemon/files/relations_file.h"

#include <array>
#include <cmath>

#include "daemon/files/text_file_lines.h"
#include "drivers/carmen/text_tokens.h"

namespace wsdf {
namespace {

constexpr std::array<const char*, 8> kFieldNames = {"t1", "t2", "x", "y", "z", "roll", "pitch", "yaw"};

}  // namespace

std::optional<Relation> ParseRelationLine(std::string_view line, std::string* error) {
  error->clear();
  const std::vector<std::string_view> tokens = SplitTokens(line);
  if (tokens.empty() || tokens.front().front() == '#') return std::nullopt;
  if (tokens.size() != kFieldNames.size()) {
    *error = "expected 8 values (t1 t2 x y z roll pitch yaw), got " + std::to_string(tokens.size());
    return std::nullopt;
  }
  std::array<double, 8> values{};
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::optional<double> value = ParseDouble(tokens[i]);
    if (!value || !std::isfinite(*value)) {
      *error = std::string(kFieldNames[i]) + " \"" + std::string(tokens[i]) + "\" is not a finite number";
      return std::nullopt;
    }
    values[i] = *value;
  }
  return Relation{values[0], values[1], Pose2D(values[2], values[3], values[7])};
}

std::vector<Relation> ParseRelations(std::string_view contents, const std::string& source_name) {
  std::vector<Relation> relations;
  ParseTextLines(contents, source_name, ParseRelationLine,
                 [&relations](Relation relation) { relations.push_back(relation); });
  return relations;
}

std::vector<Relation> ReadRelations(const std::filesystem::path& path) {
  return ParseRelations(ReadTextFile(path), path.string());
}

}  // namespace wsdf
