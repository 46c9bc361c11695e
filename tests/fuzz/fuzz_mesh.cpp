// One libFuzzer target per mesh reader, chosen at build time by GLOW_FUZZ_FORMAT (fuzz_obj,
// fuzz_off, fuzz_ply, fuzz_stl, fuzz_om): any bytes either become a valid mesh or a GlowError.
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  glow::fuzz::setUp();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (!glow::fuzz::meshReader(glow::MeshFormat::GLOW_FUZZ_FORMAT, std::string_view(reinterpret_cast<const char*>(data), size)))
    __builtin_trap();
  return 0;
}
