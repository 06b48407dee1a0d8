#include "core/relocalisation/keypoint_quadtree.h"

#include <gtest/gtest.h>

namespace wsdf {
namespace {

TEST(KeypointQuadtree, SpreadsAndKeepsTheStrongest) {
  std::vector<cv::KeyPoint> keypoints;
  // A dense cluster in one corner and a few isolated keypoints elsewhere.
  for (int i = 0; i < 50; ++i)
    keypoints.emplace_back(
        cv::Point2f(1.0f + 0.1f * static_cast<float>(i % 7), 1.0f + 0.1f * static_cast<float>(i / 7)), 7.0f,
        -1.0f, static_cast<float>(i));
  keypoints.emplace_back(cv::Point2f(90.0f, 90.0f), 7.0f, -1.0f, 1.0f);
  keypoints.emplace_back(cv::Point2f(90.0f, 10.0f), 7.0f, -1.0f, 1.0f);
  keypoints.emplace_back(cv::Point2f(10.0f, 90.0f), 7.0f, -1.0f, 1.0f);
  const std::vector<cv::KeyPoint> kept = DistributeQuadtree(keypoints, cv::Rect2f(0, 0, 100, 100), 4);
  ASSERT_EQ(kept.size(), 4u);
  int isolated = 0;
  float cluster_response = -1.0f;
  for (const cv::KeyPoint& kp : kept) {
    if (kp.pt.x > 50.0f || kp.pt.y > 50.0f)
      ++isolated;
    else
      cluster_response = kp.response;
  }
  EXPECT_EQ(isolated, 3) << "every quadrant keeps one keypoint";
  EXPECT_FLOAT_EQ(cluster_response, 49.0f) << "the cluster keeps its strongest";
  EXPECT_TRUE(DistributeQuadtree({}, cv::Rect2f(0, 0, 10, 10), 5).empty());
  // Keypoints closer than a pixel share a node: asking for more than there are keeps one per pixel-sized
  // node.
  const std::size_t all = DistributeQuadtree(keypoints, cv::Rect2f(0, 0, 100, 100), 1000).size();
  EXPECT_GE(all, 4u);
  EXPECT_LT(all, keypoints.size());
}

}  // namespace
}  // namespace wsdf
