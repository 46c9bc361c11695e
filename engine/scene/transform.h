#pragma once
// An object-to-world transform as artists set it: translate, Euler rotation in degrees (XYZ
// order, as Blender's default: X is applied first), and per-axis scale.
#include "core/field_range.h"
#include "core/math.h"

namespace glow {

struct Transform {
  Vec3 translate{0.0};
  Vec3 rotate_deg{0.0};
  Vec3 scale{1.0};

  template <class V> void visitFields(V&& v) {
    v("translate", translate, Range{-1e6, 1e6}, "world units");
    v("rotate_deg", rotate_deg, Range{-3600.0, 3600.0}, "degrees: Euler XYZ (X applied first)");
    v("scale", scale, Range{-1e6, 1e6}, "factor per axis; not 0 (negative mirrors)");
  }

  // M = T * Rz * Ry * Rx * S.
  Mat4 matrix() const {
    Mat4 m = glm::translate(Mat4(1.0), translate);
    m = glm::rotate(m, glm::radians(rotate_deg.z), Vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(rotate_deg.y), Vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(rotate_deg.x), Vec3(1, 0, 0));
    return glm::scale(m, scale);
  }
  bool operator==(const Transform&) const = default;
};

inline Vec3 transformPoint(const Mat4& m, const Vec3& p) { return Vec3(m * Vec4(p, 1.0)); }

}  // namespace glow
