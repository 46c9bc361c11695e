#pragma once
// A small bounding volume hierarchy over the strands' boxes, so the tests' whole-field queries
// (tests/support/glow_queries.h: emission, level-set distance) touch only the strands near the
// query. The renderer puts the same boxes into Embree (render/glow_accel.h); this one serves the
// tests only.
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <span>
#include <vector>

#include "discharge/bounds.h"

namespace glow::test {

class StrandBvh {
 public:
  explicit StrandBvh(std::span<const Bounds3> boxes) {
    items_.resize(boxes.size());
    std::iota(items_.begin(), items_.end(), 0u);
    if (!boxes.empty()) buildRange(boxes, 0, static_cast<uint32_t>(boxes.size()));
  }
  size_t itemCount() const { return items_.size(); }

  // Calls visit(i) for every item whose box contains x.
  template <typename Visit>
  void forEachContaining(const Vec3& x, Visit&& visit) const;

  // min_i distanceTo(i), visiting items in no particular order and skipping subtrees whose box
  // is farther than the best so far. distanceTo(i) must be >= the distance to item i's box.
  template <typename Distance>
  double nearest(const Vec3& x, Distance&& distanceTo) const;

 private:
  struct Node {
    Bounds3 box;
    uint32_t first = 0;  // leaf: first item; inner: index of the second child
    uint32_t count = 0;  // items in a leaf, 0 for an inner node (first child is the next node)
  };
  static constexpr uint32_t kLeafSize = 4;

  // Median split on the longest axis of the centres: depth stays log2(n), well under the
  // traversal stack of 64.
  uint32_t buildRange(std::span<const Bounds3> boxes, uint32_t begin, uint32_t end) {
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
    auto key = [&](uint32_t item) { return boxes[item].empty() ? kInfinity : boxes[item].centre()[axis]; };
    std::nth_element(items_.begin() + begin, items_.begin() + mid, items_.begin() + end,
                     [&](uint32_t a, uint32_t b) { return key(a) < key(b); });
    buildRange(boxes, begin, mid);
    const uint32_t second = buildRange(boxes, mid, end);
    nodes_[index].first = second;
    nodes_[index].count = 0;
    return index;
  }

  std::vector<Node> nodes_;
  std::vector<uint32_t> items_;
};

template <typename Visit>
void StrandBvh::forEachContaining(const Vec3& x, Visit&& visit) const {
  if (nodes_.empty()) return;
  uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!node.box.contains(x)) continue;
    if (node.count > 0) {
      for (uint32_t i = 0; i < node.count; ++i) visit(items_[node.first + i]);
    } else {
      const uint32_t self = static_cast<uint32_t>(&node - nodes_.data());
      stack[top++] = node.first;
      stack[top++] = self + 1;
    }
  }
}

template <typename Distance>
double StrandBvh::nearest(const Vec3& x, Distance&& distanceTo) const {
  double best = kInfinity;
  if (nodes_.empty()) return best;
  uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const uint32_t index = stack[--top];
    const Node& node = nodes_[index];
    if (node.box.distance(x) >= best) continue;
    if (node.count > 0) {
      for (uint32_t i = 0; i < node.count; ++i) best = std::min(best, distanceTo(items_[node.first + i]));
    } else {
      stack[top++] = node.first;
      stack[top++] = index + 1;
    }
  }
  return best;
}

}  // namespace glow::test
