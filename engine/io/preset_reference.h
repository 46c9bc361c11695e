#pragma once
// The preset reference (docs/preset.md) generated from the settings' own field lists, so the
// documentation cannot drift from what the reader accepts. `glow preset-reference` prints it and
// a test checks that docs/preset.md contains it verbatim.
#include <string>

namespace glow {

std::string presetReferenceMarkdown();

}  // namespace glow
