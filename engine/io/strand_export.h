#pragma once
// Command-line outputs of the strand stage: strands.json and the sharpness heat map.
#include <string>
#include <vector>

#include "strands/sharpness.h"
#include "strands/strand_set.h"

namespace glow {

// {"strands": [{"mesh": m, "root": v, "points": [[x,y,z] x 4]}, ...], "messages": [...]}.
// Explicit strands have "mesh": -1 and no "root". Atomic.
void writeStrandsJson(const std::string& path, const StrandSet& strands);

// One world-space mesh coloured by sharpness, like the supplement's Fig. 1 (left).
struct SharpnessHeatmapPart {
  const TriangleMesh* worldMesh;
  const SurfaceSharpness* sharpness;
};
// Colours are viridis(S / max S) per part; vertices chosen as roots are painted white, so the
// samples show on the map as in the figure. `rootsPerPart[i]` lists part i's root vertices.
void writeSharpnessHeatmap(const std::string& path, const std::vector<SharpnessHeatmapPart>& parts,
                           const std::vector<std::vector<uint32_t>>& rootsPerPart);

}  // namespace glow
