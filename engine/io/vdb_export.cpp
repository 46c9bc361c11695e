#include "io/vdb_export.h"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/error.h"
#include "core/resources.h"
#include "io/atomic_file.h"
#include "io/vdb_grids.h"

namespace glow {

namespace {

// integral pi R(s)^2 ds over one strand, from its table's nodes (trapezoids).
double activeVolume(const GlowField& field, size_t strand) {
  const GlowStrand& g = field.strand(strand);
  double volume = 0.0, previousArea = 0.0, previousS = 0.0;
  for (int64_t n = 0; n <= g.table.intervals(); ++n) {
    const double s = g.table.nodePosition(n);
    const double r = field.profile(strand, s).activeRadius;
    const double area = kPi * r * r;
    if (n > 0) volume += 0.5 * (area + previousArea) * (s - previousS);
    previousArea = area;
    previousS = s;
  }
  return volume;
}

// The OpenVDB writer, from the module beside the executable (or the Python module): loaded on
// the first export only, so no other command pays for OpenVDB's libraries at start-up.
WriteVdbGrids loadGridWriter() {
  static const WriteVdbGrids writer = [] {
    std::vector<std::string> looked;
    for (const std::string& from : {executableDirectory(), moduleDirectory()}) {
      if (from.empty()) continue;
      for (const char* relative : {"/lib/glow/", "/../lib/glow/"}) {
        const std::string path = from + relative + kVdbModuleName;
        looked.push_back(path);
        void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!module) {
          looked.back() += std::string(" (") + dlerror() + ")";
          continue;
        }
        if (void* symbol = dlsym(module, kVdbGridsSymbol)) return reinterpret_cast<WriteVdbGrids>(symbol);
        looked.back() += std::string(": no ") + kVdbGridsSymbol;
      }
    }
    std::string where;
    for (const std::string& l : looked) where += "\n  " + l;
    throw GlowError(std::string("export-vdb: cannot load the OpenVDB writer ") + kVdbModuleName + "; looked at:" + where);
  }();
  return writer;
}

}  // namespace

VdbExportResult chooseVoxelSize(const GlowField& field, const VdbExportOptions& options) {
  VdbExportResult r;
  double narrowest = kInfinity, volume = 0.0;
  for (size_t i = 0; i < field.strandCount(); ++i) {
    if (!strandEmits(field.strand(i))) continue;
    narrowest = std::min(narrowest, std::sqrt(field.profile(i, 0.0).widthSq));
    volume += activeVolume(field, i);
  }
  if (!std::isfinite(narrowest) || narrowest <= 0.0) throw GlowError("export-vdb: the glow emits nothing (no strand has power)");
  r.voxelSize = options.voxelSize > 0.0 ? options.voxelSize : 0.5 * narrowest;
  r.estimatedVoxels = volume / std::pow(r.voxelSize, 3);
  if (options.voxelSize <= 0.0)
    while (r.estimatedVoxels > options.maxActiveVoxels) {
      r.voxelSize *= 2.0;
      r.estimatedVoxels /= 8.0;
      r.coarsened = true;
    }
  // An explicit size is kept whatever the budget, up to what memory could hold at all; and every
  // voxel coordinate must fit OpenVDB's 32-bit index space.
  const Bounds3& b = field.bounds();
  const double extent = std::max({std::abs(b.lo.x), std::abs(b.lo.y), std::abs(b.lo.z), std::abs(b.hi.x),
                                  std::abs(b.hi.y), std::abs(b.hi.z)});
  if (r.estimatedVoxels > kMaxVdbVoxels || extent / r.voxelSize > 1e9) {
    char why[256];
    std::snprintf(why, sizeof why,
                  "export-vdb: a voxel size of %g world units would make about %.3g active voxels (16 bytes each); "
                  "the limit is %.3g: choose a larger --voxel",
                  r.voxelSize, r.estimatedVoxels, kMaxVdbVoxels);
    throw GlowError(why);
  }
  return r;
}

VdbExportResult writeGlowVdb(const std::string& path, const GlowField& field, const VdbExportOptions& options) {
  outputFormat(path, {".vdb"});
  if (options.voxelSize < 0.0 || !std::isfinite(options.voxelSize))
    throw GlowError("export-vdb: the voxel size must be a positive number of world units");
  VdbExportResult result = chooseVoxelSize(field, options);
  loadGridWriter()(path, field, result);
  return result;
}

}  // namespace glow
