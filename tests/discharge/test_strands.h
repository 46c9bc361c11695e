#pragma once
// Strands more than one solver test measures on.
#include "discharge/coefficients.h"

namespace glow::test {

// A tip field (l = L / 4) with field-dependent ionisation, attachment, recombination and diffusion.
inline StrandCoefficients tipField() {
  StrandCoefficients c;
  c.length = 0.05;
  c.falloffLength = 0.0125;
  c.alpha0 = 600.0;  // about 12 e-folds near the tip, falling off with the field
  c.kappa = 0.8;
  c.eta = 40.0;
  c.beta = 1e-13;
  c.ionDensity = 2e15;  // beta P / v0 = 2 / m
  c.driftSpeed = 1e2;
  c.diffusion = 0.1;
  c.rootCurrent = 1e3;
  c.rootWidth = 2e-4;
  c.saturation = 20.0;
  c.intensityScale = 1e-6;
  return c;
}

}  // namespace glow::test
