// Issue 14's command line, run as a user or a pipeline would: --version; --quiet, --verbose and
// --json on every subcommand; strands as OBJ and PLY curves; the preset's JSON Schema checked by
// an independent validator (Debian's python3-jsonschema) against the default preset and against
// presets that the reader rejects; "$schema" in a preset; export-vdb.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/atomic_file.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace glow {
namespace {

using test::kDefaultPreset;

// Runs a command with stdout and stderr apart (grouped, so runCommand's own 2>&1 does not send
// the command's stderr into stdout.txt).
struct Split {
  int exit_code;
  std::string out, err;
};
Split runSplit(const std::string& command, const test::TempDir& dir) {
  const auto r =
      test::runCommand("{ " + command + " > " + dir.file("stdout.txt") + " 2> " + dir.file("stderr.txt") + "; }");
  return {r.exit_code, readTextFile(dir.file("stdout.txt")), readTextFile(dir.file("stderr.txt"))};
}

// A small preset: the default scene at a thumbnail size with few strands.
std::string smallPreset(const test::TempDir& dir) {
  nlohmann::json j = nlohmann::json::parse(readTextFile(kDefaultPreset));
  j["render"]["width"] = 32;
  j["render"]["height"] = 18;
  j["render"]["spp"] = 2;
  for (auto& m : j["meshes"])
    if (m.contains("strands") && m["strands"].value("count", 0) > 0) m["strands"]["count"] = 20;
  std::ofstream(dir.file("small.json")) << j.dump(2);
  return dir.file("small.json");
}

TEST(HandoffCommands, VersionNamesTheBuild) {
  const auto glow = test::runCommand(test::cli() + " --version");
  EXPECT_EQ(glow.exit_code, 0) << glow.output;
  EXPECT_EQ(glow.output.rfind("glow 0.1.0\n", 0), 0u) << glow.output;
  EXPECT_NE(glow.output.find("Open Image Denoise: "), std::string::npos) << glow.output;
  EXPECT_NE(glow.output.find("OpenColorIO 2."), std::string::npos) << glow.output;
#ifdef GLOW_EDITOR_PATH
  const auto editor = test::runCommand(std::string(GLOW_EDITOR_PATH) + " --version");
  EXPECT_EQ(editor.exit_code, 0) << editor.output;
  EXPECT_EQ(editor.output.rfind("glow-editor 0.1.0\n", 0), 0u) << editor.output;
#endif
}

TEST(HandoffCommands, EverySubcommandHasQuietVerboseAndJson) {
  test::TempDir dir;
  const std::string preset = smallPreset(dir);
  const std::vector<std::pair<std::string, std::string>> commands = {
      {"strands", " strands " + preset + " -o " + dir.file("s.json")},
      {"solve", " solve " + preset + " -o " + dir.file("p.csv")},
      {"render", " render " + preset + " -o " + dir.file("r.exr") + " --png " + dir.file("r.png")},
      {"export-vdb", " export-vdb " + preset + " -o " + dir.file("g.vdb") + " --voxel 0.01"},
      {"wedge", " wedge " + preset + " --vary /discharge/alpha0=10,30 --spp 1 -o " + dir.file("wedge")},
      {"wedge-merge", " wedge-merge " + dir.file("wedge")},
      {"merge", " merge " + dir.file("tile0.exr") + " " + dir.file("tile1.exr") + " -o " + dir.file("merged.exr")},
      {"preset-reference", " preset-reference"},
      {"preset-schema", " preset-schema"},
  };
  for (int t = 0; t < 2; ++t)  // the tiles that `merge` merges
    ASSERT_EQ(runSplit(test::cli() + " render " + preset + " --tile " + std::to_string(t) + "/2 -o " +
                           dir.file("tile" + std::to_string(t) + ".exr") + " --quiet",
                       dir)
                  .exit_code,
              0);
  for (const auto& [name, args] : commands) {
    SCOPED_TRACE(name);
    const Split json = runSplit(test::cli() + args + " --json", dir);
    ASSERT_EQ(json.exit_code, 0) << json.err;
    const nlohmann::json summary = nlohmann::json::parse(json.out);  // stdout is one JSON object
    EXPECT_EQ(summary["command"], name);
    EXPECT_EQ(summary["ok"], true);
    EXPECT_GE(summary["seconds"].get<double>(), 0.0);
    ASSERT_TRUE(summary["files"].is_array());
    for (const auto& f : summary["files"]) EXPECT_TRUE(std::filesystem::exists(f["path"].get<std::string>())) << f;
    const Split quiet = runSplit(test::cli() + args + " --quiet", dir);
    ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
    EXPECT_EQ(quiet.err, "");
    if (name.rfind("preset-", 0) != 0) {
      EXPECT_EQ(quiet.out, "");  // the reference commands print their output
    }
    EXPECT_NE(runSplit(test::cli() + args + " --quiet --verbose", dir).exit_code, 0) << "they exclude each other";
  }
  const Split render = runSplit(test::cli() + " render " + preset + " -o " + dir.file("r.exr") + " --json --verbose", dir);
  ASSERT_EQ(render.exit_code, 0) << render.err;
  const nlohmann::json summary = nlohmann::json::parse(render.out);
  EXPECT_EQ(summary["samples_per_pixel"], 2);
  EXPECT_EQ(summary["samples"], 32 * 18 * 2);
  EXPECT_EQ(summary["files"][0]["kind"], "exr");
  EXPECT_TRUE(summary["solver"]["flags"].is_string());
  // 20 grown on each of the three meshes with strands, and the preset's one hand-drawn neon column.
  const nlohmann::json small = nlohmann::json::parse(readTextFile(preset));
  EXPECT_EQ(small["strands"].size(), 1u);
  EXPECT_EQ(summary["strands"], 3 * 20 + 1);
  EXPECT_NE(render.err.find("glow render: strands and discharge: "), std::string::npos) << render.err;
  // Stage times: each stage's part of the whole update, which also assembles the render scene.
  const nlohmann::json& stages = summary["stage_seconds"];
  double parts = 0.0;
  for (const char* stage : {"meshes", "surfaces", "materials", "environment", "strands", "discharge", "glow_light"}) {
    ASSERT_TRUE(stages[stage].is_number()) << stage << " " << stages;
    EXPECT_GE(stages[stage].get<double>(), 0.0) << stage;
    parts += stages[stage].get<double>();
  }
  EXPECT_GT(stages["discharge"].get<double>(), 0.0) << "61 strands were solved";
  EXPECT_LE(parts, stages["all"].get<double>() + 1e-6) << stages;
  EXPECT_LE(stages["all"].get<double>(), summary["seconds"].get<double>()) << summary;
  EXPECT_EQ(summary["denoise_seconds"], 0.0) << "not denoised";
  const Split solve = runSplit(test::cli() + " solve " + preset + " -o " + dir.file("p.csv") + " --json", dir);
  EXPECT_EQ(nlohmann::json::parse(solve.out)["solver"]["clamped"], false);
  // A failure at run time still ends in one JSON object, and the error on stderr.
  const Split failed = runSplit(test::cli() + " render " + dir.file("none.json") + " -o " + dir.file("x.exr") + " --json", dir);
  EXPECT_EQ(failed.exit_code, 1);
  const nlohmann::json error = nlohmann::json::parse(failed.out);
  EXPECT_EQ(error["ok"], false);
  EXPECT_EQ(error["command"], "render");
  EXPECT_NE(error["error"].get<std::string>().find("none.json"), std::string::npos) << error;
  EXPECT_NE(failed.err.find("glow: error: "), std::string::npos) << failed.err;
  // A malformed command line is the parser's (exit code 2, docs/cli.md): no run, so no summary.
  const Split bad = runSplit(test::cli() + " render " + preset + " --resolution 0x3 -o " + dir.file("x.exr") + " --json", dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.out, "");
  EXPECT_NE(bad.err.find("--resolution"), std::string::npos) << bad.err;
}

// Issue 14's output rules from the command line (io/atomic_file.h): each refused output is an
// error naming it, given before the work starts (the render below would print progress lines for
// a minute), and nothing is written: no file named "-", nothing through a link to a folder.
TEST(HandoffCommands, OutputsAreCheckedBeforeTheWork) {
  test::TempDir dir;
  const std::string preset = smallPreset(dir);
  std::ofstream(dir.file("target.exr")) << "keep";
  std::filesystem::create_directory(dir.file("folder"));
  std::filesystem::create_symlink(dir.file("folder"), dir.file("link.exr"));
  const std::string glow = "cd " + dir.path.string() + " && " + test::cli();
  const std::string render = glow + " render " + preset + " --spp 1048576 --time 60";
  const std::vector<std::pair<std::string, std::string>> refused = {
      {render + " -o -", "-: writing to standard output is not supported"},
      {render + " -o x.tif", "x.tif: -o: the format comes from the extension, which must be .exr or .png"},
      {render + " -o x.exr --png x.jpg", "x.jpg: --png: the format comes from the extension"},
      {render + " -o link.exr", "link.exr: it is a symbolic link to a directory"},
      {render + " -o no/such/x.exr", "the folder no/such does not exist"},
      {glow + " strands " + preset + " --format json -o /dev/stdout", "/dev/stdout: it is a system path"},
      {glow + " strands " + preset + " -o x.txt", "x.txt: -o (without --format): the format comes from the extension, which must be .json, .obj or .ply"},
      {glow + " strands " + preset + " -o x.obj --format ply", "the name says obj but --format says ply"},
      {glow + " strands " + preset + " -o x.json --heatmap h.png", "h.png: --heatmap: the format comes from the extension, which must be .ply"},
      {glow + " solve " + preset + " -o x.txt", "x.txt: the format comes from the extension, which must be .csv"},
      {glow + " export-vdb " + preset + " -o x.exr", "x.exr: the format comes from the extension, which must be .vdb"},
  };
  for (const auto& [command, message] : refused) {
    SCOPED_TRACE(command);
    const Split r = runSplit(command, dir);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("glow: error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find(" spp "), std::string::npos) << "rendering started before the output was checked: " << r.err;
  }
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir.path)) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"folder", "link.exr", "small.json", "stderr.txt", "stdout.txt", "target.exr"}));
  EXPECT_TRUE(std::filesystem::is_symlink(dir.file("link.exr")));
  EXPECT_TRUE(std::filesystem::is_empty(dir.file("folder")));
  EXPECT_EQ(readTextFile(dir.file("target.exr")), "keep");
}

