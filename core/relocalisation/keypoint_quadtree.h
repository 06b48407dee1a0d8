#pragma once

#include <cstddef>
#include <vector>

#include <opencv2/core/types.hpp>

namespace wsdf {

/// Spreads keypoints over an image as ORB-SLAM2's ExtractorNode quadtree does: the image rectangle is split
/// into four repeatedly (the node holding the most keypoints first) until there are `max_keypoints` nodes or
/// no node holds more than one keypoint; each node then keeps its strongest keypoint (largest response).
/// Deterministic: ties keep the earlier keypoint. Returns at most `max_keypoints` keypoints.
std::vector<cv::KeyPoint> DistributeQuadtree(const std::vector<cv::KeyPoint>& keypoints,
                                             const cv::Rect2f& bounds, std::size_t max_keypoints);

}  // namespace wsdf
