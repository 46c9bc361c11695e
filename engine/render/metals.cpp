#include "render/metals.h"

#include <array>
#include <utility>

#include "core/error.h"

namespace glow {

namespace {

// Each channel samples the measured spectrum at one wavelength, R 650 nm, G 550 nm, B 450 nm
// (linear interpolation between the table's samples): the usual RGB reduction, and the one the
// Fe and Cr sources use, so the table is consistent. Normal-incidence reflectance
// ((n-1)^2 + k^2) / ((n+1)^2 + k^2) of each entry is in the comment, as a check against
// Hoffman's "Physics and Math of Shading" (SIGGRAPH 2015 course) F0 values.
//
// Ag, Al, Au, Cu: pbrt-v4's measured spectra (src/pbrt/util/spectrum.cpp, Ag_eta/Ag_k, ...).
// Fe, Cr: refractiveindex.info at 650/550/450 nm as tabulated in Chaos Group's "Understanding
//         metalness" article (pbrt-v4 ships no iron or chromium spectra).
// Ti:     the Lorentz-Drude fit of Rakic et al. 1998 (Appl. Opt. 37(22), 5271), wp = 7.29 eV,
//         f0 = 0.148, Gamma0 = 0.082 and four oscillators, evaluated at the three wavelengths
//         (the fit is stated for 470 nm - 20 um; 450 nm is a slight extrapolation).
const std::array<std::pair<const char*, MetalIor>, 7> kMetals = {{
    // F0 ~ (0.912, 0.921, 0.924)
    {"aluminium", {{1.4748, 0.9586, 0.6180}, {7.7941, 6.6870, 5.4694}}},
    // F0 ~ (0.941, 0.634, 0.553)
    {"copper", {{0.2166, 0.9582, 1.1658}, {3.6377, 2.5771, 2.3939}}},
    // F0 ~ (0.940, 0.847, 0.386)
    {"gold", {{0.1678, 0.3504, 1.5085}, {3.1378, 2.7141, 1.8788}}},
    // F0 ~ (0.970, 0.960, 0.918)
    {"silver", {{0.1394, 0.1248, 0.1517}, {4.1288, 3.3396, 2.4704}}},
    // F0 ~ (0.531, 0.512, 0.496)
    {"iron", {{2.9114, 2.9497, 2.5845}, {3.0893, 2.9318, 2.7670}}},
    // F0 ~ (0.556, 0.555, 0.555)
    {"chromium", {{3.1071, 3.1812, 2.3230}, {3.3314, 3.3291, 3.1350}}},
    // F0 ~ (0.577, 0.574, 0.591)
    {"titanium", {{2.0945, 1.7897, 1.3343}, {3.1986, 3.0017, 2.7597}}},
}};

}  // namespace

std::optional<MetalIor> findMetal(const std::string& name) {
  for (const auto& [n, ior] : kMetals)
    if (name == n) return ior;
  return std::nullopt;
}

MetalIor metalIor(const ConductorMaterial& material) {
  if (material.metal == "custom") return MetalIor{material.eta, material.k};
  if (auto ior = findMetal(material.metal)) return *ior;
  std::string allowed;
  for (const std::string& n : metalNames()) allowed += (allowed.empty() ? "" : ", ") + n;
  throw GlowError("conductor material: unknown metal \"" + material.metal + "\" (allowed: " + allowed + ")");
}

}  // namespace glow
