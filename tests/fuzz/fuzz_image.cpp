// libFuzzer target of the scene image readers (fuzz_targets.h: imageReader).
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  glow::fuzz::setUp();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (!glow::fuzz::imageReader(std::string_view(reinterpret_cast<const char*>(data), size))) __builtin_trap();
  return 0;
}
