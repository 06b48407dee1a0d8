#include "daemon/files/relations_file.h"

#include <array>
#include <cmath>

#include "daemon/files/text_file_lines.h"

namespace wsdf {
namespace {

constexpr std::array<const char*, 8> kFieldNames = {"t1", "t2", "x", "y", "z", "roll", "pitch", "yaw"};

}  // namespace

std::optional<Relation> ParseRelationLine(std::string_view line, std::string* error) {
  std::array<double, 8> values{};
  if (!ParseNumberFields(line, kFieldNames, values, error)) return std::nullopt;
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
