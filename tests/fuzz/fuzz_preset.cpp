// libFuzzer target of the preset loader (fuzz_targets.h: presetLoader).
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  glow::fuzz::setUp();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (!glow::fuzz::presetLoader(std::string_view(reinterpret_cast<const char*>(data), size))) __builtin_trap();
  return 0;
}
