// docs/preset.md must carry the reference generated from the code, so the docs stay true.
#include "io/preset_reference.h"

#include <gtest/gtest.h>

#include "io/atomic_file.h"

namespace glow {
namespace {

TEST(PresetReference, DocsContainTheGeneratedReferenceVerbatim) {
  const std::string doc = readTextFile(std::string(GLOW_RESOURCE_DIR) + "/../docs/preset.md");
  const std::string generated = presetReferenceMarkdown();
  EXPECT_NE(doc.find(generated), std::string::npos)
      << "docs/preset.md is out of date: regenerate its reference with `glow preset-reference`";
}

TEST(PresetReference, EveryKeyTheDefaultPresetUsesIsDocumented) {
  const std::string generated = presetReferenceMarkdown();
  for (const char* key : {"fov_deg", "exposure_ev", "threshold", "control_jitter", "end_jitter", "chamfer",
                          "teeth", "roughness", "ior", "max_depth", "rotation_deg"})
    EXPECT_NE(generated.find(std::string("`") + key + "`"), std::string::npos) << key;
}

}  // namespace
}  // namespace glow
