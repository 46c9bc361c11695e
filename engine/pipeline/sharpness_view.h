#pragma once
// The editor's sharpness display (the supplement's Fig. 1, left): each pixel shows the
// viridis colour of S(v), interpolated over the visible triangle, on meshes that grow strands;
// other surfaces are grey. One camera ray per pixel through the render scene's BVH.
#include <vector>

#include "pipeline/stage_cache.h"

namespace glow {

// RGB, display-referred (already sRGB-encoded), row-major from the top-left.
std::vector<float> renderSharpnessView(const SceneStages& stages, int width, int height);

}  // namespace glow
