#pragma once
// The OpenVDB half of io/vdb_export.h: building the grids and writing the file. It is the module
// libglow_vdb.so (engine/CMakeLists.txt), loaded by writeGlowVdb on the first export, because
// OpenVDB's libraries cost every glow process 60 ms of start-up (issue 15). The module calls the
// engine in the executable that loaded it (which exports its symbols), so there is one copy of
// the engine's state: the interrupt flags, the colour config, the memory budget.
#include <string>

#include "io/vdb_export.h"

namespace glow {

// A strand that the volume shows: solved, with power.
inline bool strandEmits(const GlowStrand& g) { return !g.degenerate() && g.power() > 0.0; }

// The grids of io/vdb_export.h at result.voxelSize (chosen already), written atomically to
// `path`; sets result.activeVoxels.
extern "C" void glowWriteVdbGrids(const std::string& path, const GlowField& field, VdbExportResult& result);
using WriteVdbGrids = void (*)(const std::string& path, const GlowField& field, VdbExportResult& result);
inline constexpr const char* kVdbGridsSymbol = "glowWriteVdbGrids";
inline constexpr const char* kVdbModuleName = "libglow_vdb.so";

}  // namespace glow
