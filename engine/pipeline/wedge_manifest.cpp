#include "pipeline/wedge_manifest.h"

#include <cctype>
#include <filesystem>
#include <map>
#include <set>

#include "io/atomic_file.h"
#include "io/preset.h"

namespace glow {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "glow-wedge";
constexpr int kVersion = 1;

const char* combinationName(WedgeCombination c) { return c == WedgeCombination::Zip ? "zip" : "product"; }

Json solveJson(const SolveSummary& s, double solveMs) {
  const StrandDiagnostics& d = s.all;
  return {{"strands", s.strands},
          {"skipped_strands", s.skipped},
          {"total_power", s.totalPower},
          {"steps", d.steps},
          {"substeps", d.substeps},
          {"rejected_steps", d.rejectedSteps},
          {"clamped_steps", d.clampedSteps},
          {"max_step_rate", d.maxStepRate},
          {"max_taken_rate", d.maxTakenRate},
          {"flags", describeFlags(d)},
          {"flagged_strands", s.flaggedStrands},
          {"solve_ms", solveMs}};
}

}  // namespace

Json wedgePlanJson(const WedgePlan& plan) {
  Json axes = Json::array();
  const std::vector<std::string> labels = axisLabels(plan.axes);
  for (size_t a = 0; a < plan.axes.size(); ++a)
    axes.push_back({{"pointer", plan.axes[a].pointer},
                    {"spec", plan.axes[a].spec},
                    {"label", labels[a]},
                    {"values", plan.axes[a].values}});
  return {{"preset_name", plan.presetName},
          {"preset", presetToJson(plan.base)},
          {"set", plan.presetEdits},
          {"combination", combinationName(plan.combination)},
          {"axes", axes},
          {"point_count", expandWedge(plan.axes, plan.combination).size()},
          {"width", plan.base.render.width},
          {"height", plan.base.render.height},
          {"spp", plan.spp},
          {"time", plan.seconds ? Json(*plan.seconds) : Json(nullptr)}};
}

Json wedgePointJson(const WedgePoint& point, const std::vector<std::string>& labels, const WedgePointRender& r) {
  Json edits = Json::object();
  for (const PresetEdit& e : point.edits) edits[e.pointer] = e.value;
  auto stage = [](bool reused, const char* built) { return reused ? "reused" : built; };
  return {{"index", point.index},
          {"label", pointLabel(point, labels)},
          {"edits", edits},
          {"coordinates", point.coordinates},
          {"file", wedgePointFileName(point.index)},
          {"spp", r.render.spp},
          {"samples", r.render.samples},
          {"rejected_samples", r.render.rejected},
          {"seconds", r.render.seconds},
          {"stages",
           {{"strands", stage(r.reused.strands, "built")},
            {"glow", stage(r.reused.glow, "solved")},
            {"surfaces", stage(r.reused.surfaces, "built")},
            {"film", stage(r.reused.film, "rendered")}}},
          {"solver", solveJson(r.solve, r.solveMs)}};
}

Json wedgeManifestJson(const Json& plan, const Shard& shard, std::vector<Json> points) {
  std::sort(points.begin(), points.end(),
            [](const Json& a, const Json& b) { return a["index"].get<size_t>() < b["index"].get<size_t>(); });
  return {{"format", kFormat},
          {"version", kVersion},
          {"plan", plan},
          {"shard", {{"index", shard.index}, {"count", shard.count}}},
          {"points", points}};
}

std::string wedgeManifestFileName(const Shard& shard) {
  if (shard.count == 1) return "wedge.json";
  return "wedge-shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".json";
}

