#pragma once
// The glow as an OpenVDB volume for Blender, Houdini and other renderers (issue 14;
// `glow export-vdb`). Two grids on one transform (voxel centres at integer multiples of the
// voxel size, world units, glow's Y-up world):
//   "emission"  Vec3f: the RGB emission density of GlowField::emission at each voxel centre
//               (the renderer's units: a ray's radiance is the line integral of it)
//   "density"   float: its Rec.709 luminance, a scalar for shaders and for culling
// Narrow-band: only voxels within the active regions r <= R(s) are active (the rest is the
// background 0), so the file grows with the glow's volume, not its bounding box.
#include <string>

#include "discharge/glow_field.h"

namespace glow {

struct VdbExportOptions {
  double voxelSize = 0.0;       // world units; 0: chosen from the strand widths (chooseVoxelSize)
  double maxActiveVoxels = 4e7;  // the automatic size grows until the estimate fits under it
};

struct VdbExportResult {
  double voxelSize = 0.0;
  uint64_t activeVoxels = 0;
  double estimatedVoxels = 0.0;  // what chooseVoxelSize expected
  bool coarsened = false;        // the automatic size was enlarged to fit maxActiveVoxels
};

// Half the narrowest channel width w0 of any emitting strand (so a Gaussian cross-section spans
// about five voxels inside its active region), enlarged by factors of 2 while the estimated count
// of active voxels, sum over strands of integral pi R(s)^2 ds / voxel^3, exceeds the budget. An
// explicit options.voxelSize is kept. Throws GlowError when the glow emits nothing or the size
// would make more than kMaxVdbVoxels voxels.
VdbExportResult chooseVoxelSize(const GlowField& field, const VdbExportOptions& options);

// Writes the grids to `path` atomically. Throws GlowError when the glow emits nothing, the
// voxel size is not positive, or `path` breaks io/atomic_file.h's output rules (it ends in .vdb).
VdbExportResult writeGlowVdb(const std::string& path, const GlowField& field, const VdbExportOptions& options);

// No export makes more voxels than this (16 GB of grids), whatever --voxel asks for.
inline constexpr double kMaxVdbVoxels = 1e9;

inline constexpr const char* kVdbEmissionGrid = "emission";
inline constexpr const char* kVdbDensityGrid = "density";

}  // namespace glow
