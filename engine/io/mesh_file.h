#pragma once
// Reading meshes from disk: a regular file of at most kMaxMeshBytes (io/file_access.h), parsed by
// the project's own reader of its format (io/mesh_readers/), so a malformed file is reported
// with its line or byte and non-manifold fans are kept as written. Polygons are fanned into
// triangles.
#include <string>

#include "scene/triangle_mesh.h"

namespace glow {

// Throws GlowError "file:line: what" (or "file: byte N: what") on a missing, unreadable or
// malformed file, or one that would not fit the memory budget.
TriangleMesh loadMeshFile(const std::string& path);

// Writes an ASCII PLY with per-vertex colours (0..1 linear values mapped to 8 bits) and one
// extra float property per vertex (e.g. "sharpness"). Atomic: a temp file renamed into place.
void writeColouredPly(const std::string& path, const TriangleMesh& mesh, const std::vector<Vec3>& colours,
                      const std::string& scalarName, const std::vector<double>& scalars);

}  // namespace glow
