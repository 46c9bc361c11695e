// Wavefront OBJ: "v x y z" and "f i j k ..." (1-based, negative counts back, "i/t/n" forms);
// everything else (vn, vt, g, o, s, usemtl, mtllib, l, p) is not geometry the engine uses.
#include <charconv>
#include <vector>

#include "io/mesh_readers/mesh_builder.h"
#include "io/mesh_readers/mesh_readers.h"
#include "io/mesh_readers/text_scanner.h"

namespace glow {

namespace {

// Resolves an OBJ face index: 1-based, negative counts back from the last vertex read so far.
uint32_t objIndex(std::string_view token, size_t vertexCount, const TextScanner& at) {
  const std::string_view first = token.substr(0, token.find('/'));
  long long idx = 0;
  const auto [ptr, ec] = std::from_chars(first.data(), first.data() + first.size(), idx);
  if (ec != std::errc() || ptr != first.data() + first.size() || idx == 0) at.fail("bad vertex index " + quoted(token));
  const long long resolved = idx > 0 ? idx - 1 : static_cast<long long>(vertexCount) + idx;
  if (resolved < 0 || resolved >= static_cast<long long>(vertexCount))
    at.fail("vertex index " + std::to_string(idx) + " is out of range (" + std::to_string(vertexCount) +
            " vertices defined so far)");
  return static_cast<uint32_t>(resolved);
}

}  // namespace

TriangleMesh parseObj(std::string_view bytes, const std::string& name) {
  MeshBuilder mesh(name);
  TextScanner at(bytes, name);
  std::vector<uint32_t> corners;
  std::string_view line, tag, word;
  while (at.nextLine(line)) {
    if (!nextWord(line, tag) || tag[0] == '#') continue;
    if (tag == "v") {
      Vec3 p;
      for (int k = 0; k < 3; ++k) {
        if (!nextWord(line, word)) at.fail("a vertex needs 3 coordinates");
        p[k] = parseFiniteNumber(word, at);
      }
      if (mesh.vertexCount() >= UINT32_MAX) at.fail("more than 2^32 - 1 vertices");
      mesh.addVertex(p);
    } else if (tag == "f") {
      corners.clear();
      while (nextWord(line, word)) corners.push_back(objIndex(word, mesh.vertexCount(), at));
      if (corners.size() < 3) at.fail("a face needs at least 3 vertices, this one has " + std::to_string(corners.size()));
      mesh.addPolygon(corners);
    }
  }
  return mesh.take();
}

}  // namespace glow
