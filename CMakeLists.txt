cmake_minimum_required(VERSION 3.20)
project(glow VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GLOW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GLOW_BUILD_EDITOR "Build the glow-editor GUI (GLFW, OpenGL, ImGui)" ON)
option(GLOW_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GLOW_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(GLOW_WITH_OIDN "Use Intel Open Image Denoise when the build finds it" OFF)
option(GLOW_BUILD_PYTHON "Build the glow Python module (pybind11) and its pytest suite" ON)

add_compile_options(-Wall -Wextra)
# GCC 12 reports false -Wrestrict positives inside libstdc++ for "literal" + std::string at -O3
# (GCC bug 105329); the warning is about the library, not our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(GLOW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(TBB REQUIRED)
find_package(embree 3 REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
include(GNUInstallDirs)
# The Python module links the static engine into a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(GLOW_BUILD_PYTHON)
  # Debian's python3, whose numpy, pytest and matplotlib the module and its tests use, rather
  # than whichever python3 comes first on PATH (a pyenv shim, say).
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG REQUIRED)
  # Where Debian's python3 looks for modules under the install prefix.
  if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    set(GLOW_PYTHON_INSTALL_DIR_DEFAULT lib/python3/dist-packages)
  else()
    set(GLOW_PYTHON_INSTALL_DIR_DEFAULT lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
  endif()
  set(GLOW_PYTHON_INSTALL_DIR ${GLOW_PYTHON_INSTALL_DIR_DEFAULT} CACHE PATH "Install directory of the glow module")
endif()

enable_testing()
add_subdirectory(engine)
if(GLOW_BUILD_EDITOR)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(GLOW_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(GLOW_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# `cmake --install build/release [--prefix P]`: glow, glow-editor, the Python module and the
# resources (share/glow, found at run time when this source tree is gone: core/resources.h).
install(FILES resources/default.json resources/gases.json DESTINATION ${CMAKE_INSTALL_DATADIR}/glow)
