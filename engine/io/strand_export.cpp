#include "io/strand_export.h"

#include <algorithm>

#include "core/colormap.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/json_reader.h"
#include "io/atomic_file.h"
#include "io/mesh_file.h"

namespace glow {

void writeStrandsJson(const std::string& path, const StrandSet& set) {
  // Streamed one strand at a time (10^7 strands as one JSON value would take gigabytes), in the
  // order a JSON object's sorted keys give: "messages", then "strands".
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "{\"messages\":" << toJsonText(Json(set.messages)) << ",\"strands\":[";
    for (size_t i = 0; i < set.strands.size(); ++i) {
      const Strand& s = set.strands[i];
      Json j = Json::object();
      j["mesh"] = s.mesh;
      if (s.mesh >= 0) j["root"] = s.root;
      Json points = Json::array();
      for (const Vec3& p : s.curve.p) points.push_back(toJson(p));
      j["points"] = points;
      out << (i ? "," : "") << toJsonText(j);
      if ((i & 0xFFFF) == 0) throwIfInterrupted();
    }
    out << "]}\n";
  });
}

std::optional<StrandFormat> parseStrandFormat(const std::string& name) {
  if (name == "json") return StrandFormat::Json;
  if (name == "obj") return StrandFormat::Obj;
  if (name == "ply") return StrandFormat::Ply;
  return std::nullopt;
}

namespace {

void requireSegments(int segments) {
  if (segments < 1 || segments > 1024)
    throw GlowError("strand export: segments per strand must be in [1, 1024], got " + std::to_string(segments));
}

}  // namespace

void writeStrandsObj(const std::string& path, const StrandSet& set, int segments) {
  requireSegments(segments);
  writeFileAtomically(path, [&](std::ostream& out) {
    out.precision(9);
    out << "# glow strands: " << set.strands.size() << " cubic Bezier strands as polylines of " << segments
        << " segments, world space, one 2-point l record per segment\no glow_strands\n";
    for (const Strand& s : set.strands)
      for (int k = 0; k <= segments; ++k) {
        const Vec3 p = s.curve.position(double(k) / segments);
        out << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
      }
    int32_t group = -2;
    for (size_t i = 0; i < set.strands.size(); ++i) {
      if (set.strands[i].mesh != group) {
        group = set.strands[i].mesh;
        out << (group >= 0 ? "g mesh_" + std::to_string(group) : std::string("g drawn")) << '\n';
      }
      // One `l` record per segment, not one per strand: Blender 3.4's OBJ importer reads only the
      // first two indices of an `l` record (a 17-point polyline became one edge and two vertices),
      // while every importer reads 2-point records as the same polyline's edges.
      const size_t first = i * (segments + 1) + 1;  // OBJ counts from 1
      for (int k = 0; k < segments; ++k) out << "l " << first + k << ' ' << first + k + 1 << '\n';
    }
  });
}

void writeStrandsPly(const std::string& path, const StrandSet& set, int segments) {
  requireSegments(segments);
  writeFileAtomically(path, [&](std::ostream& out) {
    out.precision(9);
    out << "ply\nformat ascii 1.0\ncomment glow strands: cubic Bezier strands as polylines, world space\n"
        << "element vertex " << set.strands.size() * (segments + 1) << "\n"
        << "property float x\nproperty float y\nproperty float z\n"
        << "property int strand\nproperty int mesh\nproperty int root\nproperty float u\n"
        << "element edge " << set.strands.size() * segments << "\n"
        << "property int vertex1\nproperty int vertex2\nend_header\n";
    for (size_t i = 0; i < set.strands.size(); ++i) {
      const Strand& s = set.strands[i];
      const long long root = s.mesh >= 0 ? static_cast<long long>(s.root) : -1;
      for (int k = 0; k <= segments; ++k) {
        const double t = double(k) / segments;
        const Vec3 p = s.curve.position(t);
        out << p.x << ' ' << p.y << ' ' << p.z << ' ' << i << ' ' << s.mesh << ' ' << root << ' ' << t << '\n';
      }
    }
    for (size_t i = 0; i < set.strands.size(); ++i)
      for (int k = 0; k < segments; ++k) {
        const size_t a = i * (segments + 1) + k;
        out << a << ' ' << a + 1 << '\n';
      }
  });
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
