#pragma once
// Command-line outputs of the strand stage: the strands as JSON (exact Bezier control points),
// as OBJ or PLY curves that Blender and Houdini import (polylines sampled along each Bezier), and
// the sharpness heat map. docs/cli.md "glow strands" gives each format.
#include <optional>
#include <string>
#include <vector>

#include "strands/sharpness.h"
#include "strands/strand_set.h"

namespace glow {

// {"strands": [{"mesh": m, "root": v, "points": [[x,y,z] x 4]}, ...], "messages": [...]}.
// Explicit strands have "mesh": -1 and no "root". Atomic.
void writeStrandsJson(const std::string& path, const StrandSet& strands);

enum class StrandFormat { Json, Obj, Ply };
// "json", "obj", "ply"; nullopt otherwise.
std::optional<StrandFormat> parseStrandFormat(const std::string& name);

// OBJ: `segments` + 1 points per strand (B(t) at t = k / segments, root first), joined by one
// 2-point `l` record per segment (`l a a+1`: what Blender 3.4's importer reads as edges; it keeps
// only the first two indices of a longer `l`), grouped by mesh (`g mesh_<m>`, `g drawn` for the
// hand-drawn ones). OBJ has no per-strand attributes (the PLY has them).
void writeStrandsObj(const std::string& path, const StrandSet& strands, int segments);
// ASCII PLY: the same points as vertices with per-vertex `int strand`, `int mesh`, `int root`
// (-1 for hand-drawn strands) and `float u` (the curve parameter t, 0 at the root), and one
// `edge` element (vertex1, vertex2) per segment. Houdini imports the properties as point
// attributes; Blender's importer makes the edges (and ignores the attributes).
void writeStrandsPly(const std::string& path, const StrandSet& strands, int segments);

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
