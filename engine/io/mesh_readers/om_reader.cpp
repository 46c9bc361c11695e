// OpenMesh's binary format (.om, OpenMesh/Core/IO/OMFormat.hh), read without OpenMesh: OpenMesh's
// own reader trusts every count and offset in the file (one flipped byte: SIGSEGV; issue 19).
//
// A 16-byte header ("OM", mesh kind T/Q/P, version, vertex/face/edge counts as uint32), then
// chunks until a sentinel. A chunk starts with a 16-bit header: bit 1 named, bits 2-4 entity
// (vertex 0, mesh 1, face 2, edge 4, halfedge 6, sentinel 7), bits 5-8 type (position 0, normal 1,
// texcoord 2, status 3, colour 4, custom 6, topology 7), bit 9 signed, bit 10 float, bits 11-13
// dimension - 1, bits 14-15 the size (integers 1/2/4/8 bytes, floats 4/8/16). A named chunk's
// name follows (1-byte length), and a custom chunk's type name from version 2.2 on; a custom
// chunk's data is a uint32 byte count and that many bytes. Topology before 2.0: each face's vertex
// indices (polygonal meshes: a uint16 count first); from 2.0: per edge its two half-edges as
// (next, to-vertex, face), and per face one of its half-edges; a topology chunk's integers take
// the size its bits give, whatever its float and dimension bits say.
#include <vector>

#include "core/memory_budget.h"
#include "io/mesh_readers/byte_reader.h"
#include "io/mesh_readers/mesh_builder.h"
#include "io/mesh_readers/mesh_readers.h"

