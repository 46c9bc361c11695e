#include "io/vdb_grids.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Prune.h>
#include <openvdb/tree/LeafManager.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>
#include <utility>
#include <vector>

#include "core/build_info.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/file_access.h"

namespace glow {

void glowWriteVdbGrids(const std::string& path, const GlowField& field, VdbExportResult& result) {
  openvdb::initialize();
  const double h = result.voxelSize;
  const auto transform = openvdb::math::Transform::createLinearTransform(h);

  // Topology: every voxel whose centre may lie in an active region, from each strand segment's
  // conservative bounds (the curve's hull grown by the largest R over the segment). Each leaf
  // (8^3 voxels) those bounds reach also lists the strand, so a voxel asks only its leaf's
  // strands: strandEmission is zero outside a strand's glow, and their sum is the field's.
  using MaskLeaf = openvdb::MaskTree::LeafNodeType;
  constexpr int kLeafDim = static_cast<int>(MaskLeaf::DIM);
  openvdb::MaskGrid mask(false);
  std::vector<std::pair<openvdb::Coord, uint32_t>> leafStrands;
  for (size_t i = 0; i < field.strandCount(); ++i) {
    const GlowStrand& g = field.strand(i);
    if (!strandEmits(g)) continue;
    for (int k = 0; k < GlowStrand::kBoundSegments; ++k) {
      const Bounds3 b = g.segmentBounds(k);
      const openvdb::Coord lo(static_cast<int>(std::floor(b.lo.x / h)), static_cast<int>(std::floor(b.lo.y / h)),
                              static_cast<int>(std::floor(b.lo.z / h)));
      const openvdb::Coord hi(static_cast<int>(std::ceil(b.hi.x / h)), static_cast<int>(std::ceil(b.hi.y / h)),
                              static_cast<int>(std::ceil(b.hi.z / h)));
      mask.tree().denseFill(openvdb::CoordBBox(lo, hi), true, true);
      for (int x = lo.x() & ~(kLeafDim - 1); x <= hi.x(); x += kLeafDim)
        for (int y = lo.y() & ~(kLeafDim - 1); y <= hi.y(); y += kLeafDim)
          for (int z = lo.z() & ~(kLeafDim - 1); z <= hi.z(); z += kLeafDim)
            leafStrands.emplace_back(openvdb::Coord(x, y, z), static_cast<uint32_t>(i));
    }
  }
  std::sort(leafStrands.begin(), leafStrands.end());
  leafStrands.erase(std::unique(leafStrands.begin(), leafStrands.end()), leafStrands.end());
  // The strands whose bounds reach the leaf at `origin`, in index order.
  auto strandsOf = [&](const openvdb::Coord& origin) {
    const auto first = std::lower_bound(leafStrands.begin(), leafStrands.end(), std::make_pair(origin, uint32_t(0)));
    auto last = first;
    while (last != leafStrands.end() && last->first == origin) ++last;
    return std::span<const std::pair<openvdb::Coord, uint32_t>>(leafStrands.data() + (first - leafStrands.begin()),
                                                                 static_cast<size_t>(last - first));
  };
  // Leaves that no active region reaches are dropped before any voxel is evaluated: the
  // segments' boxes hold about twice the voxels the leaves near the tubes do (default scene:
  // 38.8M, 20.9M kept). GlowField::activeRegionDistance is a lower bound of the distance to a
  // strand's active region; every voxel centre of a leaf lies within leafRadius of the leaf's
  // centre, so a bound above leafRadius for each of its strands means no voxel of the leaf emits.
  mask.tree().voxelizeActiveTiles();
  std::vector<MaskLeaf*> maskLeaves;
  mask.tree().getNodes(maskLeaves);
  const double leafRadius = 0.5 * std::sqrt(3.0) * (kLeafDim - 1) * h;
  tbb::parallel_for(size_t(0), maskLeaves.size(), [&](size_t l) {
    const openvdb::Vec3d c = (maskLeaves[l]->origin().asVec3d() + 0.5 * (kLeafDim - 1)) * h;
    double nearest = kInfinity;
    for (const auto& entry : strandsOf(maskLeaves[l]->origin()))
      nearest = std::min(nearest, field.activeRegionDistance(entry.second, Vec3(c.x(), c.y(), c.z())));
    if (nearest > leafRadius) maskLeaves[l]->setValuesOff();
  });
  openvdb::tools::pruneInactive(mask.tree());

  auto emission = openvdb::Vec3SGrid::create(openvdb::Vec3f(0.0f));
  auto density = openvdb::FloatGrid::create(0.0f);
  emission->tree().topologyUnion(mask.tree());
  density->tree().topologyUnion(mask.tree());
  emission->tree().voxelizeActiveTiles();
  density->tree().voxelizeActiveTiles();

  // Values at voxel centres, leaf by leaf in parallel (each leaf's voxels are independent);
  // voxels outside every active region go inactive and are pruned away.
  std::vector<openvdb::FloatTree::LeafNodeType*> densityLeaves;
  density->tree().getNodes(densityLeaves);
  tbb::parallel_for(size_t(0), densityLeaves.size(), [&](size_t l) {
    openvdb::FloatTree::LeafNodeType& leaf = *densityLeaves[l];
    openvdb::Vec3STree::LeafNodeType* colour = emission->tree().probeLeaf(leaf.origin());
    const auto strands = strandsOf(leaf.origin());
    for (openvdb::Index offset = 0; offset < leaf.SIZE; ++offset) {
      if (!leaf.isValueOn(offset)) continue;
      const openvdb::Coord c = leaf.offsetToGlobalCoord(offset);
      const Vec3 x(c.x() * h, c.y() * h, c.z() * h);
      Vec3 e(0.0);
      for (const auto& entry : strands) e += field.strandEmission(entry.second, x);
      const double y = 0.2126 * e.x + 0.7152 * e.y + 0.0722 * e.z;
      if (y > 0.0 && std::isfinite(y)) {
        leaf.setValueOn(offset, static_cast<float>(y));
        colour->setValueOn(offset, openvdb::Vec3f(float(e.x), float(e.y), float(e.z)));
      } else {
        leaf.setValueOff(offset, 0.0f);
        colour->setValueOff(offset, openvdb::Vec3f(0.0f));
      }
    }
  });
  openvdb::tools::pruneInactive(density->tree());
  openvdb::tools::pruneInactive(emission->tree());
  result.activeVoxels = density->activeVoxelCount();

  for (openvdb::GridBase* grid : {static_cast<openvdb::GridBase*>(emission.get()), static_cast<openvdb::GridBase*>(density.get())}) {
    grid->setTransform(transform);
    grid->setGridClass(openvdb::GRID_FOG_VOLUME);
    grid->insertMeta("glow:voxel_size", openvdb::DoubleMetadata(h));
  }
  emission->setName(kVdbEmissionGrid);
  emission->setVectorType(openvdb::VEC_INVARIANT);
  density->setName(kVdbDensityGrid);

  TemporaryFile temp(path);  // io/atomic_file.h: renamed over `path` only when complete
  try {
    openvdb::io::File file(temp.path());
    openvdb::MetaMap meta;
    meta.insertMeta("software", openvdb::StringMetadata(softwareName()));
    const openvdb::GridPtrVec grids{emission, density};
    file.write(grids, meta);
    file.close();
  } catch (const openvdb::Exception& e) {
    failPath(path, std::string("cannot write: ") + e.what());
  }
  temp.commit();
}

}  // namespace glow
