#pragma once

#include <span>
#include <string>

#include "core/map_image.h"
#include "core/pose2d.h"

namespace wsdf {

/// Writes a map as `<prefix>.pgm` + `<prefix>.yaml` (ROS map_server format: binary PGM, trinary mode) and
/// `<prefix>.png` (the map in colour with the trajectory drawn on it). Every file is written atomically
/// (temporary + rename). Returns false with `*error` set on the first failure.
bool WriteMapFiles(const MapImage& map, std::span<const Pose2D> trajectory, const std::string& prefix,
                   std::string* error);

/// The PGM (P5) bytes of a map image.
std::string EncodePgm(const MapImage& map);
/// The map_server YAML that points at `image_file` (a file name relative to the YAML).
std::string EncodeMapServerYaml(const MapImage& map, const std::string& image_file);
/// The PNG bytes of an RGB image; empty on a libpng failure.
std::string EncodePng(const RgbImage& image);

}  // namespace wsdf
