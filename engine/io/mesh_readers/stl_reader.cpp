// STL, ASCII ("solid name / facet normal ... / outer loop / vertex x y z (x3) / endloop / endfacet
// / endsolid") and binary (an 80-byte header, a uint32 triangle count, then 50 bytes a triangle:
// normal, three corners as float32 little-endian, a uint16 attribute). STL stores each triangle's
// corners on their own; corners at the same position are welded into one vertex (as OpenMesh's
// reader does), so edges are shared and sharpness sees the dihedral angles.
#include <array>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "core/memory_budget.h"
#include "io/mesh_readers/byte_reader.h"
#include "io/mesh_readers/mesh_builder.h"
#include "io/mesh_readers/mesh_readers.h"
#include "io/mesh_readers/text_scanner.h"

namespace glow {

namespace {

constexpr uint64_t kBinaryHeaderBytes = 84, kBinaryTriangleBytes = 50;

// Welds corners by their exact coordinates (the bits of the float the file stored).
class Welder {
 public:
  explicit Welder(MeshBuilder& mesh) : mesh_(mesh) {}
  uint32_t vertex(const std::array<float, 3>& p) {
    Key key;
    std::memcpy(key.bits.data(), p.data(), sizeof key.bits);
    for (uint32_t& b : key.bits)
      if (b == 0x80000000u) b = 0;  // -0 and +0 are one position
    const auto [it, added] = index_.try_emplace(key, static_cast<uint32_t>(mesh_.vertexCount()));
    if (added) mesh_.addVertex(Vec3(p[0], p[1], p[2]));
    return it->second;
  }

 private:
  struct Key {
    std::array<uint32_t, 3> bits;
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    size_t operator()(const Key& k) const {
      uint64_t h = 1469598103934665603ull;
      for (uint32_t b : k.bits) h = (h ^ b) * 1099511628211ull;
      return static_cast<size_t>(h);
    }
  };
  MeshBuilder& mesh_;
  std::unordered_map<Key, uint32_t, Hash> index_;
};

// The welder's hash map: about 64 bytes a corner.
void requireWelderMemory(uint64_t triangles, const std::string& name) {
  requireMemory(bytesFor(triangles, 3 * 64), name + ": welding the corners of " + std::to_string(triangles) + " STL triangles");
}

bool isBinary(std::string_view bytes) {
  if (bytes.size() < kBinaryHeaderBytes) return false;
  uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  // Binary files often start with "solid" too: the size decides.
  if (kBinaryHeaderBytes + kBinaryTriangleBytes * uint64_t(n) == bytes.size()) return true;
  return bytes.substr(0, 5) != "solid";
}

TriangleMesh parseBinary(std::string_view bytes, const std::string& name) {
  ByteReader in(bytes, name);
  in.skip(80, "the 80-byte header");
  const uint32_t n = in.read<uint32_t>("the triangle count");
  const uint64_t expected = kBinaryHeaderBytes + kBinaryTriangleBytes * uint64_t(n);
  if (expected != bytes.size())
    in.fail("the header declares " + std::to_string(n) + " triangles, which take " + std::to_string(expected) +
            " bytes, but the file is " + std::to_string(bytes.size()) + " bytes (not an STL file, or cut short)");
  MeshBuilder mesh(name);
  requireWelderMemory(n, name);
  mesh.reserve(std::min<uint64_t>(3 * uint64_t(n), UINT32_MAX), n);
  Welder weld(mesh);
  for (uint32_t t = 0; t < n; ++t) {
    in.skip(12, "a facet normal");
    std::array<uint32_t, 3> corners{};
    for (int c = 0; c < 3; ++c) {
      std::array<float, 3> p{};
      for (int k = 0; k < 3; ++k) p[k] = in.read<float>("a corner");
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
        in.fail("triangle " + std::to_string(t) + " has a non-finite corner");
      corners[c] = weld.vertex(p);
    }
    in.skip(2, "an attribute count");
    mesh.addPolygon(corners);
  }
  return mesh.take();
}

void expect(TextScanner& at, std::string_view word) {
  const std::string_view got = at.requireToken(std::string(word).c_str());
  if (got != word) at.fail("expected \"" + std::string(word) + "\", got " + quoted(got));
}

TriangleMesh parseAscii(std::string_view bytes, const std::string& name) {
  TextScanner at(bytes, name);
  MeshBuilder mesh(name);
  // A facet takes more than 60 bytes of text: that bounds the welder's memory.
  requireWelderMemory(bytes.size() / 60, name);
  Welder weld(mesh);
  // "solid NAME" and "endsolid NAME": the rest of the line is the name.
  auto skipName = [&] {
    std::string_view name;
    at.nextLine(name);
  };
  std::string_view word;
  expect(at, "solid");
  skipName();
  bool inSolid = true;
  while (at.nextToken(word)) {
    if (!inSolid) {
      if (word != "solid") at.fail("expected \"solid\", got " + quoted(word));
      skipName();
      inSolid = true;
      continue;
    }
    if (word == "endsolid") {
      skipName();
      inSolid = false;
      continue;
    }
    if (word != "facet") at.fail("expected \"facet\" or \"endsolid\", got " + quoted(word));
    expect(at, "normal");
    for (int k = 0; k < 3; ++k) parseFiniteNumber(at.requireToken("a normal coordinate"), at);
    expect(at, "outer");
    expect(at, "loop");
    std::array<uint32_t, 3> corners{};
    for (int c = 0; c < 3; ++c) {
      expect(at, "vertex");
      std::array<float, 3> p{};
      for (int k = 0; k < 3; ++k) {
        const double x = parseFiniteNumber(at.requireToken("a vertex coordinate"), at);
        if (std::abs(x) > 3.4e38) at.fail("coordinate " + std::to_string(x) + " does not fit a float");
        p[k] = static_cast<float>(x);
      }
      corners[c] = weld.vertex(p);
    }
    expect(at, "endloop");
    expect(at, "endfacet");
    mesh.addPolygon(corners);
  }
  if (inSolid) at.fail("unexpected end of file, expected \"endsolid\"");
  return mesh.take();
}

}  // namespace

TriangleMesh parseStl(std::string_view bytes, const std::string& name) {
  return isBinary(bytes) ? parseBinary(bytes, name) : parseAscii(bytes, name);
}

}  // namespace glow
