#pragma once
// Colour management through OpenColorIO 2.1 (issue 14). Glow renders in linear Rec.709 / sRGB
// primaries ("the working space"). Images coming in (environments) are converted from their
// input colour space to it; images going out to a person (the quick-look PNG, the editor's
// viewport) go through an OCIO display and view. The config is $OCIO when set (any studio
// config), else a built-in one:
//   colour spaces  Linear Rec.709 (sRGB) [scene_linear], sRGB (the sRGB curve on Rec.709),
//                  ACEScg, ACES2065-1 [reference], CIE-XYZ-D65, Raw [data]
//   display sRGB   views "ACES 1.0 - SDR Video" (the ACES 1.0 RRT + sRGB ODT, OCIO's built-in
//                  transform: the filmic default), "Standard" (the sRGB curve, clipped), "Raw"
// EXR files are not display-referred: they keep the working space and say so (chromaticities).
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace glow {

// Working-space RGB (exposure applied) to display-encoded RGB in [0, 1], for one display/view.
class DisplayTransform {
 public:
  // In place, interleaved RGB. Non-finite values become 0 first; the result is clamped to [0, 1].
  void apply(std::span<float> rgb) const;
  // Interleaved working-space RGB times `exposure`, through apply, as 8-bit RGB (rounded): what
  // the quick-look PNG and the editor's viewport show, from this one function.
  std::vector<uint8_t> encode(std::span<const float> rgb, double exposure) const;
  const std::string& display() const { return display_; }
  const std::string& view() const { return view_; }

 private:
  friend class ColourConfig;
  std::shared_ptr<const void> processor_;  // OCIO::ConstCPUProcessorRcPtr
  std::string display_, view_;
};

class ColourConfig {
 public:
  // $OCIO when set (a GlowError naming the file when it does not load), else builtin(); loaded
  // once per process.
  static std::shared_ptr<const ColourConfig> active();
  static std::shared_ptr<const ColourConfig> builtin();
  static std::shared_ptr<const ColourConfig> fromFile(const std::string& path);

  // "built-in" or the config file's path.
  const std::string& origin() const { return origin_; }
  std::vector<std::string> displays() const;
  std::vector<std::string> views(const std::string& display) const;
  std::string defaultDisplay() const;
  std::string defaultView(const std::string& display) const;
  std::vector<std::string> colourSpaces() const;
  // The config's name for linear Rec.709 (the first of a list of common names, else the
  // scene_linear role): what glow's RGB is in this config.
  const std::string& workingSpace() const { return workingSpace_; }
  // Likewise the sRGB-encoded Rec.709 of textures ("sRGB", "sRGB - Texture", ...); the working
  // space's name when the config has none (then such images are read as they are, with a note).
  const std::string& srgbSpace() const { return srgbSpace_; }

  // Empty names pick the defaults. Throws GlowError listing what the config has.
  DisplayTransform displayTransform(const std::string& display, const std::string& view) const;
  // Interleaved RGB in colour space `space`, converted to the working space in place.
  void toWorkingSpace(const std::string& space, std::span<float> rgb) const;
  // Throws GlowError naming `what` and the config's colour spaces when `space` is not one.
  void requireColourSpace(const std::string& space, const std::string& what) const;

 private:
  std::shared_ptr<const void> config_;  // OCIO::ConstConfigRcPtr
  std::string origin_, workingSpace_, srgbSpace_;
  static std::shared_ptr<const ColourConfig> make(std::shared_ptr<const void> config, std::string origin);
};

// The built-in config as OCIO YAML (for `glow colour-config` style inspection and the tests).
const char* builtinOcioConfig();

}  // namespace glow
