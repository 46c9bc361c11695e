#include "render/colour_config.h"

#include <OpenColorIO/OpenColorIO.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <sstream>

#include "core/error.h"

namespace OCIO = OCIO_NAMESPACE;

namespace glow {

namespace {

// Reference space ACES2065-1 as in OCIO's own studio configs; every transform is one of OCIO's
// built-ins, so the config needs no LUT files. Rec.709 <-> AP1 and AP1 -> AP0 are the ACES
// utility matrices (Bradford-adapted D65 <-> D60).
constexpr const char* kBuiltinConfig = R"yaml(ocio_profile_version: 2.1
name: glow-builtin
description: Glow's built-in config (render/colour_config.h), used when $OCIO is not set.
search_path: ""
roles:
  scene_linear: Linear Rec.709 (sRGB)
  default: Linear Rec.709 (sRGB)
  data: Raw
  reference: ACES2065-1
  aces_interchange: ACES2065-1
  cie_xyz_d65_interchange: CIE-XYZ-D65
  color_picking: sRGB
  texture_paint: sRGB
  matte_paint: sRGB
  color_timing: Linear Rec.709 (sRGB)
  compositing_linear: Linear Rec.709 (sRGB)
  rendering: Linear Rec.709 (sRGB)
file_rules:
  - !<Rule> {name: Default, colorspace: default}
displays:
  sRGB:
    - !<View> {name: ACES 1.0 - SDR Video, view_transform: ACES 1.0 - SDR Video, display_colorspace: sRGB - Display}
    - !<View> {name: Standard, view_transform: Un-tone-mapped, display_colorspace: sRGB - Display}
    - !<View> {name: Raw, colorspace: Raw}
active_displays: [sRGB]
active_views: [ACES 1.0 - SDR Video, Standard, Raw]
view_transforms:
  - !<ViewTransform>
    name: ACES 1.0 - SDR Video
    description: the ACES 1.0 RRT and SDR video ODT (filmic), to CIE XYZ D65
    from_scene_reference: !<BuiltinTransform> {style: "ACES-OUTPUT - ACES2065-1_to_CIE-XYZ-D65 - SDR-VIDEO_1.0"}
  - !<ViewTransform>
    name: Un-tone-mapped
    description: no tone curve, the scene's values clipped by the display encoding
    from_scene_reference: !<BuiltinTransform> {style: "UTILITY - ACES-AP0_to_CIE-XYZ-D65_BFD"}
display_colorspaces:
  - !<ColorSpace>
    name: sRGB - Display
    family: Display
    encoding: sdr-video
    description: the sRGB display (IEC 61966-2-1)
    from_display_reference: !<BuiltinTransform> {style: "DISPLAY - CIE-XYZ-D65_to_sRGB"}
colorspaces:
  - !<ColorSpace>
    name: ACES2065-1
    family: ACES
    encoding: scene-linear
    description: the ACES interchange space, AP0 primaries
  - !<ColorSpace>
    name: ACEScg
    family: ACES
    encoding: scene-linear
    description: AP1 primaries, linear
    to_scene_reference: !<BuiltinTransform> {style: "ACEScg_to_ACES2065-1"}
  - !<ColorSpace>
    name: Linear Rec.709 (sRGB)
    family: Linear
    encoding: scene-linear
    description: Rec.709 / sRGB primaries, D65, linear; glow's working space
    to_scene_reference: !<GroupTransform>
      children:
        - !<BuiltinTransform> {style: "UTILITY - ACES-AP1_to_LINEAR-REC709_BFD", direction: inverse}
        - !<BuiltinTransform> {style: "ACEScg_to_ACES2065-1"}
  - !<ColorSpace>
    name: sRGB
    family: Texture
    encoding: sdr-video
    description: sRGB-encoded Rec.709 (8-bit PNG and JPEG images)
    to_scene_reference: !<GroupTransform>
      children:
        - !<BuiltinTransform> {style: "DISPLAY - CIE-XYZ-D65_to_sRGB", direction: inverse}
        - !<BuiltinTransform> {style: "UTILITY - ACES-AP0_to_CIE-XYZ-D65_BFD", direction: inverse}
  - !<ColorSpace>
    name: CIE-XYZ-D65
    family: Linear
    encoding: scene-linear
    to_scene_reference: !<BuiltinTransform> {style: "UTILITY - ACES-AP0_to_CIE-XYZ-D65_BFD", direction: inverse}
  - !<ColorSpace>
    name: Raw
    family: Utility
    encoding: data
    isdata: true
    description: values as they are (no conversion)
)yaml";

OCIO::ConstConfigRcPtr configOf(const std::shared_ptr<const void>& p) {
  return *static_cast<const OCIO::ConstConfigRcPtr*>(p.get());
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "\"" : ", \"") + n + "\"";
  return out;
}

