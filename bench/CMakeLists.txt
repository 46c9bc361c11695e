find_package(benchmark REQUIRED)
file(GLOB GLOW_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${GLOW_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_definitions(${name} PRIVATE GLOW_SHARED_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/meshes"
                                             GLOW_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
                                             GLOW_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")  # the source's scenes, as in tests/
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # tests/support
  target_link_libraries(${name} PRIVATE glow_engine glow_ui_core benchmark::benchmark)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endforeach()
