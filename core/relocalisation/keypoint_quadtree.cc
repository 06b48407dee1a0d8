#include "core/relocalisation/keypoint_quadtree.h"

#include <algorithm>

namespace wsdf {
namespace {

struct Node {
  cv::Rect2f rect;
  std::vector<std::size_t> members;  // indices into the keypoints
};

std::vector<Node> Split(const Node& node, const std::vector<cv::KeyPoint>& keypoints) {
  const float half_w = node.rect.width / 2.0f, half_h = node.rect.height / 2.0f;
  std::vector<Node> children(4);
  for (std::size_t c = 0; c < 4; ++c) {
    const float x = node.rect.x + (c % 2 == 1 ? half_w : 0.0f);
    const float y = node.rect.y + (c >= 2 ? half_h : 0.0f);
    children[c].rect = cv::Rect2f(x, y, half_w, half_h);
  }
  const float mid_x = node.rect.x + half_w, mid_y = node.rect.y + half_h;
  for (const std::size_t i : node.members) {
    const cv::Point2f& p = keypoints[i].pt;
    const std::size_t c = (p.x >= mid_x ? 1u : 0u) + (p.y >= mid_y ? 2u : 0u);
    children[c].members.push_back(i);
  }
  std::erase_if(children, [](const Node& n) { return n.members.empty(); });
  return children;
}

}  // namespace

std::vector<cv::KeyPoint> DistributeQuadtree(const std::vector<cv::KeyPoint>& keypoints,
                                             const cv::Rect2f& bounds, std::size_t max_keypoints) {
  if (keypoints.empty() || max_keypoints == 0) return {};
  std::vector<Node> nodes(1);
  nodes[0].rect = bounds;
  for (std::size_t i = 0; i < keypoints.size(); ++i) nodes[0].members.push_back(i);
  while (nodes.size() < max_keypoints) {
    // The node with the most keypoints that can still be split.
    std::size_t best = nodes.size();
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      if (nodes[n].members.size() < 2 || nodes[n].rect.width < 1.0f) continue;
      if (best == nodes.size() || nodes[n].members.size() > nodes[best].members.size()) best = n;
    }
    if (best == nodes.size()) break;
    std::vector<Node> children = Split(nodes[best], keypoints);
    nodes.erase(nodes.begin() + static_cast<std::ptrdiff_t>(best));
    for (Node& child : children) nodes.push_back(std::move(child));
  }
  std::vector<std::size_t> kept;
  for (const Node& node : nodes) {
    std::size_t strongest = node.members.front();
    for (const std::size_t i : node.members)
      if (keypoints[i].response > keypoints[strongest].response) strongest = i;
    kept.push_back(strongest);
  }
  // Strongest first (then by index) so that truncation keeps the best ones.
  std::sort(kept.begin(), kept.end(), [&](std::size_t a, std::size_t b) {
    if (keypoints[a].response != keypoints[b].response) return keypoints[a].response > keypoints[b].response;
    return a < b;
  });
  if (kept.size() > max_keypoints) kept.resize(max_keypoints);
  std::sort(kept.begin(), kept.end());
  std::vector<cv::KeyPoint> result;
  result.reserve(kept.size());
  for (const std::size_t i : kept) result.push_back(keypoints[i]);
  return result;
}

}  // namespace wsdf
