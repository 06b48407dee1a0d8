#pragma once

#include <string>

#include "core/front_end/front_end.h"
#include "core/slam/slam_state.h"
#include "slam_state.pb.h"

namespace wsdf {

/// Turns a parsed wsdf.state.SlamState message into a SlamState, checking everything a corrupt or hostile
/// file could get wrong (options out of range, non-finite numbers, arrays of different lengths, ids out of
/// order or out of range, cells far outside any map) so that nothing downstream can crash on it. The map's
/// options are `base` with the saved map shape applied. Used by DecodeSlamState. Not thread-safe.
class SlamStateProtoReader {
 public:
  explicit SlamStateProtoReader(const FrontEndOptions& base) : base_(base) {}

  /// False with error() ("invalid state: ...") on the first problem; `*out` is then unspecified.
  bool Read(const state::SlamState& message, SlamState* out);
  const std::string& error() const { return error_; }

 private:
  bool Fail(const std::string& what);
  bool ReadPose(const state::Pose2D& message, const char* what, Pose2D* pose);
  bool ReadOccupancyOptions(const state::OccupancyGridOptions& message, OccupancyGridOptions* options);
  bool ReadMapOptions(const state::MapOptions& message, FrontEndOptions* options);
  bool CheckCells(const google::protobuf::RepeatedField<std::int32_t>& x,
                  const google::protobuf::RepeatedField<std::int32_t>& y, int values, const char* what);
  bool ReadWsdfLayer(const state::WsdfLayer& message, WsdfMap* map);
  bool ReadOccupancyLayer(const state::OccupancyLayer& message, OccupancyGrid* grid);
  bool ReadDescription(const state::Submap& message, SlamStateSubmapDescription* out);
  bool ReadSubmap(const state::Submap& message, int id, const FrontEndOptions& options, SlamStateSubmap* out);
  bool ReadConstraint(const state::Constraint& message, std::size_t nodes, std::size_t submaps,
                      PoseGraphConstraint* out);

  FrontEndOptions base_;
  std::string error_;
};

}  // namespace wsdf
