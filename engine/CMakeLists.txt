# glow_engine: every algorithm of the product. Links no GL, GLFW or ImGui (the brief).
file(GLOB_RECURSE GLOW_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The OpenVDB export is a library of its own (glow_vdb below): only `glow export-vdb` and its test
# need it, OpenVDB's headers make it the slowest file to compile by far (3 min under ASan), and a
# program that does not write volumes should not load OpenVDB's libraries at start-up.
list(FILTER GLOW_ENGINE_SOURCES EXCLUDE REGEX "/io/vdb_export\\.cpp$")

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

add_library(glow_vdb STATIC io/vdb_export.cpp)
target_link_libraries(glow_vdb PUBLIC glow_engine OpenVDB::openvdb)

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