// What "linear Rec.709" is called in common configs: ours and OCIO's ACES studio configs,
// the ACES 1.x configs, Blender's.
const char* const kWorkingSpaceNames[] = {"Linear Rec.709 (sRGB)", "lin_rec709", "Utility - Linear - sRGB",
                                          "Linear", "linear"};

const char* const kSrgbSpaceNames[] = {"sRGB", "sRGB - Texture", "Utility - sRGB - Texture", "srgb_tx", "sRGB Encoded Rec.709 (sRGB)"};

}  // namespace

const char* builtinOcioConfig() { return kBuiltinConfig; }

std::shared_ptr<const ColourConfig> ColourConfig::make(std::shared_ptr<const void> config, std::string origin) {
  auto c = std::shared_ptr<ColourConfig>(new ColourConfig());
  c->config_ = std::move(config);
  c->origin_ = std::move(origin);
  const OCIO::ConstConfigRcPtr cfg = configOf(c->config_);
  for (const char* name : kWorkingSpaceNames)
    if (auto cs = cfg->getColorSpace(name)) {
      c->workingSpace_ = cs->getName();
      break;
    }
  if (c->workingSpace_.empty()) {
    const auto linear = cfg->getColorSpace(OCIO::ROLE_SCENE_LINEAR);
    if (!linear) throw GlowError(c->origin_ + ": the OCIO config has no linear Rec.709 colour space and no scene_linear role");
    c->workingSpace_ = linear->getName();
  }
  for (const char* name : kSrgbSpaceNames)
    if (auto cs = cfg->getColorSpace(name)) {
      c->srgbSpace_ = cs->getName();
      break;
    }
  if (c->srgbSpace_.empty()) c->srgbSpace_ = c->workingSpace_;
  return c;
}

std::shared_ptr<const ColourConfig> ColourConfig::builtin() {
  static const std::shared_ptr<const ColourConfig> config = [] {
    std::istringstream in(kBuiltinConfig);
    auto cfg = std::make_shared<OCIO::ConstConfigRcPtr>(OCIO::Config::CreateFromStream(in));
    (*cfg)->validate();
    return make(cfg, "built-in");
  }();
  return config;
}

std::shared_ptr<const ColourConfig> ColourConfig::fromFile(const std::string& path) {
  try {
    auto cfg = std::make_shared<OCIO::ConstConfigRcPtr>(OCIO::Config::CreateFromFile(path.c_str()));
    return make(cfg, path);
  } catch (const OCIO::Exception& e) {
    throw GlowError("OCIO config " + path + ": " + e.what());
  }
}

std::shared_ptr<const ColourConfig> ColourConfig::active() {
  static std::mutex mutex;
  static std::shared_ptr<const ColourConfig> config;
  std::lock_guard lock(mutex);
  if (!config) {
    const char* env = std::getenv("OCIO");
    config = env && *env ? fromFile(env) : builtin();
  }
  return config;
}

std::vector<std::string> ColourConfig::displays() const {
  const auto cfg = configOf(config_);
  std::vector<std::string> out;
  for (int i = 0; i < cfg->getNumDisplays(); ++i) out.push_back(cfg->getDisplay(i));
  return out;
}

std::vector<std::string> ColourConfig::views(const std::string& display) const {
  const auto cfg = configOf(config_);
  std::vector<std::string> out;
  for (int i = 0; i < cfg->getNumViews(display.c_str()); ++i) out.push_back(cfg->getView(display.c_str(), i));
  return out;
}

