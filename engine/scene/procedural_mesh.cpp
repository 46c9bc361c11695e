#include "scene/procedural_mesh.h"

#include <algorithm>
#include <map>

#include "core/error.h"

namespace glow {

namespace {

// Collects vertices and triangles; every face is oriented so its normal agrees with an outward
// hint, which keeps each generator free of winding bookkeeping.
struct MeshBuilder {
  TriangleMesh mesh;

  uint32_t vertex(const Vec3& p) {
    mesh.positions.push_back(p);
    return static_cast<uint32_t>(mesh.positions.size() - 1);
  }
  void triangle(uint32_t a, uint32_t b, uint32_t c, const Vec3& outward) {
    const Vec3& pa = mesh.positions[a];
    const Vec3 n = glm::cross(mesh.positions[b] - pa, mesh.positions[c] - pa);
    if (glm::dot(n, outward) < 0.0) std::swap(b, c);
    mesh.triangles.push_back({a, b, c});
  }
  // a-b-c-d in order around the quad.
  void quad(uint32_t a, uint32_t b, uint32_t c, uint32_t d, const Vec3& outward) {
    triangle(a, b, c, outward);
    triangle(a, c, d, outward);
  }
};

void require(bool ok, const char* kind, const std::string& what) {
  if (!ok) throw GlowError(std::string("procedural mesh \"") + kind + "\": " + what);
}

TriangleMesh build(const CubeMesh& c) {
  // Vertices live on an integer lattice so faces that share an edge share its vertices exactly.
  const int n = static_cast<int>(c.subdivisions) + 1;
  MeshBuilder b;
  std::map<std::array<int, 3>, uint32_t> lattice;
  auto at = [&](std::array<int, 3> ijk) {
    auto it = lattice.find(ijk);
    if (it != lattice.end()) return it->second;
    Vec3 p;
    for (int i = 0; i < 3; ++i) p[i] = c.size * (static_cast<double>(ijk[i]) / n - 0.5);
    return lattice[ijk] = b.vertex(p);
  };
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      Vec3 outward(0.0);
      outward[axis] = side ? 1.0 : -1.0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          auto corner = [&](int di, int dj) {
            std::array<int, 3> ijk{};
            ijk[axis] = side ? n : 0;
            ijk[u] = i + di;
            ijk[v] = j + dj;
            return at(ijk);
          };
          b.quad(corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1), outward);
        }
    }
  }
  return b.mesh;
}

TriangleMesh build(const ChamferedBoxMesh& box) {
  const Vec3 h = box.size * 0.5;
  const double c = box.chamfer;
  require(c > 0.0 && c < std::min({h.x, h.y, h.z}), "chamfered_box",
          "chamfer must be in (0, half the smallest side)");
  MeshBuilder b;
  // Each box corner (sx, sy, sz) is cut into three vertices, one on each adjacent main face:
  // corner[s][axis] lies on the face normal to `axis`.
  std::map<std::array<int, 4>, uint32_t> corner;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1})
        for (int axis = 0; axis < 3; ++axis) {
          Vec3 p(sx * (h.x - c), sy * (h.y - c), sz * (h.z - c));
          p[axis] = Vec3(sx, sy, sz)[axis] * h[axis];
          corner[{sx, sy, sz, axis}] = b.vertex(p);
        }
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    auto key = [&](int sa, int su, int sv, int onFace) {
      std::array<int, 4> k{};
      k[axis] = sa;
      k[u] = su;
      k[v] = sv;
      k[3] = onFace;
      return corner.at(k);
    };
    for (int sa : {-1, 1}) {
      Vec3 out(0.0);
      out[axis] = sa;
      // Main face normal to `axis`.
      b.quad(key(sa, -1, -1, axis), key(sa, 1, -1, axis), key(sa, 1, 1, axis), key(sa, -1, 1, axis), out);
      // Chamfer strip along the edge parallel to v, between the faces normal to axis and u.
      for (int su : {-1, 1}) {
        Vec3 edgeOut = out;
        edgeOut[u] = su;
        b.quad(key(sa, su, -1, axis), key(sa, su, -1, u), key(sa, su, 1, u), key(sa, su, 1, axis), edgeOut);
      }
    }
  }
  // Corner triangles.
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1})
        b.triangle(corner[{sx, sy, sz, 0}], corner[{sx, sy, sz, 1}], corner[{sx, sy, sz, 2}], Vec3(sx, sy, sz));
  return b.mesh;
}

