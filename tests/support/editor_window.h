#pragma once
// The GUI tests' window: glow-editor under Xvfb at 1600x900, and its screenshots read back.
#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/run_command.h"

namespace glow::test {

struct Screenshot {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  const uint8_t* at(int x, int y) const { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
};

inline Screenshot readPng(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  Screenshot s;
  s.width = in->spec().width;
  s.height = in->spec().height;
  s.rgb.resize(static_cast<size_t>(s.width) * s.height * 3);
  in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, s.rgb.data());
  return s;
}

// glow-editor ARGS in a 1600x900 window on a fresh Xvfb display, without offering recovery files
// of other runs (the recovery tests start the editor themselves). Under the sanitizer build the
// editor runs without LeakSanitizer: Mesa's OpenGL and X11 keep allocations until exit that are
// not Glow's. Glow's own code is leak-checked by every other test. The editor renders at the
// priority of the other tests (--background-nice 0): ctest runs them beside it.
inline CommandResult runEditor(const std::string& args) {
  return runCommand("ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 xvfb-run -a -s '-screen 0 1600x900x24' " +
                    std::string(GLOW_EDITOR_PATH) + " --size 1600x900 --no-recovery --background-nice 0 " + args);
}

}  // namespace glow::test
