#include "daemon/server/pose_message.h"

namespace wsdf::daemon {

std::string_view ToString(TrackingState state) {
  switch (state) {
    case TrackingState::kInitialising:
      return "initialising";
    case TrackingState::kTracking:
      return "tracking";
    case TrackingState::kLost:
      return "lost";
    case TrackingState::kRelocalised:
      return "relocalised";
  }
  return "unknown";
}

}  // namespace wsdf::daemon
