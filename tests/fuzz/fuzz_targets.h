#pragma once
// What each libFuzzer target checks, one function a target (docs/testing.md "Fuzzing"). The
// fuzzers (fuzz_*.cpp) trap when one returns false; the suite (tests/io/fuzz_corpus_test.cpp)
// runs every seed and every crash regression of tests/fuzz through the same functions, so a
// crash the fuzzers found stays fixed in every build.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <unistd.h>
#include <string>
#include <string_view>

#include "core/error.h"
#include "discharge/glow_field.h"
#include "io/mesh_readers/mesh_readers.h"
#include "io/preset.h"
#include "render/image_input.h"
#include "strands/sharpness.h"
#include "strands/strand_set.h"

namespace glow::fuzz {

// A small memory budget, so the counts the readers refuse are refused quickly.
inline void setUp() { setenv("GLOW_MEMORY_LIMIT", "256M", 1); }

// What every reader promises for a mesh it returns: finite positions, indices in range.
inline bool validMesh(const TriangleMesh& mesh) {
  for (const Vec3& p : mesh.positions)
    if (!isFinite(p)) return false;
  for (const auto& t : mesh.triangles)
    for (uint32_t v : t)
      if (v >= mesh.positions.size()) return false;
  return true;
}

// Any bytes: a valid mesh or a GlowError.
inline bool meshReader(MeshFormat format, std::string_view bytes) {
  try {
    return validMesh(parseMesh(format, bytes, "fuzz"));
  } catch (const GlowError&) {
    return true;
  }
}

// Any text: a Scene or a GlowError; and a Scene saves to text that loads back to the same text.
inline bool presetLoader(std::string_view bytes) {
  Scene scene;
  try {
    scene = parsePreset(std::string(bytes), "fuzz.json", "/nonexistent");
  } catch (const GlowError&) {
    return true;
  }
  const std::string saved = presetToText(scene);
  try {
    return presetToText(parsePreset(saved, "saved.json", "/nonexistent")) == saved;
  } catch (const GlowError&) {
    return false;  // what the writer wrote, the reader must read
  }
}

// The strands and solve stages on small meshes (MODEL.md sections 1-3). The first 8 bytes choose
// the settings; the rest is an OBJ mesh of at most 64 vertices. The strands start on the mesh
// and every solved power is finite and non-negative.
inline bool strandsAndSolve(std::string_view bytes) {
  if (bytes.size() < 8 || bytes.size() > 4096) return true;
  const auto byte = [&](size_t i) { return static_cast<uint8_t>(bytes[i]); };
  StrandSettings strands;
  strands.count = byte(0) % 17;
  strands.threshold = byte(1) / 32.0;
  strands.length = 0.01 + byte(2) / 64.0;
  strands.control_jitter = strands.end_jitter = byte(3) / 128.0;
  strands.length_jitter = (byte(3) % 100) / 101.0;
  strands.seed = byte(4);
  DischargeSettings discharge;
  const Integrator integrators[] = {Integrator::ForwardEuler, Integrator::Midpoint, Integrator::RK4,
                                    Integrator::DormandPrince45, Integrator::Exponential};
  discharge.solver.integrator = integrators[byte(5) % 5];
  discharge.solver.steps = 1 + byte(6) % 64;
  discharge.solver.policy = byte(7) & 1 ? StabilityPolicy::Raw : StabilityPolicy::Default;
  discharge.solver.mode = byte(7) & 2 ? EvaluationMode::PointWise : EvaluationMode::Cached;
  TriangleMesh mesh;
  try {
    mesh = parseObj(bytes.substr(8), "fuzz.obj");
  } catch (const GlowError&) {
    return true;
  }
  if (mesh.positions.size() > 64) return true;
  if (!validMesh(mesh)) return false;
  try {
    const SurfaceSharpness sharpness = computeSharpness(mesh);
    std::vector<std::string> messages;
    const std::vector<Strand> set = generateMeshStrands(mesh, sharpness, strands, 0, messages);
    std::vector<GlowStrandInput> inputs;
    for (const Strand& s : set) {
      if (s.root >= mesh.positions.size() || s.curve.p[0] != mesh.positions[s.root]) return false;
      inputs.push_back({s.curve, discharge});
    }
    const GlowField field(inputs);
    for (size_t i = 0; i < field.strandCount(); ++i) {
      const double p = field.strand(i).power();
      if (!std::isfinite(p) || p < 0.0) return false;
    }
  } catch (const GlowError&) {
  }
  return true;
}

// Any bytes as a scene image (render/image_input.h): an image whose pixels match its size, or a
// GlowError. The Radiance reader is glow's own and the PNG one drives libpng; an input with the
// OpenEXR signature is left to OpenEXR's own fuzzing (a crash inside the system's OpenEXR is
// not a finding about glow, and would make CI's fuzzing flaky).
inline bool imageReader(std::string_view bytes) {
  if (bytes.substr(0, 4) == std::string_view("\x76\x2f\x31\x01", 4)) return true;
  static const std::string path = "/tmp/glow_fuzz_image_" + std::to_string(::getpid());
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  try {
    const InputImage image = readImageFile(path);
    return image.width > 0 && image.height > 0 && image.rgb.size() == 3 * static_cast<size_t>(image.width) * image.height;
  } catch (const GlowError&) {
    return true;
  }
}

}  // namespace glow::fuzz
