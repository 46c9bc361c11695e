# glow_engine: every algorithm of the product. Links no GL, GLFW or ImGui (the brief).
file(GLOB_RECURSE GLOW_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(glow_engine STATIC ${GLOW_ENGINE_SOURCES})
target_include_directories(glow_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(glow_engine PUBLIC
  GLOW_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources"
  GLOW_INSTALLED_RESOURCE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/glow"
  _USE_MATH_DEFINES GLM_FORCE_XYZW_ONLY)
target_link_libraries(glow_engine PUBLIC
  glm::glm TBB::tbb embree OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json
  Threads::Threads)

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
