#pragma once
// A wedge (Houdini's Wedge ROP, Katana's and Blender's render variations): one preset rendered at
// every point of a set of edits. Each axis is a JSON pointer into the preset with a list of
// values; the points are the Cartesian product of the axes (the last axis varying fastest, like
// Python's itertools.product) or, zipped, the i-th value of every axis together. Every point is
// a list of preset edits (io/preset_edit.h), so a point is validated exactly like a load, and it
// is a pure function of (preset, edits, sample count): shards of a wedge rendered anywhere give
// the same files.
#include <string>
#include <vector>

#include "io/preset_edit.h"

namespace glow {

struct WedgeAxis {
  std::string pointer;      // "/discharge/alpha0"
  std::string spec;         // the values as written: "10,30,100", "lin:0:1:5", "log:1e-3:1e3:7"
  std::vector<Json> values;
};

enum class WedgeCombination { Product, Zip };

struct WedgePoint {
  size_t index = 0;
  std::vector<size_t> coordinates;  // the index of its value on every axis
  std::vector<PresetEdit> edits;    // one per axis, in axis order
};

// "POINTER=VALUES" (glow wedge --vary). VALUES is a comma-separated list whose items read like
// --set values (commas inside [..], {..} and "..." do not split), lin:A:B:N (N evenly spaced
// values from A to B) or log:A:B:N (N values evenly spaced in log from A to B, both > 0). Where
// the preset holds an integer at POINTER, lin and log values are rounded to integers (duplicates
// after rounding are an error). Throws GlowError naming the option and what is wrong.
WedgeAxis parseWedgeAxis(const std::string& vary, const Json& preset);

// Throws for no axes, an empty axis, zipped axes of different lengths or two axes on one pointer.
std::vector<WedgePoint> expandWedge(const std::vector<WedgeAxis>& axes, WedgeCombination combination);

// The short name of each axis for labels: the pointer's last key, or as many trailing keys as it
// takes to tell the axes apart ("alpha0", "integrator"; "1/strands/count" beside "2/strands/count").
std::vector<std::string> axisLabels(const std::vector<WedgeAxis>& axes);
// A value as a label shows it: strings bare, numbers in at most 6 significant digits.
std::string formatWedgeValue(const Json& value);
// "alpha0=10  integrator=rk4".
std::string pointLabel(const WedgePoint& point, const std::vector<std::string>& labels);

// "point-0003.exr": the file of point 3 in the wedge's directory.
std::string wedgePointFileName(size_t index);

// What the strand and discharge stages read of a scene, as its preset states them (mesh sources,
// transforms, strand settings, hand-drawn curves; the discharge section and every override): two
// scenes with equal keys get the same strands and, with the same strands, the same solve from a
// StageCache, which compares the same inputs once the meshes are loaded.
Json strandStageKey(const Scene& scene);
Json dischargeStageKey(const Scene& scene);

// The order to render `points` in (indices into it): points that share strands (strandStageKey)
// run together, and within them points that share a solve (dischargeStageKey), so a stage cache
// holding the last result re-runs each stage as few times as the wedge allows. Results do not
// depend on the order, only the time does.
std::vector<size_t> wedgeRenderOrder(const std::vector<Scene>& pointScenes);

}  // namespace glow
