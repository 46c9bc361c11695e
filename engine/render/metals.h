#pragma once
// Complex indices of refraction eta + i k of the metals the preset names (scene/material.h
// metalNames()), reduced from measured spectra to linear-sRGB triples.
#include <optional>
#include <string>

#include "render/rgb.h"
#include "scene/material.h"

namespace glow {

struct MetalIor {
  Rgb eta{1.0};
  Rgb k{0.0};
};

// The tabulated metal, or empty for an unknown name (and for "custom", which has no table).
std::optional<MetalIor> findMetal(const std::string& name);

// The material's index: its metal's table entry, or eta and k as given for "custom".
// Throws GlowError naming the allowed metals for an unknown name.
MetalIor metalIor(const ConductorMaterial& material);

}  // namespace glow
