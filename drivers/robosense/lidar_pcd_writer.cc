#include "drivers/robosense/lidar_pcd_writer.h"

#include <array>
#include <charconv>
#include <fstream>

namespace wsdf {
namespace {

template <typename T>
void AppendNumber(std::string* line, T value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  line->append(buffer.data(), result.ptr);
}

}  // namespace

bool WriteAsciiPcd(const LidarFrame& frame, std::ostream& out) {
  const std::size_t count = frame.points.size();
  out << "# .PCD v0.7 - Point Cloud Data file format\n"
      << "VERSION 0.7\n"
      << "FIELDS x y z intensity ring time\n"
      << "SIZE 4 4 4 4 2 4\n"
      << "TYPE F F F F U F\n"
      << "COUNT 1 1 1 1 1 1\n"
      << "WIDTH " << count << "\n"
      << "HEIGHT 1\n"
      << "VIEWPOINT 0 0 0 1 0 0 0\n"
      << "POINTS " << count << "\n"
      << "DATA ascii\n";
  std::string line;
  for (const LidarPoint& point : frame.points) {
    line.clear();
    AppendNumber(&line, point.x_m);
    line += ' ';
    AppendNumber(&line, point.y_m);
    line += ' ';
    AppendNumber(&line, point.z_m);
    line += ' ';
    AppendNumber(&line, point.intensity);
    line += ' ';
    AppendNumber(&line, point.ring);
    line += ' ';
    AppendNumber(&line, point.time_offset_s);
    line += '\n';
    out << line;
  }
  return static_cast<bool>(out);
}

std::string WriteAsciiPcdFile(const LidarFrame& frame, const std::string& path) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) return "cannot create " + path;
  if (!WriteAsciiPcd(frame, file)) return "write failed: " + path;
  file.close();
  if (!file) return "write failed: " + path;
  return {};
}

}  // namespace wsdf