namespace {

struct ManifestFile {
  std::string path, dir;
  Json json;
};

// "wedge-shard-I-of-N.json" with I and N decimal numbers: what `glow wedge --shard` writes.
bool isShardManifestName(const std::string& name) {
  auto digits = [&](size_t& at) {
    const size_t from = at;
    while (at < name.size() && std::isdigit(static_cast<unsigned char>(name[at]))) ++at;
    return at > from;
  };
  auto literal = [&](size_t& at, const std::string& text) {
    if (name.compare(at, text.size(), text) != 0) return false;
    at += text.size();
    return true;
  };
  size_t at = 0;
  return literal(at, "wedge-shard-") && digits(at) && literal(at, "-of-") && digits(at) && literal(at, ".json") &&
         at == name.size();
}

std::vector<ManifestFile> findManifests(const std::vector<std::string>& dirs) {
  std::vector<ManifestFile> found;
  for (const std::string& dir : dirs) {
    if (!fs::is_directory(dir)) throw GlowError(dir + ": not a directory (glow wedge-merge takes wedge directories)");
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (name == "wedge.json" || isShardManifestName(name)) names.push_back(name);
    }
    std::sort(names.begin(), names.end());
    for (const std::string& name : names) {
      const std::string path = (fs::path(dir) / name).string();
      const Json j = parseJsonText(readTextFile(path), JsonSource{path});
      if (!j.is_object() || j.value("format", "") != kFormat || !j.contains("plan") || !j.contains("points"))
        throw GlowError(path + ": not a glow wedge manifest (expected \"format\": \"" + kFormat + "\")");
      if (j.value("version", 0) != kVersion)
        throw GlowError(path + ": wedge manifest version " + j.value("version", Json(0)).dump() +
                        ", this build reads version " + std::to_string(kVersion));
      found.push_back({path, dir, j});
    }
  }
  if (found.empty()) {
    std::string list;
    for (const std::string& d : dirs) list += (list.empty() ? "" : ", ") + d;
    throw GlowError("no wedge.json or wedge-shard-I-of-N.json in " + list + " (did any shard of the wedge run?)");
  }
  return found;
}

}  // namespace

MergedWedge mergeWedgeManifests(const std::vector<std::string>& dirs) {
  const std::vector<ManifestFile> manifests = findManifests(dirs);
  const Json& plan = manifests.front().json["plan"];
  for (const ManifestFile& m : manifests)
    if (m.json["plan"] != plan)
      throw GlowError(m.path + " belongs to a different wedge than " + manifests.front().path +
                      " (their plans differ: preset, --set edits, axes, resolution or samples)");
  const size_t count = plan.at("point_count").get<size_t>();
  std::map<size_t, std::pair<Json, std::string>> points;  // index -> (record, its directory)
  std::set<int> shardCounts;
  for (const ManifestFile& m : manifests) {
    const Json& shard = m.json["shard"];
    if (shard.value("count", 1) > 1) shardCounts.insert(shard.value("count", 1));
    for (const Json& p : m.json["points"]) {
      const size_t index = p.at("index").get<size_t>();
      if (index >= count) throw GlowError(m.path + ": point " + std::to_string(index) + " is beyond the wedge's " + std::to_string(count) + " points");
      const std::string file = (fs::path(m.dir) / p.at("file").get<std::string>()).string();
      if (!fs::is_regular_file(file)) continue;  // recorded, but its image is gone: reported as missing below
      points.emplace(index, std::make_pair(p, file));
    }
  }
  // Name every missing point, and which shard would have rendered it.
  const std::vector<std::string> axisLabel = [&] {
    std::vector<std::string> l;
    for (const Json& a : plan["axes"]) l.push_back(a["label"]);
    return l;
  }();
  std::string missing;
  size_t missingCount = 0;
  for (size_t i = 0; i < count; ++i) {
    if (points.count(i)) continue;
    if (++missingCount > 8) continue;
    // Its label, from the plan's axes (the same expansion the shards made).
    std::vector<WedgeAxis> axes;
    for (const Json& a : plan["axes"]) axes.push_back({a["pointer"], a["spec"], a["values"].get<std::vector<Json>>()});
    const WedgePoint point = expandWedge(axes, plan["combination"] == "zip" ? WedgeCombination::Zip : WedgeCombination::Product)[i];
    std::string shards;
    for (const int n : shardCounts) {
      const Shard shard{static_cast<int>(i % n), n};
      shards += std::string(shards.empty() ? "; " : ", or ") + "shard " + std::to_string(shard.index) + "/" +
                std::to_string(n) + " renders it (" + wedgeManifestFileName(shard) + ")";
    }
    missing += "\n  point " + std::to_string(i) + " (" + pointLabel(point, axisLabel) + "): " + wedgePointFileName(i) +
               " is missing" + shards;
  }
  if (missingCount > 0)
    throw GlowError("the wedge is incomplete: " + std::to_string(missingCount) + " of " + std::to_string(count) +
                    " points missing" + missing + (missingCount > 8 ? "\n  ..." : ""));
  MergedWedge merged;
  std::vector<Json> records;
  for (auto& [index, entry] : points) {
    records.push_back(entry.first);
    merged.sources.push_back(entry.second);
  }
  merged.manifest = wedgeManifestJson(plan, Shard{0, 1}, records);
  return merged;
}

