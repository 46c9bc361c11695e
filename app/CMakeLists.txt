file(GLOB GLOW_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glow/*.cpp)
add_executable(glow ${GLOW_CLI_SOURCES})
target_link_libraries(glow PRIVATE glow_engine CLI11::CLI11)
set_target_properties(glow PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
