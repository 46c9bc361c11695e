// Object File Format: "OFF", the vertex, face and edge counts, the vertices, then each face as
// its corner count and corner indices. '#' starts a comment.
#include <vector>

#include "io/mesh_readers/mesh_builder.h"
#include "io/mesh_readers/mesh_readers.h"
#include "io/mesh_readers/text_scanner.h"

namespace glow {

TriangleMesh parseOff(std::string_view bytes, const std::string& name) {
  MeshBuilder mesh(name);
  TextScanner at(bytes, name, '#');
  if (at.requireToken("\"OFF\"") != "OFF") at.fail("an OFF file must start with \"OFF\"");
  constexpr int64_t kMaxCount = UINT32_MAX;
  const int64_t nv = parseInteger(at.requireToken("the vertex count"), 0, kMaxCount, "vertex count", at);
  const int64_t nf = parseInteger(at.requireToken("the face count"), 0, kMaxCount, "face count", at);
  parseInteger(at.requireToken("the edge count"), 0, INT64_MAX, "edge count", at);  // unused
  // Each vertex takes at least 6 bytes ("0 0 0\n"), each face 8 ("3 0 1 2\n").
  const uint64_t left = bytes.size() - at.offset();
  if (static_cast<uint64_t>(nv) > left / 6 || static_cast<uint64_t>(nf) > (left - static_cast<uint64_t>(nv) * 6) / 8)
    at.fail("the header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
            " faces, more than the " + std::to_string(left) + " bytes after it can hold");
  mesh.reserve(static_cast<uint64_t>(nv), static_cast<uint64_t>(nf));
  for (int64_t i = 0; i < nv; ++i) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) p[k] = parseFiniteNumber(at.requireToken("a vertex coordinate"), at);
    mesh.addVertex(p);
  }
  std::vector<uint32_t> corners;
  for (int64_t f = 0; f < nf; ++f) {
    const int64_t n = parseInteger(at.requireToken("a face's corner count"), 0, kMaxCount, "corner count", at);
    if (n < 3) at.fail("a face needs at least 3 vertices, this one has " + std::to_string(n));
    if (static_cast<uint64_t>(n) > (bytes.size() - at.offset()) / 2)
      at.fail("a face of " + std::to_string(n) + " corners is longer than the rest of the file");
    corners.clear();
    for (int64_t k = 0; k < n; ++k) {
      const int64_t idx = parseInteger(at.requireToken("a corner index"), 0, INT64_MAX, "vertex index", at);
      if (idx >= nv) at.fail("vertex index " + std::to_string(idx) + " is out of range (" + std::to_string(nv) + " vertices)");
      corners.push_back(static_cast<uint32_t>(idx));
    }
    mesh.addPolygon(corners);
  }
  return mesh.take();
}

}  // namespace glow