namespace {

// A cell's label: "label=value" of every axis, one line each.
std::string cellLabel(const Json& plan, const std::vector<size_t>& coordinates) {
  std::string out;
  for (size_t a = 0; a < coordinates.size(); ++a) {
    const Json& axis = plan["axes"][a];
    out += (a ? "\n" : "") + axis["label"].get<std::string>() + "=" + formatWedgeValue(axis["values"][coordinates[a]]);
  }
  return out;
}

}  // namespace

ContactSheet wedgeContactSheetLayout(const Json& plan, const std::vector<WedgePoint>& points) {
  ContactSheet sheet;
  const Json& time = plan["time"];
  sheet.title = "glow wedge: " + plan.value("preset_name", std::string("preset")) + ", " +
                std::to_string(plan.value("point_count", size_t(0))) + " points, " +
                std::to_string(plan.value("width", 0)) + "x" + std::to_string(plan.value("height", 0)) + ", " +
                (time.is_number() ? "up to " + formatWedgeValue(time) + " s" : std::to_string(plan.value("spp", 0)) + " spp") +
                (plan["combination"] == "zip" ? ", zipped" : "");
  sheet.product = plan["combination"] != "zip";
  for (const Json& a : plan["axes"]) {
    ContactSheetAxis axis;
    axis.name = a["label"];
    axis.title = a["pointer"].get<std::string>() + " = " + a["spec"].get<std::string>();
    for (const Json& v : a["values"]) axis.valueLabels.push_back(formatWedgeValue(v));
    sheet.axes.push_back(axis);
  }
  for (const WedgePoint& p : points) sheet.cells.push_back({DisplayImage{}, cellLabel(plan, p.coordinates), p.coordinates});
  return sheet;
}

DisplayImage wedgeCellImage(const FilmBuffers& film, std::span<const float> denoised, double exposure) {
  const std::span<const float> rgb = denoised.empty() ? std::span<const float>(film.beauty) : denoised;
  std::vector<float> exposed(rgb.size());
  for (size_t i = 0; i < rgb.size(); ++i) exposed[i] = static_cast<float>(rgb[i] * exposure);
  return toneMapped(film, {1.0, "", "", exposed});
}

ContactSheet wedgeContactSheet(const Json& manifest, const std::vector<std::string>& files) {
  ContactSheet sheet = wedgeContactSheetLayout(manifest["plan"], {});
  const Json& points = manifest["points"];
  for (size_t i = 0; i < points.size(); ++i) {
    const ExrFilm exr = readExr(files.at(i));
    // The file's values are exposed already.
    const std::vector<size_t> coordinates = points[i]["coordinates"].get<std::vector<size_t>>();
    sheet.cells.push_back({wedgeCellImage(exr.film, exr.denoised, 1.0), cellLabel(manifest["plan"], coordinates), coordinates});
  }
  return sheet;
}

}  // namespace glow