// Extrudes a closed profile in the xz plane (star-shaped about the origin) along y between
// -height/2 and height/2. With innerRadius > 0 the caps are annuli around a round bore.
TriangleMesh extrudeProfile(const std::vector<Vec2>& profile, double height, double innerRadius) {
  MeshBuilder b;
  const size_t n = profile.size();
  const double y[2] = {-0.5 * height, 0.5 * height};
  std::vector<uint32_t> outer[2], inner[2];
  for (int k = 0; k < 2; ++k)
    for (const Vec2& q : profile) {
      outer[k].push_back(b.vertex(Vec3(q.x, y[k], q.y)));
      if (innerRadius > 0.0) {
        const Vec2 d = glm::normalize(q) * innerRadius;
        inner[k].push_back(b.vertex(Vec3(d.x, y[k], d.y)));
      }
    }
  for (int k = 0; k < 2; ++k) {
    const Vec3 capOut(0.0, k ? 1.0 : -1.0, 0.0);
    const uint32_t centre = innerRadius > 0.0 ? 0 : b.vertex(Vec3(0.0, y[k], 0.0));
    for (size_t i = 0; i < n; ++i) {
      const size_t j = (i + 1) % n;
      if (innerRadius > 0.0)
        b.quad(outer[k][i], outer[k][j], inner[k][j], inner[k][i], capOut);
      else
        b.triangle(centre, outer[k][i], outer[k][j], capOut);
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    const Vec2 mid = 0.5 * (profile[i] + profile[j]);
    const Vec3 radial(mid.x, 0.0, mid.y);
    b.quad(outer[0][i], outer[0][j], outer[1][j], outer[1][i], radial);
    if (innerRadius > 0.0) b.quad(inner[0][i], inner[0][j], inner[1][j], inner[1][i], -radial);
  }
  return b.mesh;
}

Vec2 polar(double r, double theta) { return Vec2(r * std::cos(theta), r * std::sin(theta)); }

TriangleMesh build(const GearMesh& g) {
  require(g.root_radius < g.outer_radius, "gear", "root_radius must be smaller than outer_radius");
  require(g.bore_radius < 0.95 * g.root_radius, "gear", "bore_radius must be below 0.95 * root_radius");
  // Per tooth: rising flank over 30% of the pitch, flat tip over 20%, falling flank, root land.
  const double pitch = 2.0 * kPi / static_cast<double>(g.teeth);
  std::vector<Vec2> profile;
  for (int64_t t = 0; t < g.teeth; ++t) {
    const double a = t * pitch;
    profile.push_back(polar(g.root_radius, a));
    profile.push_back(polar(g.outer_radius, a + 0.3 * pitch));
    profile.push_back(polar(g.outer_radius, a + 0.5 * pitch));
    profile.push_back(polar(g.root_radius, a + 0.8 * pitch));
  }
  return extrudeProfile(profile, g.thickness, g.bore_radius);
}

TriangleMesh build(const StarPrismMesh& s) {
  require(s.inner_radius < s.outer_radius, "star_prism", "inner_radius must be smaller than outer_radius");
  std::vector<Vec2> profile;
  const double step = kPi / static_cast<double>(s.points);
  for (int64_t i = 0; i < 2 * s.points; ++i)
    profile.push_back(polar(i % 2 ? s.inner_radius : s.outer_radius, kPi / 2 + i * step));
  return extrudeProfile(profile, s.height, 0.0);
}

TriangleMesh build(const PlaneMesh& p) {
  MeshBuilder b;
  const int n = static_cast<int>(p.subdivisions) + 1;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      b.vertex(Vec3(p.size.x * (double(i) / n - 0.5), 0.0, p.size.y * (double(j) / n - 0.5)));
  auto at = [&](int i, int j) { return static_cast<uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) b.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), Vec3(0, 1, 0));
  return b.mesh;
}

TriangleMesh build(const TubeMesh& t) {
  require(t.inner_radius < t.outer_radius, "tube", "inner_radius must be smaller than outer_radius");
  MeshBuilder b;
  const size_t n = static_cast<size_t>(t.segments);
  std::vector<uint32_t> ring[2][2];  // [end][inner?]
  for (int end = 0; end < 2; ++end)
    for (int in = 0; in < 2; ++in)
      for (size_t i = 0; i < n; ++i) {
        const Vec2 q = polar(in ? t.inner_radius : t.outer_radius, 2.0 * kPi * i / n);
        ring[end][in].push_back(b.vertex(Vec3((end - 0.5) * t.length, q.x, q.y)));
      }
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    const Vec2 m = polar(1.0, 2.0 * kPi * (i + 0.5) / n);
    const Vec3 radial(0.0, m.x, m.y);
    b.quad(ring[0][0][i], ring[0][0][j], ring[1][0][j], ring[1][0][i], radial);
    b.quad(ring[0][1][i], ring[0][1][j], ring[1][1][j], ring[1][1][i], -radial);
    for (int end = 0; end < 2; ++end)
      b.quad(ring[end][0][i], ring[end][0][j], ring[end][1][j], ring[end][1][i], Vec3(end ? 1 : -1, 0, 0));
  }
  return b.mesh;
}

TriangleMesh build(const SphereMesh& s) {
  // Icosahedron, each level splitting every triangle in four; midpoints shared through an edge map.
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  MeshBuilder b;
  const Vec3 ico[12] = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                        {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  for (const Vec3& p : ico) b.vertex(glm::normalize(p));
  std::vector<std::array<uint32_t, 3>> faces = {
      {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int64_t level = 0; level < s.subdivisions; ++level) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoint;
    auto mid = [&](uint32_t a, uint32_t c) {
      const auto key = std::minmax(a, c);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      const Vec3 p = glm::normalize(b.mesh.positions[a] + b.mesh.positions[c]);
      return midpoint[key] = b.vertex(p);
    };
    std::vector<std::array<uint32_t, 3>> next;
    for (const auto& f : faces) {
      const uint32_t ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    faces = std::move(next);
  }
  for (const auto& f : faces) {
    const Vec3 centre = b.mesh.positions[f[0]] + b.mesh.positions[f[1]] + b.mesh.positions[f[2]];
    b.triangle(f[0], f[1], f[2], centre);
  }
  for (Vec3& p : b.mesh.positions) p *= s.radius;
  return b.mesh;
}

}  // namespace

TriangleMesh buildProceduralMesh(const ProceduralMesh& kind) {
  return std::visit([](const auto& k) { return build(k); }, kind);
}

}  // namespace glow
