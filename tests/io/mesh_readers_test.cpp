// The project's own mesh readers (issue 19): on valid files they read what OpenMesh reads (an
// independent implementation of every format), and no damaged file gets past them as anything
// but a GlowError naming the file and the line or byte.
#include <gtest/gtest.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <algorithm>
#include <array>
#include <fstream>
#include <map>
#include <random>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/mesh_file.h"
#include "io/mesh_readers/mesh_readers.h"
#include "scene/procedural_mesh.h"
#include "support/test_paths.h"

namespace glow {
namespace {

using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<>;

// A triangle as its three corner positions, rotated to start at the smallest corner (the
// orientation is kept): two meshes with the same surface give the same multiset, whatever their
// vertex numbering.
using Corner = std::array<float, 3>;
using Triangle = std::array<Corner, 3>;

std::multiset<Triangle> trianglesOf(const std::vector<Vec3>& positions, const std::vector<std::array<uint32_t, 3>>& tris) {
  std::multiset<Triangle> out;
  for (const auto& t : tris) {
    Triangle c;
    for (int k = 0; k < 3; ++k)
      c[k] = {float(positions[t[k]].x), float(positions[t[k]].y), float(positions[t[k]].z)};  // stored as floats
    const int first = int(std::min_element(c.begin(), c.end()) - c.begin());
    std::rotate(c.begin(), c.begin() + first, c.end());
    out.insert(c);
  }
  return out;
}

// What OpenMesh reads from `path`, fanned the way Glow fans polygons.
TriangleMesh readWithOpenMesh(const std::string& path) {
  PolyMesh om;
  OpenMesh::IO::Options options;
  if (!OpenMesh::IO::read_mesh(om, path, options)) throw std::runtime_error("OpenMesh cannot read " + path);
  TriangleMesh mesh;
  for (auto v : om.vertices()) mesh.positions.emplace_back(om.point(v)[0], om.point(v)[1], om.point(v)[2]);
  for (auto f : om.faces()) {
    std::vector<uint32_t> c;
    for (auto v : om.fv_range(f)) c.push_back(uint32_t(v.idx()));
    for (size_t i = 1; i + 1 < c.size(); ++i) mesh.triangles.push_back({c[0], c[i], c[i + 1]});
  }
  return mesh;
}

PolyMesh toOpenMesh(const TriangleMesh& m) {
  PolyMesh om;
  std::vector<PolyMesh::VertexHandle> v;
  for (const Vec3& p : m.positions) v.push_back(om.add_vertex(PolyMesh::Point(float(p.x), float(p.y), float(p.z))));
  for (const auto& t : m.triangles) om.add_face(v[t[0]], v[t[1]], v[t[2]]);
  return om;
}

// A closed mesh with sharp edges, made by the project (no shared file needed).
TriangleMesh chamferedBox() {
  ChamferedBoxMesh box;
  box.chamfer = 0.12;
  return buildProceduralMesh(ProceduralMesh{box});
}

struct Written {
  std::string path;
  bool welded;  // STL: corners are welded by position, so vertex order is the reader's own
  bool text;    // coordinates printed in decimal (OpenMesh prints 6 significant digits)
};

// The mesh written by OpenMesh's writers in every format it has.
std::vector<Written> writeAllFormats(const TriangleMesh& mesh, const test::TempDir& dir) {
  PolyMesh om = toOpenMesh(mesh);
  std::vector<Written> out;
  auto write = [&](const std::string& name, OpenMesh::IO::Options options, bool welded, bool text) {
    const std::string path = dir.file(name);
    if (!OpenMesh::IO::write_mesh(om, path, options)) throw std::runtime_error("OpenMesh cannot write " + path);
    out.push_back({path, welded, text});
  };
  write("ascii.ply", OpenMesh::IO::Options::Default, false, true);
  write("binary.ply", OpenMesh::IO::Options::Binary, false, false);
  write("big_endian.ply", OpenMesh::IO::Options(OpenMesh::IO::Options::Binary | OpenMesh::IO::Options::MSB), false, false);
  write("ascii.stl", OpenMesh::IO::Options::Default, true, true);
  write("binary.stl", OpenMesh::IO::Options::Binary, true, false);
  write("mesh.om", OpenMesh::IO::Options::Default, false, false);
  write("mesh.off", OpenMesh::IO::Options::Default, false, true);
  write("mesh.obj", OpenMesh::IO::Options::Default, false, true);
  return out;
}

// A double rounded to float and back. Through a volatile: GCC 12.2's SLP vectorizer drops the
// rounding of x and y in `p = Vec3(float(p.x), float(p.y), float(p.z))` at -O2 (reproduced with a
// plain struct; -fno-tree-slp-vectorize restores it).
double toFloat(double x) {
  volatile float f = static_cast<float>(x);
  return f;
}

// Positions as floats: what OpenMesh stores (Glow reads decimal text as doubles).
std::vector<Vec3> asFloats(std::vector<Vec3> positions) {
  for (Vec3& p : positions) p = Vec3(toFloat(p.x), toFloat(p.y), toFloat(p.z));
  return positions;
}

void expectSameAsOpenMesh(const TriangleMesh& source, const test::TempDir& dir) {
  for (const Written& w : writeAllFormats(source, dir)) {
    SCOPED_TRACE(w.path);
    const TriangleMesh ours = loadMeshFile(w.path);
    const TriangleMesh theirs = readWithOpenMesh(w.path);
    ASSERT_EQ(ours.positions.size(), theirs.positions.size());
    ASSERT_EQ(ours.triangles.size(), theirs.triangles.size());
    const std::vector<Vec3> ourFloats = asFloats(ours.positions);
    if (!w.welded) {
      for (size_t i = 0; i < ours.positions.size(); ++i) ASSERT_EQ(ourFloats[i], theirs.positions[i]) << "vertex " << i;
      EXPECT_EQ(ours.triangles, theirs.triangles);
    }
    EXPECT_EQ(trianglesOf(ourFloats, ours.triangles), trianglesOf(theirs.positions, theirs.triangles));
    // And the surface is the one written: exactly in binary formats, to the printed digits in text.
    if (!w.text) {
      EXPECT_EQ(trianglesOf(ours.positions, ours.triangles), trianglesOf(source.positions, source.triangles));
    } else if (!w.welded) {
      for (size_t i = 0; i < ours.positions.size(); ++i)
        ASSERT_LT(glm::length(ours.positions[i] - source.positions[i]), 1e-5 * (1.0 + glm::length(source.positions[i])));
    }
  }
}

TEST(MeshReaders, ReadWhatOpenMeshReadsInEveryFormat) {
  test::TempDir dir;
  TriangleMesh box = chamferedBox();
  box.positions = asFloats(box.positions);  // what the files can hold
  expectSameAsOpenMesh(box, dir);
}

TEST(MeshReaders, ReadFandiskAsOpenMeshDoesInEveryFormat) {
  const std::string path = test::sharedMesh("fandisk.obj");
  GLOW_REQUIRE_SHARED_MESH(path);
  test::TempDir dir;
  TriangleMesh fandisk = loadMeshFile(path);
  fandisk.positions = asFloats(fandisk.positions);
  expectSameAsOpenMesh(fandisk, dir);
}

TEST(MeshReaders, OmWithCustomPropertiesAndOldVersionsReads) {
  test::TempDir dir;
  PolyMesh om = toOpenMesh(chamferedBox());
  OpenMesh::VPropHandleT<float> weight;
  om.add_property(weight, "weight");
  om.property(weight).set_persistent(true);
  for (auto v : om.vertices()) om.property(weight, v) = float(v.idx());
  om.request_vertex_normals();
  om.request_face_normals();
  om.update_normals();
  const std::string path = dir.file("props.om");
  OpenMesh::IO::Options options(OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::FaceNormal);
  ASSERT_TRUE(OpenMesh::IO::write_mesh(om, path, options));
  const TriangleMesh ours = loadMeshFile(path), theirs = readWithOpenMesh(path);
  EXPECT_EQ(ours.positions.size(), theirs.positions.size());
  EXPECT_EQ(ours.triangles, theirs.triangles);
}

TEST(MeshReaders, PlyWithExtraElementsAndPropertiesReads) {
  test::TempDir dir;
  const std::string path = dir.file("extra.ply");
  std::ofstream(path) << "ply\nformat ascii 1.0\ncomment made by hand\nobj_info x\n"
                         "element vertex 4\nproperty double x\nproperty float nx\nproperty float y\nproperty float z\n"
                         "property uchar red\nproperty list uchar float weights\n"
                         "element face 2\nproperty uchar flags\nproperty list uchar uint vertex_index\n"
                         "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n"
                         "0 9 0 0 255 2 0.5 0.5\n1 9 0 0 0 0\n1 9 1 0 0 1 2.5\n0 9 1 0 0 0\n"
                         "7 3 0 1 2\n7 3 0 2 3\n0 1\n";
  const TriangleMesh m = loadMeshFile(path);
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.positions[2], Vec3(1, 1, 0));
  EXPECT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.triangles[1], (std::array<uint32_t, 3>{0, 2, 3}));
}

