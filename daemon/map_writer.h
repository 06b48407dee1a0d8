#pragma once

#include <array>
#include <span>
#include <string>

#include "core/common/pose2d.h"
#include "core/map/map_image.h"

namespace wsdf {

class OutputSet;

/// Writes a map as `<prefix>.pgm` + `<prefix>.yaml` (ROS map_server format: binary PGM, trinary mode) and
/// `<prefix>.png` (the map in colour with the trajectory drawn on it). Every file is written atomically
/// (temporary + rename), and the three all or none. Returns false with `*error` set on the first failure.
bool WriteMapFiles(const MapImage& map, std::span<const Pose2D> trajectory, const std::string& prefix,
                   std::string* error);
/// The same three files staged in `outputs`, which must hold `<prefix>.pgm`, `.yaml` and `.png` already
/// (MapFileNames); they appear when the caller commits the set with its other outputs.
bool StageMapFiles(const MapImage& map, std::span<const Pose2D> trajectory, const std::string& prefix,
                   OutputSet* outputs, std::string* error);
/// The files a map prefix names: `<prefix>.pgm`, `<prefix>.yaml`, `<prefix>.png`.
std::array<std::string, 3> MapFileNames(const std::string& prefix);

/// The PGM (P5) bytes of a map image.
std::string EncodePgm(const MapImage& map);
/// The map_server YAML that points at `image_file` (a file name relative to the YAML).
std::string EncodeMapServerYaml(const MapImage& map, const std::string& image_file);
/// The PNG bytes of an RGB image; empty on a libpng failure.
std::string EncodePng(const RgbImage& image);

}  // namespace wsdf
