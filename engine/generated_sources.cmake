# Generated sources of the engine: what this build is (core/build_config.h) and the gas data
# compiled in (discharge/builtin_gases.cpp), so no run-time path points into the source tree.
# Included by engine/CMakeLists.txt and by the fuzzers' own engine build (tests/fuzz).
function(glow_generate_engine_sources dir)
  if(GLOW_SANITIZE)
    set(GLOW_SANITIZE_VALUE 1)
  else()
    set(GLOW_SANITIZE_VALUE 0)
  endif()
  configure_file(${PROJECT_SOURCE_DIR}/engine/core/build_config.h.in ${dir}/core/build_config.h @ONLY)
  file(READ ${PROJECT_SOURCE_DIR}/resources/gases.json GLOW_GASES_JSON)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/gases.json)
  configure_file(${PROJECT_SOURCE_DIR}/engine/discharge/builtin_gases.cpp.in ${dir}/discharge/builtin_gases.cpp @ONLY)
endfunction()
