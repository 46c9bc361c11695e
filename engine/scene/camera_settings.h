#pragma once
// The camera as the preset describes it. Pinhole and thin lens are perspective cameras with a
// vertical field of view; orthographic maps a film of `ortho_height` world units.
#include "core/field_visitors.h"
#include "core/math.h"

namespace glow {

enum class Projection { Pinhole, ThinLens, Orthographic };

struct CameraSettings {
  Projection projection = Projection::Pinhole;
  Vec3 position{0.0, 1.5, 6.0};
  Vec3 target{0.0, 0.5, 0.0};
  Vec3 up{0.0, 1.0, 0.0};
  double fov_deg = 40.0;          // vertical field of view (perspective)
  double ortho_height = 4.0;      // film height in world units (orthographic)
  double aperture_radius = 0.0;   // thin lens only, world units
  double focus_distance = 0.0;    // thin lens only; 0 focuses on the target
  double exposure_ev = 0.0;       // image scale 2^exposure_ev

  template <class V> void visitFields(V&& v) {
    v("projection", projection, Choices<Projection>{{{"pinhole", Projection::Pinhole},
                                                     {"thin_lens", Projection::ThinLens},
                                                     {"orthographic", Projection::Orthographic}}},
      "camera model");
    v("position", position, Range{-1e6, 1e6}, "world units: eye point");
    v("target", target, Range{-1e6, 1e6}, "world units: point looked at (not the position)");
    v("up", up, Range{-1.0, 1.0}, "up direction (normalised on use)");
    v("fov_deg", fov_deg, Range{0.1, 179.0}, "degrees: vertical field of view (pinhole, thin_lens)");
    v("ortho_height", ortho_height, Range{1e-6, 1e6}, "world units: film height (orthographic)");
    v("aperture_radius", aperture_radius, Range{0.0, 1e3}, "world units: lens radius (thin_lens)");
    v("focus_distance", focus_distance, Range{0.0, 1e6}, "world units: focal plane distance (thin_lens); 0 focuses on target");
    v("exposure_ev", exposure_ev, Range{-20.0, 20.0}, "stops: image is scaled by 2^exposure_ev");
  }
  bool operator==(const CameraSettings&) const = default;
};

}  // namespace glow
