#pragma once
// The preset's "discharge" section (scene-wide) and its per-mesh / per-strand overrides.
#include "core/json_reader.h"
#include "discharge/discharge_override.h"
#include "discharge/discharge_settings.h"

namespace glow {

// Reads every discharge key of `reader`; absent keys keep the value in `base`. The scene-wide
// section uses the defaults as base; an override uses the scene-wide settings as base, so the
// same code validates both. Calls reader.finish().
DischargeSettings readDischarge(ObjectReader& reader, const DischargeSettings& base);

// Every key, explicitly (saved presets are complete and round-trip exactly).
Json writeDischarge(const DischargeSettings& settings);

// A mesh's or strand's "discharge" object: validated on top of the scene's settings exactly like
// the scene-wide section (readDischarge), kept as the keys it sets. Calls reader.finish().
DischargeOverride readDischargeOverride(ObjectReader& reader, const DischargeSettings& scene);
// The keys the override sets, and only those.
Json writeDischargeOverride(const DischargeOverride& override);

}  // namespace glow
