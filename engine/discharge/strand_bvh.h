#pragma once
// A small bounding volume hierarchy over the strands' boxes, so GlowField's point queries
// (emission, level-set distance) touch only the strands near the query. The renderer puts the
// same boxes into Embree; this one serves the engine's own queries and tests.
#include <cstdint>
#include <span>
#include <vector>

#include "discharge/bounds.h"

namespace glow {

class StrandBvh {
 public:
  void build(std::span<const Bounds3> boxes);
  // New boxes for the same items (a physics edit grows or shrinks them, the curves stay): keeps
  // the tree and recomputes its boxes bottom-up.
  void refit(std::span<const Bounds3> boxes);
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
  uint32_t buildRange(std::span<const Bounds3> boxes, uint32_t begin, uint32_t end);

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

}  // namespace glow
