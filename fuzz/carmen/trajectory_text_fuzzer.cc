// Fuzzes the TUM and relations parsers on whole texts: malformed input must come back as a TextFileError
// (or a line error), never a crash; parsed poses must be finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "daemon/files/relations_file.h"
#include "daemon/files/text_file_error.h"
#include "daemon/files/tum_trajectory_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    for (const wsdf::StampedPose2D& pose : wsdf::ParseTumTrajectory(text, "fuzz.tum")) {
      if (!std::isfinite(pose.stamp_s) || !std::isfinite(pose.pose.yaw())) std::abort();
    }
  } catch (const wsdf::TextFileError&) {
  }
  try {
    for (const wsdf::Relation& relation : wsdf::ParseRelations(text, "fuzz.relations")) {
      if (!std::isfinite(relation.t1_s) || !std::isfinite(relation.T_1_2.x())) std::abort();
    }
  } catch (const wsdf::TextFileError&) {
  }
  return 0;
}
