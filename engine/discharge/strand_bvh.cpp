#include "discharge/strand_bvh.h"

#include <numeric>

namespace glow {

namespace {
constexpr uint32_t kLeafSize = 4;
}

void StrandBvh::build(std::span<const Bounds3> boxes) {
  nodes_.clear();
  items_.resize(boxes.size());
  std::iota(items_.begin(), items_.end(), 0u);
  if (!boxes.empty()) buildRange(boxes, 0, static_cast<uint32_t>(boxes.size()));
}

void StrandBvh::refit(std::span<const Bounds3> boxes) {
  // Nodes are stored parent before children (depth first), so walking backwards visits the
  // children of a node before the node itself.
  for (size_t n = nodes_.size(); n-- > 0;) {
    Node& node = nodes_[n];
    Bounds3 box;
    if (node.count > 0) {
      for (uint32_t i = 0; i < node.count; ++i) box.extend(boxes[items_[node.first + i]]);
    } else {
      box.extend(nodes_[n + 1].box);
      box.extend(nodes_[node.first].box);
    }
    node.box = box;
  }
}

// Median split on the longest axis of the centres: depth stays log2(n), well under the
// traversal stack of 64.
uint32_t StrandBvh::buildRange(std::span<const Bounds3> boxes, uint32_t begin, uint32_t end) {
  const uint32_t index = static_cast<uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Bounds3 box, centres;
  for (uint32_t i = begin; i < end; ++i) {
    box.extend(boxes[items_[i]]);
    if (!boxes[items_[i]].empty()) centres.extend(boxes[items_[i]].centre());
  }
  nodes_[index].box = box;
  if (end - begin <= kLeafSize || centres.empty()) {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  const int axis = centres.longestAxis();
  const uint32_t mid = begin + (end - begin) / 2;
  auto key = [&](uint32_t item) {
    return boxes[item].empty() ? kInfinity : boxes[item].centre()[axis];
  };
  std::nth_element(items_.begin() + begin, items_.begin() + mid, items_.begin() + end,
                   [&](uint32_t a, uint32_t b) { return key(a) < key(b); });
  buildRange(boxes, begin, mid);
  const uint32_t second = buildRange(boxes, mid, end);
  nodes_[index].first = second;
  nodes_[index].count = 0;
  return index;
}

}  // namespace glow
