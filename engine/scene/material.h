#pragma once
// Surface materials as the preset describes them (plain parameters; the renderer turns each kind
// into a BSDF). One struct per kind, one std::variant for the concept (lajolla's layout).
#include <string>
#include <variant>
#include <vector>

#include "core/field_visitors.h"
#include "core/math.h"

namespace glow {

// Lambertian reflector.
struct DiffuseMaterial {
  static constexpr const char* kName = "diffuse";
  Vec3 albedo{0.8};
  template <class V> void visitFields(V&& v) { v("albedo", albedo, Range{0.0, 1.0}, "linear RGB reflectance"); }
  bool operator==(const DiffuseMaterial&) const = default;
};

// Rough conductor with a GGX microfacet distribution. `metal` names a measured complex index of
// refraction (see the renderer's metal table); "custom" uses eta and k as given (per RGB channel).
struct ConductorMaterial {
  std::string metal = "aluminium";
  Vec3 eta{1.5};
  Vec3 k{7.0};
  double roughness = 0.2;  // GGX alpha = roughness^2 (Disney/Blender convention)
  static constexpr const char* kName = "conductor";
  template <class V> void visitFields(V&& v) {
    v("metal", metal, "measured metal: aluminium, copper, gold, silver, iron, chromium, titanium, or custom");
    v("eta", eta, Range{0.0, 100.0}, "RGB real part of the IOR (metal = custom only)");
    v("k", k, Range{0.0, 100.0}, "RGB extinction coefficient (metal = custom only)");
    v("roughness", roughness, Range{0.0, 1.0}, "GGX alpha = roughness^2");
  }
  bool operator==(const ConductorMaterial&) const = default;
};

// Smooth (roughness 0) or rough dielectric, e.g. the glass tube around a neon column.
struct DielectricMaterial {
  double ior = 1.5;
  double roughness = 0.0;
  Vec3 tint{1.0};  // transmission colour
  static constexpr const char* kName = "dielectric";
  template <class V> void visitFields(V&& v) {
    v("ior", ior, Range{1.0, 4.0}, "index of refraction");
    v("roughness", roughness, Range{0.0, 1.0}, "GGX alpha = roughness^2; 0 is smooth glass");
    v("tint", tint, Range{0.0, 1.0}, "linear RGB transmission colour");
  }
  bool operator==(const DielectricMaterial&) const = default;
};

// Measured metals the renderer knows by name; "custom" uses eta and k as given.
inline const std::vector<std::string>& metalNames() {
  static const std::vector<std::string> names = {"aluminium", "copper", "gold", "silver",
                                                 "iron", "chromium", "titanium", "custom"};
  return names;
}

using Material = std::variant<DiffuseMaterial, ConductorMaterial, DielectricMaterial>;

}  // namespace glow
