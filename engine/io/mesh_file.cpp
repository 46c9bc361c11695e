#include "io/mesh_file.h"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include "core/error.h"
#include "io/atomic_file.h"

namespace glow {

namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Reports problems as "file:line: what" (the brief: errors say what and where).
struct LineContext {
  const std::string& file;
  size_t line = 0;
  [[noreturn]] void fail(const std::string& what) const {
    throw GlowError(file + ":" + std::to_string(line) + ": " + what);
  }
};

double parseCoordinate(const std::string& token, const LineContext& at) {
  double x = 0.0;
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, x);
  if (ec != std::errc() || ptr != end) at.fail("expected a number, got \"" + token + "\"");
  if (!std::isfinite(x)) at.fail("coordinate \"" + token + "\" is not finite");
  return x;
}

// Fans polygon `corners` into triangles; a polygon of fewer than 3 corners is an error.
void addPolygon(TriangleMesh& mesh, const std::vector<uint32_t>& corners, const LineContext& at) {
  if (corners.size() < 3) at.fail("a face needs at least 3 vertices, this one has " + std::to_string(corners.size()));
  for (size_t i = 1; i + 1 < corners.size(); ++i) mesh.triangles.push_back({corners[0], corners[i], corners[i + 1]});
}

// Resolves OBJ face indices: 1-based, negative counts back from the last vertex read so far.
uint32_t objIndex(const std::string& token, size_t vertexCount, const LineContext& at) {
  const std::string first = token.substr(0, token.find('/'));
  long long idx = 0;
  auto [ptr, ec] = std::from_chars(first.data(), first.data() + first.size(), idx);
  if (ec != std::errc() || ptr != first.data() + first.size() || idx == 0)
    at.fail("bad vertex index \"" + token + "\"");
  const long long resolved = idx > 0 ? idx - 1 : static_cast<long long>(vertexCount) + idx;
  if (resolved < 0 || resolved >= static_cast<long long>(vertexCount))
    at.fail("vertex index " + std::to_string(idx) + " is out of range (" + std::to_string(vertexCount) +
            " vertices defined so far)");
  return static_cast<uint32_t>(resolved);
}

TriangleMesh readObj(const std::string& path, std::istream& in) {
  TriangleMesh mesh;
  LineContext at{path};
  std::string text;
  while (std::getline(in, text)) {
    ++at.line;
    std::istringstream ls(text);
    std::string tag;
    if (!(ls >> tag) || tag[0] == '#') continue;
    if (tag == "v") {
      std::string a, b, c;
      if (!(ls >> a >> b >> c)) at.fail("a vertex needs 3 coordinates");
      mesh.positions.emplace_back(parseCoordinate(a, at), parseCoordinate(b, at), parseCoordinate(c, at));
    } else if (tag == "f") {
      std::vector<uint32_t> corners;
      std::string token;
      while (ls >> token) corners.push_back(objIndex(token, mesh.positions.size(), at));
      addPolygon(mesh, corners, at);
    }
    // vn, vt, g, o, s, usemtl, mtllib, l, p: not geometry the engine uses.
  }
  return mesh;
}

