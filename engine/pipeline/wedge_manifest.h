#pragma once
// What a wedge writes beside its images: DIR/wedge.json (every point) or, for one shard of it,
// DIR/wedge-shard-I-of-N.json (the points that shard rendered). Both hold the wedge's plan: the
// preset the points start from, the axes, how they combine and the render budget; shards of one
// wedge have equal plans, which is how `glow wedge-merge` knows they belong together. Each point
// records its edits, label, file, render time, samples, which stages it reused and its solve.
//
//   {"format": "glow-wedge", "version": 1,
//    "plan": {"preset_name": "default.json", "preset": {...}, "set": ["/render/seed=3"],
//             "combination": "product", "axes": [{"pointer": ..., "spec": ..., "label": ..., "values": [...]}],
//             "point_count": 6, "width": 320, "height": 180, "spp": 16, "time": null},
//    "shard": {"index": 0, "count": 1},
//    "points": [{"index": 0, "label": "alpha0=10", "edits": {"/discharge/alpha0": 10}, "coordinates": [0],
//                "file": "point-0000.exr", "spp": 16, "samples": 921600, "seconds": 0.8,
//                "stages": {"strands": "built", "glow": "built", "surfaces": "built", "film": "rendered"},
//                "solver": {"strands": 200, "total_power": ..., "flags": "ok", ...}}, ...]}
#include <optional>
#include <string>
#include <vector>

#include "pipeline/shard.h"
#include "pipeline/wedge.h"
#include "pipeline/wedge_renderer.h"
#include "render/contact_sheet.h"

namespace glow {

struct WedgePlan {
  std::string presetName;   // the preset's file name, for titles
  Scene base;               // the preset with its --set edits and the render budget applied
  std::vector<std::string> presetEdits;  // those --set edits, as given
  std::vector<WedgeAxis> axes;
  WedgeCombination combination = WedgeCombination::Product;
  int64_t spp = 0;
  std::optional<double> seconds;
};

Json wedgePlanJson(const WedgePlan& plan);

// The record of one rendered point.
Json wedgePointJson(const WedgePoint& point, const std::vector<std::string>& axisLabels, const WedgePointRender& r);

// A manifest: the plan, the shard and the points rendered so far (sorted by index).
Json wedgeManifestJson(const Json& plan, const Shard& shard, std::vector<Json> points);

std::string wedgeManifestFileName(const Shard& shard);  // "wedge.json" for 0/1, else wedge-shard-I-of-N.json

// Reads the manifests in `dirs` (wedge.json and wedge-shard-*.json), checks that they are shards of
// one wedge and that every point is present with its file, and returns the whole wedge's manifest
// with each point's "file" relative to `outDir` made absolute in `sources` (one per point).
// Throws GlowError naming a missing point (its index, label and the shard that should have it).
struct MergedWedge {
  Json manifest;
  std::vector<std::string> sources;  // the EXR of each point, where it is now
};
MergedWedge mergeWedgeManifests(const std::vector<std::string>& dirs);

// A point's image in a contact sheet: the film's beauty (its denoised image when given) times
// the exposure, rounded to float as the EXR stores it, then tone-mapped as glow render's PNG is.
// So a sheet of films in memory (the editor's Wedge panel) and one of the EXRs (glow wedge) are
// the same bytes.
DisplayImage wedgeCellImage(const FilmBuffers& film, std::span<const float> denoised, double exposure);

// The contact sheet of a manifest whose point files are `files` (one per point, in order):
// each EXR tone-mapped as glow render's PNG would be (its denoised image when it has one).
ContactSheet wedgeContactSheet(const Json& manifest, const std::vector<std::string>& files);
// The sheet's labels and layout without images (the editor fills cells as they finish).
ContactSheet wedgeContactSheetLayout(const Json& plan, const std::vector<WedgePoint>& points);

}  // namespace glow
