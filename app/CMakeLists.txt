add_executable(glow glow/main.cpp)
target_link_libraries(glow PRIVATE glow_engine CLI11::CLI11)
set_target_properties(glow PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
