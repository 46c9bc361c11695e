# libFuzzer targets (docs/testing.md "Fuzzing"): Debian's clang 14 with libFuzzer from
# libclang-rt-14-dev, under ASan + UBSan. Configured on its own (scripts/build.sh fuzz); builds
# only the engine folders the targets reach (no renderer, so no Embree or OpenImageIO).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "GLOW_BUILD_FUZZERS needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++")
endif()
set(GLOW_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
file(GLOB GLOW_FUZZ_ENGINE_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/engine/core/*.cpp ${PROJECT_SOURCE_DIR}/engine/io/*.cpp
  ${PROJECT_SOURCE_DIR}/engine/io/mesh_readers/*.cpp ${PROJECT_SOURCE_DIR}/engine/scene/*.cpp
  ${PROJECT_SOURCE_DIR}/engine/strands/*.cpp ${PROJECT_SOURCE_DIR}/engine/discharge/*.cpp)
# Not reached by the targets, and they need OpenVDB and the build's versions: the VDB export
# and the --version text.
list(FILTER GLOW_FUZZ_ENGINE_SOURCES EXCLUDE REGEX "/(io/vdb_export|io/vdb_grids|core/build_info)\\.cpp$")
# The scene image readers (fuzz_image) and what they use.
list(APPEND GLOW_FUZZ_ENGINE_SOURCES ${PROJECT_SOURCE_DIR}/engine/render/image_input.cpp ${PROJECT_SOURCE_DIR}/engine/render/png_file.cpp)
include(${PROJECT_SOURCE_DIR}/engine/generated_sources.cmake)
glow_generate_engine_sources(${CMAKE_CURRENT_BINARY_DIR}/generated)
add_library(glow_fuzz_engine STATIC ${GLOW_FUZZ_ENGINE_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/generated/discharge/builtin_gases.cpp)
target_include_directories(glow_fuzz_engine PUBLIC ${PROJECT_SOURCE_DIR}/engine PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(glow_fuzz_engine PUBLIC
  GLOW_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources" _USE_MATH_DEFINES GLM_FORCE_XYZW_ONLY)
target_compile_options(glow_fuzz_engine PUBLIC ${GLOW_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
target_link_libraries(glow_fuzz_engine PUBLIC glm::glm TBB::tbb nlohmann_json::nlohmann_json OpenEXR::OpenEXR PNG::PNG Threads::Threads)

function(glow_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE glow_fuzz_engine)
  target_link_options(${name} PRIVATE ${GLOW_FUZZ_FLAGS} -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endfunction()

glow_fuzzer(fuzz_preset fuzz_preset.cpp)
glow_fuzzer(fuzz_pipeline fuzz_pipeline.cpp)
glow_fuzzer(fuzz_image fuzz_image.cpp)
foreach(format Obj Off Ply Stl Om)
  string(TOLOWER ${format} lower)
  glow_fuzzer(fuzz_${lower} fuzz_mesh.cpp)
  target_compile_definitions(fuzz_${lower} PRIVATE GLOW_FUZZ_FORMAT=${format})
endforeach()