TEST(HandoffCommands, StrandsAsObjAndPlyCurves) {
  test::TempDir dir;
  const std::string preset = smallPreset(dir);
  ASSERT_EQ(test::runCommand(test::cli() + " strands " + preset + " -o " + dir.file("s.json")).exit_code, 0);
  const auto json = nlohmann::json::parse(readTextFile(dir.file("s.json")))["strands"];
  const auto obj = test::runCommand(test::cli() + " strands " + preset + " -o " + dir.file("s.obj") + " --segments 8");
  ASSERT_EQ(obj.exit_code, 0) << obj.output;
  // OBJ: 9 points per strand joined by 8 two-point `l` records (what Blender 3.4's importer reads
  // as 8 edges; a longer `l` record it cuts to one edge), each strand a chain from its root to its
  // tip: N points, N - 1 edges.
  std::istringstream in(readTextFile(dir.file("s.obj")));
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<size_t, 2>> objEdges;
  for (std::string line; std::getline(in, line);) {
    std::istringstream l(line);
    std::string tag;
    l >> tag;
    if (tag == "v") {
      std::array<double, 3> p{};
      l >> p[0] >> p[1] >> p[2];
      v.push_back(p);
    } else if (tag == "l") {
      std::vector<size_t> indices;
      for (size_t k; l >> k;) indices.push_back(k);
      ASSERT_EQ(indices.size(), 2u) << line;
      objEdges.push_back({indices[0], indices[1]});
    }
  }
  ASSERT_EQ(v.size(), 9 * json.size());
  ASSERT_EQ(objEdges.size(), 8 * json.size());
  for (size_t i = 0; i < json.size(); ++i) {
    const size_t root = 9 * i + 1;  // OBJ counts from 1
    for (size_t k = 0; k < 8; ++k) {
      EXPECT_EQ(objEdges[8 * i + k][0], root + k) << "strand " << i << ", segment " << k;
      EXPECT_EQ(objEdges[8 * i + k][1], root + k + 1) << "strand " << i << ", segment " << k;
    }
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(v[root - 1][c], json[i]["points"][0][c].get<double>(), 1e-6);
      EXPECT_NEAR(v[root + 7][c], json[i]["points"][3][c].get<double>(), 1e-6);
    }
  }
  // PLY (by --format, whatever the name): per-vertex strand, mesh, root and u; an edge per segment.
  ASSERT_EQ(test::runCommand(test::cli() + " strands " + preset + " -o " + dir.file("s.txt") + " --format ply --segments 4").exit_code, 0);
  std::istringstream ply(readTextFile(dir.file("s.txt")));
  std::string line;
  size_t vertices = 0, edges = 0;
  std::vector<std::string> properties;
  while (std::getline(ply, line) && line != "end_header") {
    std::istringstream l(line);
    std::string a, b, c;
    l >> a >> b >> c;
    if (a == "element" && b == "vertex") vertices = std::stoul(c);
    if (a == "element" && b == "edge") edges = std::stoul(c);
    if (a == "property" && vertices && !edges) properties.push_back(c);
  }
  EXPECT_EQ(vertices, 5 * json.size());
  EXPECT_EQ(edges, 4 * json.size());
  EXPECT_EQ(properties, (std::vector<std::string>{"x", "y", "z", "strand", "mesh", "root", "u"}));
  for (size_t i = 0; i < vertices; ++i) {
    double x, y, z, u;
    long strand, mesh, root;
    ply >> x >> y >> z >> strand >> mesh >> root >> u;
    ASSERT_EQ(strand, long(i / 5));
    EXPECT_EQ(mesh, json[strand]["mesh"].get<long>());
    EXPECT_EQ(root, mesh >= 0 ? json[strand]["root"].get<long>() : -1);
    EXPECT_DOUBLE_EQ(u, double(i % 5) / 4.0);
  }
}