std::string ColourConfig::defaultDisplay() const { return configOf(config_)->getDefaultDisplay(); }

std::string ColourConfig::defaultView(const std::string& display) const {
  return configOf(config_)->getDefaultView(display.c_str());
}

std::vector<std::string> ColourConfig::colourSpaces() const {
  const auto cfg = configOf(config_);
  std::vector<std::string> out;
  for (int i = 0; i < cfg->getNumColorSpaces(); ++i) out.push_back(cfg->getColorSpaceNameByIndex(i));
  return out;
}

void ColourConfig::requireColourSpace(const std::string& space, const std::string& what) const {
  if (!configOf(config_)->getColorSpace(space.c_str()))
    throw GlowError(what + ": \"" + space + "\" is not a colour space of the OCIO config (" + origin_ +
                    "); it has " + join(colourSpaces()));
}

DisplayTransform ColourConfig::displayTransform(const std::string& display, const std::string& view) const {
  const auto cfg = configOf(config_);
  const std::string d = display.empty() ? defaultDisplay() : display;
  const std::vector<std::string> allDisplays = displays();
  if (std::find(allDisplays.begin(), allDisplays.end(), d) == allDisplays.end())
    throw GlowError("display \"" + d + "\" is not in the OCIO config (" + origin_ + "); it has " + join(allDisplays));
  const std::string v = view.empty() ? defaultView(d) : view;
  const std::vector<std::string> allViews = views(d);
  if (std::find(allViews.begin(), allViews.end(), v) == allViews.end())
    throw GlowError("view \"" + v + "\" is not a view of display \"" + d + "\" in the OCIO config (" + origin_ +
                    "); it has " + join(allViews));
  try {
    auto transform = OCIO::DisplayViewTransform::Create();
    transform->setSrc(workingSpace_.c_str());
    transform->setDisplay(d.c_str());
    transform->setView(v.c_str());
    const auto processor = cfg->getProcessor(transform);
    DisplayTransform out;
    out.processor_ = std::make_shared<OCIO::ConstCPUProcessorRcPtr>(processor->getDefaultCPUProcessor());
    out.display_ = d;
    out.view_ = v;
    return out;
  } catch (const OCIO::Exception& e) {
    throw GlowError("OCIO display \"" + d + "\", view \"" + v + "\": " + e.what());
  }
}

void DisplayTransform::apply(std::span<float> rgb) const {
  for (float& v : rgb)
    if (!std::isfinite(v)) v = 0.0f;
  const auto cpu = *static_cast<const OCIO::ConstCPUProcessorRcPtr*>(processor_.get());
  OCIO::PackedImageDesc image(rgb.data(), static_cast<long>(rgb.size() / 3), 1, 3);
  cpu->apply(image);
  for (float& v : rgb) v = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
}

std::vector<uint8_t> DisplayTransform::encode(std::span<const float> rgb, double exposure) const {
  std::vector<float> shown(rgb.size());
  for (size_t i = 0; i < rgb.size(); ++i) shown[i] = static_cast<float>(rgb[i] * exposure);
  apply(shown);
  std::vector<uint8_t> bytes(shown.size());
  for (size_t i = 0; i < shown.size(); ++i) bytes[i] = static_cast<uint8_t>(std::lround(shown[i] * 255.0f));
  return bytes;
}

void ColourConfig::toWorkingSpace(const std::string& space, std::span<float> rgb) const {
  requireColourSpace(space, "input colour space");
  if (space == workingSpace_) return;
  try {
    const auto cpu = configOf(config_)->getProcessor(space.c_str(), workingSpace_.c_str())->getDefaultCPUProcessor();
    OCIO::PackedImageDesc image(rgb.data(), static_cast<long>(rgb.size() / 3), 1, 3);
    cpu->apply(image);
  } catch (const OCIO::Exception& e) {
    throw GlowError("OCIO conversion from \"" + space + "\" to \"" + workingSpace_ + "\": " + e.what());
  }
}

}  // namespace glow