namespace glow {

namespace {

enum Entity { kVertex = 0, kMesh = 1, kFace = 2, kEdge = 4, kHalfedge = 6, kSentinel = 7 };
enum Type { kPosition = 0, kCustom = 6, kTopology = 7 };

struct ChunkHeader {
  bool named;
  int entity, type;
  bool isSigned, isFloat;
  int dimensions;
  int sizeCode;
  explicit ChunkHeader(uint16_t v)
      : named((v >> 1) & 1),
        entity((v >> 2) & 7),
        type((v >> 5) & 15),
        isSigned((v >> 9) & 1),
        isFloat((v >> 10) & 1),
        dimensions(((v >> 11) & 7) + 1),
        sizeCode((v >> 14) & 3) {}
  size_t integerBytes() const { return size_t(1) << sizeCode; }
  size_t scalarBytes() const { return isFloat ? (size_t(4) << sizeCode) : integerBytes(); }
};

int version(int major, int minor) { return (major << 5) | minor; }

struct OmHeader {
  char kind;
  int version;
  uint32_t vertices, faces, edges;
};

// One integer of a topology chunk, sign-extended when the chunk is signed.
int64_t readIndex(ByteReader& in, const ChunkHeader& c, const char* what) {
  switch (c.integerBytes()) {
    case 1: return c.isSigned ? int64_t(in.read<int8_t>(what)) : int64_t(in.read<uint8_t>(what));
    case 2: return c.isSigned ? int64_t(in.read<int16_t>(what)) : int64_t(in.read<uint16_t>(what));
    case 4: return c.isSigned ? int64_t(in.read<int32_t>(what)) : int64_t(in.read<uint32_t>(what));
    default: {
      const uint64_t v = in.read<uint64_t>(what);
      return v > uint64_t(INT64_MAX) ? -1 : int64_t(v);
    }
  }
}

uint64_t elementsOf(const OmHeader& h, int entity, ByteReader& in) {
  switch (entity) {
    case kVertex: return h.vertices;
    case kFace: return h.faces;
    case kEdge: return h.edges;
    case kHalfedge: return 2 * uint64_t(h.edges);
    case kMesh: return 1;
    default: in.fail("unknown chunk entity " + std::to_string(entity));
  }
}

}  // namespace

TriangleMesh parseOm(std::string_view bytes, const std::string& name) {
  ByteReader in(bytes, name);
  const std::string_view magic = in.bytes(2, "the header");
  OmHeader h{};
  h.kind = in.read<char>("the header");
  h.version = in.read<uint8_t>("the header");
  if (magic != "OM" || (h.kind != 'T' && h.kind != 'Q' && h.kind != 'P')) in.fail("not an OM file (it must start with OMT, OMQ or OMP)");
  if (h.version > version(2, 2))
    in.fail("OM version " + std::to_string(h.version >> 5) + "." + std::to_string(h.version & 31) +
            " is newer than this reader's 2.2");
  h.vertices = in.read<uint32_t>("the header");
  h.faces = in.read<uint32_t>("the header");
  h.edges = in.read<uint32_t>("the header");
  // Positions take at least 12 bytes a vertex and topology at least 1 byte a face and 6 an edge.
  const uint64_t least = 12 * uint64_t(h.vertices) + uint64_t(h.faces) + 6 * uint64_t(h.edges);
  if (least > in.remaining())
    in.fail("the header declares " + std::to_string(h.vertices) + " vertices, " + std::to_string(h.faces) + " faces and " +
            std::to_string(h.edges) + " edges, more than the " + std::to_string(in.remaining()) + " bytes after it can hold");
  const bool halfedgeTopology = h.version >= version(2, 0);
  MeshBuilder mesh(name);
  mesh.reserve(h.vertices, std::max<uint64_t>(h.faces, 2 * uint64_t(h.edges)));
  requireMemory(bytesFor(2 * uint64_t(h.edges) + h.faces, 3 * sizeof(int64_t)), name + ": the half-edges of the OM mesh");

  bool havePositions = false, haveFaces = false, haveHalfedges = false;
  std::vector<int64_t> next, toVertex, faceOf, faceHalfedge;
  std::vector<uint32_t> corners;
  while (!in.atEnd()) {
    const ChunkHeader c(in.read<uint16_t>("a chunk header"));
    if (c.entity == kSentinel) break;
    if (c.named) in.skip(in.read<uint8_t>("a property name"), "a property name");
    if (c.type == kCustom) {
      if (h.version >= version(2, 2)) in.skip(in.read<uint8_t>("a property type name"), "a property type name");
      in.skip(in.read<uint32_t>("a custom chunk's size"), "a custom chunk");
      continue;
    }
    const uint64_t n = elementsOf(h, c.entity, in);
    if (c.entity == kVertex && c.type == kPosition) {
      if (havePositions) in.fail("a second chunk of vertex positions");
      if (c.dimensions != 3 || !c.isFloat || c.scalarBytes() > 8) in.fail("positions must be 3 floats or 3 doubles");
      in.need(bytesFor(n, 3 * c.scalarBytes()), "the positions");
      for (uint64_t v = 0; v < n; ++v) {
        Vec3 p;
        for (int k = 0; k < 3; ++k) p[k] = c.scalarBytes() == 4 ? double(in.read<float>("a position")) : in.read<double>("a position");
        if (!isFinite(p)) in.fail("vertex " + std::to_string(v) + " has a non-finite coordinate");
        mesh.addVertex(p);
      }
      havePositions = true;
    } else if (c.type == kTopology && c.entity == kFace && !halfedgeTopology) {
      const uint64_t perFace = h.kind == 'T' ? 3 : 4;
      for (uint64_t f = 0; f < n; ++f) {
        const uint64_t count = h.kind == 'P' ? in.read<uint16_t>("a face's corner count") : perFace;
        if (count < 3) in.fail("face " + std::to_string(f) + " has " + std::to_string(count) + " corners");
        in.need(bytesFor(count, c.integerBytes()), "a face");
        corners.clear();
        for (uint64_t k = 0; k < count; ++k) {
          const int64_t v = readIndex(in, c, "a corner");
          if (v < 0 || v >= int64_t(h.vertices)) in.fail("face " + std::to_string(f) + ": vertex index " + std::to_string(v) + " is out of range");
          corners.push_back(static_cast<uint32_t>(v));
        }
        mesh.addPolygon(corners);
      }
      haveFaces = true;
    } else if (c.type == kTopology && c.entity == kHalfedge) {
      in.need(bytesFor(3 * n, c.integerBytes()), "the half-edge topology");
      next.resize(n);
      toVertex.resize(n);
      faceOf.resize(n);
      for (uint64_t i = 0; i < n; ++i) {
        next[i] = readIndex(in, c, "a half-edge");
        toVertex[i] = readIndex(in, c, "a half-edge");
        faceOf[i] = readIndex(in, c, "a half-edge");
      }
      haveHalfedges = true;
    } else if (c.type == kTopology && c.entity == kFace) {
      in.need(bytesFor(n, c.integerBytes()), "the face topology");
      faceHalfedge.resize(n);
      for (uint64_t f = 0; f < n; ++f) faceHalfedge[f] = readIndex(in, c, "a face's half-edge");
      haveFaces = true;
    } else if (c.type == kTopology) {
      // Vertex (and edge) topology: one index an element, whatever the float and dimension bits
      // say (OpenMesh sets them on topology chunks too). Not needed for the faces.
      in.skip(bytesFor(n, c.integerBytes()), "a topology chunk");
    } else {
      // Normals, colours, texture coordinates, status: not used; skipped whole.
      in.skip(bytesFor(n, bytesFor(c.dimensions, c.scalarBytes())), "a chunk");
    }
  }
  if (h.vertices > 0 && !havePositions) in.fail("the file has no vertex positions");
  if (h.faces > 0 && !haveFaces) in.fail("the file has no face topology");

  if (halfedgeTopology && !faceHalfedge.empty()) {
    if (!haveHalfedges) in.fail("the file has face topology but no half-edges");
    const int64_t halfedges = static_cast<int64_t>(next.size());
    for (size_t f = 0; f < faceHalfedge.size(); ++f) {
      const std::string face = "face " + std::to_string(f);
      const int64_t start = faceHalfedge[f];
      if (start < 0) continue;  // a deleted face
      corners.clear();
      int64_t he = start;
      // Each half-edge of a face's loop belongs to it, and the loop closes within all half-edges.
      do {
        if (he < 0 || he >= halfedges) in.fail(face + ": half-edge " + std::to_string(he) + " is out of range");
        if (faceOf[he] != int64_t(f)) in.fail(face + ": its half-edge loop runs into another face");
        if (toVertex[he] < 0 || toVertex[he] >= int64_t(h.vertices)) in.fail(face + ": a half-edge points at a vertex out of range");
        if (int64_t(corners.size()) >= halfedges) in.fail(face + ": its half-edge loop does not close");
        corners.push_back(static_cast<uint32_t>(toVertex[he]));
        he = next[he];
      } while (he != start);
      if (corners.size() < 3) in.fail(face + " has " + std::to_string(corners.size()) + " corners");
      mesh.addPolygon(corners);
    }
  }
  return mesh.take();
}

}  // namespace glow