TriangleMesh readOff(const std::string& path, std::istream& in) {
  TriangleMesh mesh;
  LineContext at{path};
  std::string text;
  // Tokens with the line they came from, skipping comments.
  std::vector<std::pair<std::string, size_t>> tokens;
  while (std::getline(in, text)) {
    ++at.line;
    text = text.substr(0, text.find('#'));
    std::istringstream ls(text);
    std::string t;
    while (ls >> t) tokens.emplace_back(t, at.line);
  }
  size_t next = 0;
  auto token = [&]() -> const std::string& {
    if (next >= tokens.size()) at.fail("unexpected end of file");
    at.line = tokens[next].second;
    return tokens[next++].first;
  };
  auto count = [&]() {
    const std::string& t = token();
    size_t n = 0;
    auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), n);
    if (ec != std::errc() || ptr != t.data() + t.size()) at.fail("expected a count, got \"" + t + "\"");
    return n;
  };
  if (token() != "OFF") at.fail("an OFF file must start with \"OFF\"");
  const size_t nv = count(), nf = count();
  count();  // edge count, unused
  for (size_t i = 0; i < nv; ++i) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) p[k] = parseCoordinate(token(), at);
    mesh.positions.push_back(p);
  }
  for (size_t f = 0; f < nf; ++f) {
    const size_t n = count();
    std::vector<uint32_t> corners;
    for (size_t k = 0; k < n; ++k) {
      const size_t idx = count();
      if (idx >= nv) at.fail("vertex index " + std::to_string(idx) + " is out of range (" + std::to_string(nv) + " vertices)");
      corners.push_back(static_cast<uint32_t>(idx));
    }
    addPolygon(mesh, corners, at);
  }
  return mesh;
}

TriangleMesh readWithOpenMesh(const std::string& path) {
  using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<>;
  PolyMesh om;
  OpenMesh::IO::Options options;
  if (!OpenMesh::IO::read_mesh(om, path, options)) throw GlowError(path + ": OpenMesh could not read this file");
  TriangleMesh mesh;
  for (auto v : om.vertices()) {
    const auto p = om.point(v);
    const Vec3 q(p[0], p[1], p[2]);
    if (!isFinite(q)) throw GlowError(path + ": vertex " + std::to_string(v.idx()) + " has a non-finite coordinate");
    mesh.positions.push_back(q);
  }
  for (auto f : om.faces()) {
    std::vector<uint32_t> corners;
    for (auto v : om.fv_range(f)) corners.push_back(static_cast<uint32_t>(v.idx()));
    for (size_t i = 1; i + 1 < corners.size(); ++i) mesh.triangles.push_back({corners[0], corners[i], corners[i + 1]});
  }
  mesh.warnings.push_back(path + ": read through OpenMesh, which drops non-manifold faces; use OBJ or OFF to keep them");
  return mesh;
}

}  // namespace

TriangleMesh loadMeshFile(const std::string& path) {
  if (!std::filesystem::exists(path)) throw GlowError(path + ": mesh file not found");
  const std::string ext = lowerExtension(path);
  TriangleMesh mesh;
  if (ext == ".obj" || ext == ".off") {
    std::ifstream in(path);
    if (!in) throw GlowError(path + ": cannot open mesh file");
    mesh = ext == ".obj" ? readObj(path, in) : readOff(path, in);
  } else if (ext == ".ply" || ext == ".stl" || ext == ".om") {
    mesh = readWithOpenMesh(path);
  } else {
    throw GlowError(path + ": unsupported mesh format \"" + ext + "\" (allowed: .obj .off .ply .stl .om)");
  }
  if (mesh.triangles.empty()) mesh.warnings.push_back(path + ": the mesh has no faces");
  return mesh;
}

void writeColouredPly(const std::string& path, const TriangleMesh& mesh, const std::vector<Vec3>& colours,
                      const std::string& scalarName, const std::vector<double>& scalars) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out.precision(9);
    out << "ply\nformat ascii 1.0\ncomment written by glow\n";
    out << "element vertex " << mesh.positions.size() << "\n";
    out << "property float x\nproperty float y\nproperty float z\n";
    out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    out << "property float " << scalarName << "\n";
    out << "element face " << mesh.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
    auto byte = [](double c) { return static_cast<int>(std::lround(255.0 * std::clamp(c, 0.0, 1.0))); };
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
      const Vec3& p = mesh.positions[i];
      out << p.x << ' ' << p.y << ' ' << p.z << ' ' << byte(colours[i].x) << ' ' << byte(colours[i].y) << ' '
          << byte(colours[i].z) << ' ' << scalars[i] << '\n';
    }
    for (const auto& t : mesh.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  });
}

}  // namespace glow
