#pragma once
// Reading meshes from disk. OBJ and OFF are parsed here, so that a malformed file is reported
// with its line and non-manifold fans are kept as written (OpenMesh's half-edge structure would
// drop them); PLY, STL and OM go through OpenMesh. Polygons are fanned into triangles.
#include <string>

#include "scene/triangle_mesh.h"

namespace glow {

// Throws GlowError "file:line: what" on a missing, unreadable or malformed file.
TriangleMesh loadMeshFile(const std::string& path);

// Writes an ASCII PLY with per-vertex colours (0..1 linear values mapped to 8 bits) and one
// extra float property per vertex (e.g. "sharpness"). Atomic: a temp file renamed into place.
void writeColouredPly(const std::string& path, const TriangleMesh& mesh, const std::vector<Vec3>& colours,
                      const std::string& scalarName, const std::vector<double>& scalars);

}  // namespace glow
