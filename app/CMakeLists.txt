# The command line's code (CLI11's, mostly) without optimisation under the sanitizers, as the
# tests' (tests/CMakeLists.txt): a quarter less compile time; what the commands run is the engine's.
if(GLOW_SANITIZE)
  add_compile_options(-O0)
endif()
file(GLOB GLOW_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glow/*.cpp)
add_executable(glow ${GLOW_CLI_SOURCES})
target_include_directories(glow PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glow PRIVATE glow_engine CLI11::CLI11)
glow_export_engine(glow)  # glow export-vdb loads the OpenVDB module (engine/CMakeLists.txt)
set_target_properties(glow PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

if(GLOW_BUILD_EDITOR)
  add_executable(glow-editor glow-editor/main.cpp)
  target_include_directories(glow-editor PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(glow-editor PRIVATE glow_ui CLI11::CLI11)
  set_target_properties(glow-editor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

install(TARGETS glow RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(GLOW_BUILD_EDITOR)
  install(TARGETS glow-editor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# `import glow` (python/glow_module.cpp), built into build/<config>/python.
if(GLOW_BUILD_PYTHON)
  # NO_EXTRAS: no link-time optimisation of the whole static engine into the module.
  pybind11_add_module(glow_python MODULE NO_EXTRAS python/glow_module.cpp)
  target_link_libraries(glow_python PRIVATE glow_engine)
  set_target_properties(glow_python PROPERTIES OUTPUT_NAME glow LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
  install(TARGETS glow_python LIBRARY DESTINATION ${GLOW_PYTHON_INSTALL_DIR})
endif()
