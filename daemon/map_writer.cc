#include "daemon/map_writer.h"

#include <png.h>

#include <filesystem>
#include <sstream>

#include "daemon/files/output_set.h"

namespace wsdf {
namespace {

void AppendToString(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

}  // namespace

std::string EncodePgm(const MapImage& map) {
  std::string out = "P5\n# wsdf-slam map, resolution " + std::to_string(map.resolution_m) + " m\n" +
                    std::to_string(map.width) + " " + std::to_string(map.height) + "\n255\n";
  out.append(reinterpret_cast<const char*>(map.pixels.data()), map.pixels.size());
  return out;
}

std::string EncodeMapServerYaml(const MapImage& map, const std::string& image_file) {
  std::ostringstream yaml;
  yaml.precision(9);
  yaml << "image: " << image_file << "\n"
       << "mode: trinary\n"
       << "resolution: " << map.resolution_m << "\n"
       << "origin: [" << map.origin_m.x() << ", " << map.origin_m.y() << ", 0.0]\n"
       << "negate: 0\n"
       << "occupied_thresh: 0.65\n"
       << "free_thresh: 0.196\n";
  return yaml.str();
}

std::string EncodePng(const RgbImage& image) {
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return {};
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return {};
  }
  png_set_write_fn(png, &out, AppendToString, nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int row = 0; row < image.height; ++row) {
    png_write_row(
        png, image.rgb.data() + static_cast<std::size_t>(row) * static_cast<std::size_t>(image.width) * 3);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

std::array<std::string, 3> MapFileNames(const std::string& prefix) {
  return {prefix + ".pgm", prefix + ".yaml", prefix + ".png"};
}

bool StageMapFiles(const MapImage& map, std::span<const Pose2D> trajectory, const std::string& prefix,
                   OutputSet* outputs, std::string* error) {
  const std::string png = EncodePng(DrawTrajectory(map, trajectory));
  if (png.empty()) {
    *error = "cannot encode the PNG of " + prefix;
    return false;
  }
  const std::array<std::string, 3> names = MapFileNames(prefix);
  const std::string pgm_name = std::filesystem::path(names[0]).filename().string();
  return outputs->Stage(names[0], EncodePgm(map), error) &&
         outputs->Stage(names[1], EncodeMapServerYaml(map, pgm_name), error) &&
         outputs->Stage(names[2], png, error);
}

bool WriteMapFiles(const MapImage& map, std::span<const Pose2D> trajectory, const std::string& prefix,
                   std::string* error) {
  OutputSet outputs;
  for (const std::string& name : MapFileNames(prefix)) {
    if (!outputs.Add(name, error)) return false;
  }
  return StageMapFiles(map, trajectory, prefix, &outputs, error) && outputs.Commit(error);
}

}  // namespace wsdf
