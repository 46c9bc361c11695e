#pragma once
// Discharge coefficients and solver choices of MODEL.md sections 2-3.
// PLACEHOLDER: the discharge module replaces this struct with the full set of coefficients.
#include <string>

namespace glow {

struct DischargeSettings {
  std::string gas = "neon";
};

}  // namespace glow