// What loading `content` (written to a file named `name`) says: "" when it loads.
std::string loadError(const test::TempDir& dir, const std::string& name, const std::string& content) {
  const std::string path = dir.file(name);
  std::ofstream(path, std::ios::binary) << content;
  try {
    loadMeshFile(path);
    return "";
  } catch (const GlowError& e) {
    return e.what();
  }
}

TEST(MeshReaders, DamagedTextFilesNameTheLine) {
  test::TempDir dir;
  const std::string cube = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                           "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  for (const char* bad : {"inf", "-nan", "1e309", "1,5", "0x1p3", "nan"}) {
    const std::string e = loadError(dir, "c.ply", cube + "0 " + bad + " 0\n0 0 1\n0 1 0\n3 0 1 2\n");
    EXPECT_NE(e.find("c.ply:10: "), std::string::npos) << bad << ": " << e;
  }
  EXPECT_NE(loadError(dir, "c.ply", cube + "0 0 0\n0 0 1\n0 1 0\n3 0 1 7\n").find("c.ply:13: face 0: vertex index 7 is out of range"),
            std::string::npos);
  EXPECT_NE(loadError(dir, "n.ply", "ply\nformat ascii 1.0\nelement vertex -1\n").find("n.ply:3: element count \"-1\" is outside"),
            std::string::npos);
  EXPECT_NE(loadError(dir, "h.ply", "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nend_header\n")
                .find("the header's element counts need at least"),
            std::string::npos);
  EXPECT_NE(loadError(dir, "a.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\n").find("a.obj:3: number \"inf\" is not finite"), std::string::npos);
  EXPECT_NE(loadError(dir, "a.off", "OFF\n4294967295 4294967295 0\n").find("a.off:2: the header declares"), std::string::npos);
  EXPECT_NE(loadError(dir, "a.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nendloop\n")
                .find("a.stl:5: expected \"vertex\", got \"endloop\""),
            std::string::npos);
}

