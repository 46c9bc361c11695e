# glow_engine: every algorithm of the product. Links no GL, GLFW or ImGui (the brief).
file(GLOB_RECURSE GLOW_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The OpenVDB half of the volume export is a module of its own (glow_vdb below).
list(FILTER GLOW_ENGINE_SOURCES EXCLUDE REGEX "/io/vdb_grids\\.cpp$")

# Generated sources (generated_sources.cmake): core/build_config.h and the compiled-in gas data.
include(${CMAKE_CURRENT_SOURCE_DIR}/generated_sources.cmake)
set(GLOW_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
glow_generate_engine_sources(${GLOW_GENERATED_DIR})

add_library(glow_engine STATIC ${GLOW_ENGINE_SOURCES} ${GLOW_GENERATED_DIR}/discharge/builtin_gases.cpp)
target_include_directories(glow_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${GLOW_GENERATED_DIR})
target_compile_definitions(glow_engine PUBLIC _USE_MATH_DEFINES GLM_FORCE_XYZW_ONLY)
# Images through OpenEXR, libpng and FreeType directly, not OpenImageIO, whose shared library
# loads 260 others (OpenCV, GDAL, FFmpeg...) into every process at start-up (issue 15).
target_link_libraries(glow_engine PUBLIC
  glm::glm TBB::tbb embree OpenEXR::OpenEXR PNG::PNG Freetype::Freetype nlohmann_json::nlohmann_json
  PkgConfig::OCIO Threads::Threads)

# The denoiser's hot loops are vectorised, and where a buffer's address falls decides which pixels
# the vector body takes and which the scalar loop around it: with fused multiply-adds contracted
# in one and not the other, the same film denoised differently in two processes (one pixel in
# 10^-4 at 48x27, FinalRender.TheCliAndTheEditorsExportSampleAdaptivelyTheSame). Without
# contraction every path rounds each operation alike, so the image does not depend on the heap.
file(GLOB GLOW_DENOISER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/render/denoiser/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/render/denoiser.cpp)
set_source_files_properties(${GLOW_DENOISER_SOURCES} PROPERTIES COMPILE_OPTIONS -ffp-contract=off SKIP_UNITY_BUILD_INCLUSION ON)

# The OpenVDB grids of `glow export-vdb` (io/vdb_grids.h): a module that io/vdb_export.cpp loads on
# the first export, from lib/glow/ beside the executable (build/<config>/lib/glow/) or above it
# (<prefix>/lib/glow/), so that no other command loads OpenVDB's libraries (60 ms of every start,
# issue 15). It does not link the engine: it calls the one in the executable, which exports its
# symbols (glow_export_engine), so the interrupt flags and the rest of the engine's state are one.
add_library(glow_vdb MODULE io/vdb_grids.cpp)
target_include_directories(glow_vdb PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(glow_vdb PRIVATE _USE_MATH_DEFINES GLM_FORCE_XYZW_ONLY)
target_link_libraries(glow_vdb PRIVATE OpenVDB::openvdb glm::glm TBB::tbb)
# Under the sanitizers the module compiles without optimisation: OpenVDB's templates made it the
# sanitizer build's longest file (106 s at -O1, 58 s at -O0, docs/testing.md "What CI runs"),
# and the volume export tests spend their time in the engine, not here.
if(GLOW_SANITIZE OR GLOW_TSAN)
  target_compile_options(glow_vdb PRIVATE -O0)
endif()
set_target_properties(glow_vdb PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/glow)
install(TARGETS glow_vdb LIBRARY DESTINATION lib/glow)
# An executable that exports the vdb (glow, the tests) exports its engine symbols to the module
# and builds it with itself.
function(glow_export_engine target)
  set_target_properties(${target} PROPERTIES ENABLE_EXPORTS ON)
  add_dependencies(${target} glow_vdb)
endfunction()

# Optional Intel Open Image Denoise (render/oidn_denoiser.h): off by default, and a warning, not
# an error, when asked for and absent (Debian 12 does not package it).
if(GLOW_WITH_OIDN)
  find_package(OpenImageDenoise QUIET)
  if(OpenImageDenoise_FOUND)
    message(STATUS "Open Image Denoise ${OpenImageDenoise_VERSION}: render.denoiser \"oidn\" available")
    target_compile_definitions(glow_engine PUBLIC GLOW_HAVE_OIDN=1)
    target_link_libraries(glow_engine PUBLIC OpenImageDenoise)
  else()
    message(WARNING "GLOW_WITH_OIDN=ON but Open Image Denoise was not found: building with the built-in denoiser only")
  endif()
endif()

# The build tree mirrors the installed layout (core/resources.h): build/<config>/share/glow/.
set(GLOW_RESOURCE_FILES default.json new_scene.json gases.json)
set(GLOW_BUILD_RESOURCES)
foreach(f ${GLOW_RESOURCE_FILES})
  add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/share/glow/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/resources/${f} ${PROJECT_BINARY_DIR}/share/glow/${f}
    DEPENDS ${PROJECT_SOURCE_DIR}/resources/${f})
  list(APPEND GLOW_BUILD_RESOURCES ${PROJECT_BINARY_DIR}/share/glow/${f})
endforeach()
add_custom_target(glow_resources ALL DEPENDS ${GLOW_BUILD_RESOURCES})
add_dependencies(glow_engine glow_resources)
install(FILES ${GLOW_BUILD_RESOURCES} DESTINATION ${CMAKE_INSTALL_DATADIR}/glow)
