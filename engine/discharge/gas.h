#pragma once
// Gas presets (MODEL.md section 2, "Gases"): Townsend's A and B, attachment, and the visible
// emission lines whose colour the glow takes. The numbers live in resources/gases.json, which
// cites the source of each one; this file only reads and checks them.
#include <string>
#include <vector>

#include "core/math.h"
#include "discharge/colour.h"

namespace glow {

struct Gas {
  std::string name;
  // Townsend's first coefficient, alpha / p = A exp(-B p / F), in SI: A [1/(m Pa)], B [V/(m Pa)].
  // The data file holds them in the units of the gas discharge texts, 1/(cm Torr) and
  // V/(cm Torr), converted on load.
  double townsendA = 0.0;
  double townsendB = 0.0;
  double attachment = 0.0;  // eta / p [1/(m Pa)]; zero for the noble gases
  std::vector<EmissionLine> lines;
  Vec3 colour{0.0};  // linear sRGB, max component 1, computed from `lines` (colour.h)
};

class GasLibrary {
 public:
  // Reads a gases.json file. Strict: unknown keys, missing values, non-positive wavelengths
  // and so on are GlowErrors naming the file and the JSON path.
  static GasLibrary load(const std::string& path);
  // The same from text; `sourceName` starts every error message.
  static GasLibrary parse(const std::string& text, const std::string& sourceName);
  // resources/gases.json as it was when this build was made (compiled in), parsed once.
  static const GasLibrary& builtin();

  // Throws a GlowError listing the known names when `name` is not one of them.
  const Gas& find(const std::string& name) const;
  const Gas* tryFind(const std::string& name) const;
  const std::vector<Gas>& gases() const { return gases_; }

 private:
  std::vector<Gas> gases_;
};

}  // namespace glow