// The schema is checked by python3-jsonschema, independent of glow's reader: the default preset
// passes; an out-of-range value, an unknown key, a wrong enum and a wrong type each fail, as they
// do in the reader.
TEST(HandoffCommands, PresetSchemaValidatesWhatTheReaderAccepts) {
  test::TempDir dir;
  ASSERT_EQ(test::runCommand(test::cli() + " preset-schema > " + dir.file("schema.json")).exit_code, 0);
  const std::string validator =
      "/usr/bin/python3 -c 'import json, sys, jsonschema; "
      "jsonschema.Draft202012Validator.check_schema(json.load(open(sys.argv[1]))); "
      "jsonschema.validate(json.load(open(sys.argv[2])), json.load(open(sys.argv[1])), "
      "cls=jsonschema.Draft202012Validator)' " + dir.file("schema.json") + " ";
  const auto good = test::runCommand(validator + kDefaultPreset);
  ASSERT_EQ(good.exit_code, 0) << good.output;
  nlohmann::json preset = nlohmann::json::parse(readTextFile(kDefaultPreset));
  preset["$schema"] = "glow-preset-1.schema.json";
  auto check = [&](const nlohmann::json& p, const std::string& name) {
    std::ofstream(dir.file(name)) << p.dump();
    const auto schema = test::runCommand(validator + dir.file(name));
    const auto reader = test::runCommand(test::cli() + " strands " + dir.file(name) + " --count 1 -o " + dir.file("s.json"));
    EXPECT_EQ(schema.exit_code == 0, reader.exit_code == 0) << name << ": schema " << schema.output << " reader " << reader.output;
    return schema.exit_code == 0;
  };
  EXPECT_TRUE(check(preset, "with_schema_key.json")) << "\"$schema\" is accepted by both";
  nlohmann::json p = preset;
  p["render"]["spp"] = 0;
  EXPECT_FALSE(check(p, "range.json"));
  p = preset;
  p["camera"]["fov"] = 40;
  EXPECT_FALSE(check(p, "unknown.json"));
  p = preset;
  p["discharge"]["gas"] = "unobtainium";
  EXPECT_FALSE(check(p, "gas.json"));
  p = preset;
  p["meshes"][0]["material"] = {{"type", "conductor"}, {"metal", "brass"}};
  EXPECT_FALSE(check(p, "metal.json"));
  p = preset;
  p["meshes"][0]["source"] = {{"procedural", "gear"}, {"teeth", "many"}};
  EXPECT_FALSE(check(p, "type.json"));
  p = preset;
  p["meshes"][0]["source"] = {{"procedural", "gear"}, {"teeth", 9}};
  EXPECT_TRUE(check(p, "kind.json"));
}

}  // namespace
}  // namespace glow
