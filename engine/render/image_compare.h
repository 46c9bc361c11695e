#pragma once
// Comparing two displayed images (the editor's A/B snapshots): a split wipe shows A left of a
// divider and B right of it; the difference view maps |A - B| per pixel through viridis with a
// gain, so a difference of 1/gain of full scale is yellow and none is dark blue.
#include "render/image_output.h"

namespace glow {

// The largest channel difference of two 8-bit images, scaled by `gain` and clamped to 1, as
// viridis (core/colormap.h). The images must have the same size.
DisplayImage differenceImage(const DisplayImage& a, const DisplayImage& b, double gain);

// A's pixels left of column `divider` (a fraction of the width, 0..1) and B's from it on.
DisplayImage splitImage(const DisplayImage& a, const DisplayImage& b, double divider);

// `image` at width x height, each pixel the nearest of the source (a quarter-resolution preview
// pass shown beside a full one).
DisplayImage nearestResized(const DisplayImage& image, int width, int height);

// Whether two images show the same frame at different resolutions: their aspect ratios agree
// to within a pixel of the larger.
bool sameFrame(const DisplayImage& a, const DisplayImage& b);

// The largest channel difference over the image, 0..1 of full scale (for the legend).
double maxDifference(const DisplayImage& a, const DisplayImage& b);

}  // namespace glow
