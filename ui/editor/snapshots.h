#pragma once
// Snapshots of the viewport for A/B comparison (RV's and Nuke's wipe): each keeps the image as it
// was shown, the preset that made it and a label naming what changed since the snapshot before.
// Any two of them, or one and the live viewport, are compared as a split wipe with a divider or
// as a difference image with a gain (render/image_compare.h). No OpenGL here: the viewport and
// the strip draw what this holds.
#include <cstdint>
#include <string>
#include <vector>

#include "render/image_output.h"
#include "scene/scene.h"

namespace glow::ui {

struct Snapshot {
  uint64_t id = 0;  // 1, 2, ... in the order taken; labels say "#id"
  std::string label;
  Scene scene;
  DisplayImage image;
  int samplesPerPixel = 0;
};

struct SnapshotCompare {
  enum class Mode { Off, Split, Difference };
  Mode mode = Mode::Off;
  int a = -1, b = -1;    // indices into the list; -1 is the live viewport
  double divider = 0.5;  // split: A left of this fraction of the width, B right of it
  double gain = 4.0;     // difference: |A - B| * gain, so 1/gain of full scale is the top of the scale
};

class Snapshots {
 public:
  // Keeps `image` (the viewport as shown) with its scene; the label names up to two preset values
  // that changed since the previous snapshot ("#3  alpha0=40, roughness=0.7").
  const Snapshot& take(const DisplayImage& image, const Scene& scene, int samplesPerPixel);
  void remove(size_t index);
  const std::vector<Snapshot>& list() const { return list_; }
  bool empty() const { return list_.empty(); }

  SnapshotCompare compare;
  // The image the viewport shows while comparing, given the live viewport's image (for index -1).
  // Two sizes of one frame (a snapshot of a preview pass) are compared at the larger; throws
  // GlowError when A and B are different frames (another aspect ratio).
  DisplayImage compareImage(const DisplayImage& live) const;
  std::string sideLabel(int index) const;  // "live" or the snapshot's label

 private:
  const DisplayImage& side(int index, const DisplayImage& live) const;
  std::vector<Snapshot> list_;
  uint64_t nextId_ = 1;
};

}  // namespace glow::ui
