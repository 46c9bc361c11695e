#pragma once
// Polls `done` until it holds or `seconds` pass: for tests of work on other threads (the live
// session, background exports), which never block their caller.
#include <chrono>
#include <thread>

namespace glow::test {

template <class F>
bool eventually(F done, double seconds = 120.0) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

}  // namespace glow::test
