#pragma once
// The preset's JSON Schema (draft 2020-12), generated from the same visitFields lists as the
// reader, the writer and the reference (`glow preset-schema`; docs/preset.md "JSON Schema"). Text
// editors use it for completion and checking; a preset may name it with a "$schema" key. The
// reader stays the authority: a few rules it checks are beyond the schema (position != target,
// a non-zero scale, strictly increasing profile knots).
#include "core/json_reader.h"

namespace glow {

inline constexpr const char* kPresetSchemaId = "https://glow.invalid/schemas/glow-preset-1.schema.json";

Json presetJsonSchema();

}  // namespace glow
