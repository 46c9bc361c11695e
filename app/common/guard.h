#pragma once
// The top-level guard of every executable (issue 16): whatever escapes the program becomes one
// line on standard error and exit code 1, never an abort and a core dump. A GlowError is the
// expected kind ("glow: error: <path>: <reason>"); anything else is reported as an internal
// error with what it says; a signal (core/interrupt.h) ends the process by that signal after the
// write paths have removed their temporary files.
#include <exception>
#include <iostream>
#include <new>
#include <string>

#include "core/error.h"
#include "core/interrupt.h"

namespace glow::app {

// One line, whatever the message holds.
inline std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

// Prints the exception in flight as `program: error: ...` and returns the exit code.
inline int reportException(const char* program) {
  try {
    throw;
  } catch (const Interrupted& e) {
    std::cerr << program << ": " << e.what() << "; nothing was replaced\n";
    exitBySignal(e.signal());
  } catch (const GlowError& e) {
    std::cerr << program << ": error: " << oneLine(e.what()) << "\n";
  } catch (const std::bad_alloc&) {
    std::cerr << program << ": error: out of memory (the memory budget, GLOW_MEMORY_LIMIT, allows more than "
              << "this machine can give; docs/preset.md \"Files and limits\")\n";
  } catch (const std::exception& e) {
    std::cerr << program << ": error: internal error: " << oneLine(e.what()) << "\n";
  } catch (...) {
    std::cerr << program << ": error: internal error: an unknown exception\n";
  }
  return 1;
}

// For an exception that escapes a thread (std::terminate): the same line, then exit code 1.
inline const char*& terminatingProgram() {
  static const char* name = "glow";
  return name;
}
inline void installTerminateHandler(const char* program) {
  terminatingProgram() = program;
  std::set_terminate([] {
    if (std::current_exception()) reportException(terminatingProgram());
    else std::cerr << terminatingProgram() << ": error: internal error: std::terminate without an exception\n";
    std::_Exit(1);
  });
}

// Runs the program's body under the guard.
template <class Body>
int runGuarded(const char* program, Body&& body) {
  installTerminateHandler(program);
  int code = 1;
  try {
    code = body();
  } catch (...) {
    return reportException(program);
  }
  // A signal that came after the last check (the last output was already in place): the outputs
  // are whole, and the process still ends by the signal, as it was asked to.
  if (const int signal = pendingInterrupt()) {
    std::cerr << program << ": " << Interrupted(signal).what() << " after its outputs were written\n";
    exitBySignal(signal);
  }
  return code;
}

}  // namespace glow::app
