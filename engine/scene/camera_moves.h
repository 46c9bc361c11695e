#pragma once
// The camera moves of a 3D viewport (Blender / Houdini conventions), as pure functions on the
// preset's CameraSettings: orbit about the target, pan in the view plane, dolly towards the
// target, frame a bounding box. The editor maps mouse drags to these; tests check the geometry.
#include "scene/camera_settings.h"

namespace glow {

// Turntable orbit: yaw about the world up axis through the target, then pitch about the view's
// right axis; pitch stops short of the poles so the view never flips.
CameraSettings orbitCamera(CameraSettings camera, double yawRadians, double pitchRadians);

// Moves position and target together by (dx, dy) view-plane units of the target distance
// (dx = 1 moves by the distance to the target).
CameraSettings panCamera(CameraSettings camera, double dx, double dy);

// Scales the distance to the target by `factor` (< 1 moves closer); orthographic cameras scale
// their film height instead.
CameraSettings dollyCamera(CameraSettings camera, double factor);

// Looks at the centre of [lo, hi] from the current direction, at the distance where the box's
// bounding sphere fills the vertical field of view.
CameraSettings frameBounds(CameraSettings camera, const Vec3& lo, const Vec3& hi);

}  // namespace glow
