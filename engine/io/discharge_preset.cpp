#include "io/discharge_preset.h"

namespace glow {

DischargeSettings readDischarge(ObjectReader& reader, const DischargeSettings& base) {
  DischargeSettings s = base;
  s.gas = reader.string("gas", base.gas);
  reader.finish();
  return s;
}

Json writeDischarge(const DischargeSettings& s) { return Json{{"gas", s.gas}}; }

}  // namespace glow