TEST(MeshReaders, DamagedBinaryFilesNameTheByte) {
  test::TempDir dir;
  std::string stl(84, '\0');
  stl[80] = 10;  // 10 triangles declared, none there
  EXPECT_NE(loadError(dir, "b.stl", stl).find("b.stl: byte 84: the header declares 10 triangles"), std::string::npos);
  std::string om = "OMPB";
  om.append(12, '\xff');
  EXPECT_NE(loadError(dir, "b.om", om).find("b.om: byte 16: the header declares 4294967295 vertices"), std::string::npos);
  EXPECT_NE(loadError(dir, "c.om", "OMPB").find("c.om: byte 4: the file ends inside the header"), std::string::npos);
}

// Every single-byte change and every truncation of valid files in each format: the reader
// either reads a mesh or throws GlowError (under ASan + UBSan, also without touching a byte it
// should not). The fuzzers (tests/fuzz) do this at scale; this is the always-on version.
TEST(MeshReaders, EveryFlippedByteAndTruncationIsReadOrRefused) {
  test::TempDir dir;
  TriangleMesh tet;
  tet.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  tet.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::mt19937 rng(7);
  size_t refused = 0, read = 0;
  for (const Written& w : writeAllFormats(tet, dir)) {
    const std::string bytes = readTextFile(w.path);
    const MeshFormat format = *meshFormatOf(w.path);
    for (size_t i = 0; i < bytes.size(); ++i) {
      for (int trial = 0; trial < 4; ++trial) {
        std::string damaged = bytes;
        damaged[i] = static_cast<char>(trial == 0 ? ~damaged[i] : int(rng() & 0xff));
        try {
          parseMesh(format, damaged, w.path);
          ++read;
        } catch (const GlowError&) {
          ++refused;
        }
      }
      try {
        parseMesh(format, std::string_view(bytes).substr(0, i), w.path);
        ++read;
      } catch (const GlowError&) {
        ++refused;
      }
    }
  }
  std::cout << "[ readers  ] damaged variants: " << read << " read, " << refused << " refused\n";
  EXPECT_GT(refused, 0u);
}

}  // namespace
}  // namespace glow
