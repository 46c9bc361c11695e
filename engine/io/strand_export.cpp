#include "io/strand_export.h"

#include <algorithm>

#include "core/colormap.h"
#include "core/json_reader.h"
#include "io/atomic_file.h"
#include "io/mesh_file.h"

namespace glow {

void writeStrandsJson(const std::string& path, const StrandSet& set) {
  Json strands = Json::array();
  for (const Strand& s : set.strands) {
    Json j = Json::object();
    j["mesh"] = s.mesh;
    if (s.mesh >= 0) j["root"] = s.root;
    Json points = Json::array();
    for (const Vec3& p : s.curve.p) points.push_back(toJson(p));
    j["points"] = points;
    strands.push_back(j);
  }
  const Json root{{"strands", strands}, {"messages", set.messages}};
  writeFileAtomically(path, [&](std::ostream& out) { out << root.dump() << "\n"; });
}

void writeSharpnessHeatmap(const std::string& path, const std::vector<SharpnessHeatmapPart>& parts,
                           const std::vector<std::vector<uint32_t>>& rootsPerPart) {
  TriangleMesh combined;
  std::vector<Vec3> colours;
  std::vector<double> values;
  for (size_t p = 0; p < parts.size(); ++p) {
    const TriangleMesh& m = *parts[p].worldMesh;
    const std::vector<double>& s = parts[p].sharpness->sharpness;
    const uint32_t offset = static_cast<uint32_t>(combined.positions.size());
    const double maxS = s.empty() ? 0.0 : *std::max_element(s.begin(), s.end());
    for (size_t v = 0; v < m.positions.size(); ++v) {
      combined.positions.push_back(m.positions[v]);
      colours.push_back(viridis(maxS > 0.0 ? s[v] / maxS : 0.0));
      values.push_back(s[v]);
    }
    for (const auto& t : m.triangles) combined.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    if (p < rootsPerPart.size())
      for (uint32_t v : rootsPerPart[p]) colours[offset + v] = Vec3(1.0);
  }
  writeColouredPly(path, combined, colours, "sharpness", values);
}

}  // namespace glow
