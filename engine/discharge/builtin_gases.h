#pragma once
// resources/gases.json, compiled into the engine (CMake writes builtin_gases.cpp from it), so the
// gas library needs no file at run time: an installed, copied or packaged glow finds it anyway.
namespace glow {

const char* builtinGasesJson();

}  // namespace glow
