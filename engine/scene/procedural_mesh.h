#pragma once
// Meshes the project generates itself, so the default scene needs nothing but the repository.
// Each kind is plain parameters plus `visitFields`, which names every parameter and its allowed
// range once; the preset reader, writer and the editor's panels all walk that one list.
#include <cstdint>
#include <string>
#include <variant>

#include "core/field_range.h"
#include "core/math.h"
#include "scene/triangle_mesh.h"

namespace glow {

// Axis-aligned cube of edge `size` centred at the origin; each face split into
// (subdivisions + 1)^2 quads so that faces have interior vertices.
struct CubeMesh {
  static constexpr const char* kName = "cube";
  double size = 1.0;
  int64_t subdivisions = 0;
  template <class V> void visitFields(V&& v) {
    v("size", size, Range{1e-6, 1e6},
      "world units: edge length");
    v("subdivisions", subdivisions, Range{0, 512},
      "each face is split into (n+1)^2 quads");
  }
  bool operator==(const CubeMesh&) const = default;
};

// Box with 45-degree chamfers of width `chamfer` along all twelve edges.
struct ChamferedBoxMesh {
  static constexpr const char* kName = "chamfered_box";
  Vec3 size{1.0, 1.0, 1.0};
  double chamfer = 0.1;
  template <class V> void visitFields(V&& v) {
    v("size", size, Range{1e-6, 1e6},
      "world units: side lengths x, y, z");
    v("chamfer", chamfer, Range{0.0, 1e6},
      "world units: width of the 45-degree chamfer on every edge, in (0, half the smallest side)");
  }
  bool operator==(const ChamferedBoxMesh&) const = default;
};

// Spur gear: trapezoidal teeth between root and outer radius, a round bore, extruded along y.
struct GearMesh {
  static constexpr const char* kName = "gear";
  int64_t teeth = 12;
  double outer_radius = 1.0;
  double root_radius = 0.8;
  double bore_radius = 0.3;
  double thickness = 0.3;
  template <class V> void visitFields(V&& v) {
    v("teeth", teeth, Range{3, 1024},
      "number of teeth");
    v("outer_radius", outer_radius, Range{1e-6, 1e6},
      "world units: tip radius");
    v("root_radius", root_radius, Range{1e-6, 1e6},
      "world units: radius between teeth, below outer_radius");
    v("bore_radius", bore_radius, Range{0.0, 1e6},
      "world units: radius of the axle hole (0: none), below 0.95 root_radius");
    v("thickness", thickness, Range{1e-6, 1e6},
      "world units: extrusion along y");
  }
  bool operator==(const GearMesh&) const = default;
};

// Star polygon with `points` tips, extruded along y.
struct StarPrismMesh {
  static constexpr const char* kName = "star_prism";
  int64_t points = 5;
  double outer_radius = 1.0;
  double inner_radius = 0.45;
  double height = 0.4;
  template <class V> void visitFields(V&& v) {
    v("points", points, Range{3, 1024},
      "number of tips");
    v("outer_radius", outer_radius, Range{1e-6, 1e6},
      "world units: tip radius");
    v("inner_radius", inner_radius, Range{1e-6, 1e6},
      "world units: radius of the notches, below outer_radius");
    v("height", height, Range{1e-6, 1e6},
      "world units: extrusion along y");
  }
  bool operator==(const StarPrismMesh&) const = default;
};

// Flat rectangle in the xz plane facing +y (a floor), split into a grid of quads.
struct PlaneMesh {
  static constexpr const char* kName = "plane";
  Vec2 size{10.0, 10.0};
  int64_t subdivisions = 0;
  template <class V> void visitFields(V&& v) {
    v("size", size, Range{1e-6, 1e6},
      "world units: extent along x and z (centred, facing +y)");
    v("subdivisions", subdivisions, Range{0, 4096},
      "grid of (n+1)^2 quads");
  }
  bool operator==(const PlaneMesh&) const = default;
};

// Closed thick-walled tube along x (a glass envelope around a neon column): inner and outer
// cylinder walls joined by annular end caps.
struct TubeMesh {
  static constexpr const char* kName = "tube";
  double length = 2.0;
  double outer_radius = 0.1;
  double inner_radius = 0.09;
  int64_t segments = 48;
  template <class V> void visitFields(V&& v) {
    v("length", length, Range{1e-6, 1e6},
      "world units: along x, centred");
    v("outer_radius", outer_radius, Range{1e-6, 1e6},
      "world units");
    v("inner_radius", inner_radius, Range{1e-6, 1e6},
      "world units, below outer_radius (wall thickness = difference)");
    v("segments", segments, Range{3, 4096},
      "facets around the circumference");
  }
  bool operator==(const TubeMesh&) const = default;
};

// Icosphere: a smooth object with no sharp feature.
struct SphereMesh {
  static constexpr const char* kName = "sphere";
  double radius = 0.5;
  int64_t subdivisions = 3;
  template <class V> void visitFields(V&& v) {
    v("radius", radius, Range{1e-6, 1e6},
      "world units");
    v("subdivisions", subdivisions, Range{0, 8},
      "icosahedron subdivision levels (20 * 4^n faces)");
  }
  bool operator==(const SphereMesh&) const = default;
};

using ProceduralMesh = std::variant<CubeMesh, ChamferedBoxMesh, GearMesh, StarPrismMesh, PlaneMesh,
                                    TubeMesh, SphereMesh>;

// Throws GlowError when parameters contradict each other (e.g. root_radius >= outer_radius).
TriangleMesh buildProceduralMesh(const ProceduralMesh& kind);

}  // namespace glow
