find_package(GTest REQUIRED)
# CONFIG: OpenVDB's module path (CMakeLists.txt) has a FindOpenEXR.cmake of its own.
find_package(OpenEXR 3 CONFIG REQUIRED)
include(GoogleTest)
# ThreadSanitizer (scripts/build.sh tsan): only the tests of the threads Glow starts, the live
# session, the renderer's cancel and signal flags and the editor's export, with TBB on one thread
# (threads/tsan_one_tbb_thread.cpp says why; docs/testing.md "ThreadSanitizer"): the engine and
# four files, so the build fits CI's time.
if(GLOW_TSAN)
  add_executable(glow_thread_tests threads/threaded_parts_test.cpp threads/tsan_one_tbb_thread.cpp
                 pipeline/stage_cache_test.cpp ${PROJECT_SOURCE_DIR}/ui/editor/export_job.cpp)
  target_include_directories(glow_thread_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/ui)
  target_compile_definitions(glow_thread_tests PRIVATE GLOW_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    GLOW_SHARED_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/meshes")
  target_link_libraries(glow_thread_tests PRIVATE glow_engine GTest::gtest_main)
  gtest_discover_tests(glow_thread_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)
  return()
endif()
file(GLOB_RECURSE GLOW_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# The GUI test drives the real editor window; it exists when the editor is built.
if(NOT GLOW_BUILD_EDITOR)
  list(FILTER GLOW_TEST_SOURCES EXCLUDE REGEX "/gui/")
endif()
# The editor's background export is one of the threaded parts (tests/threads), and autosave and
# recovery are tested without a window (tests/document); none of the three needs GL.
add_executable(glow_tests ${GLOW_TEST_SOURCES})  # the editor's window-free logic comes from glow_ui_core
target_include_directories(glow_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/ui)
target_compile_definitions(glow_tests PRIVATE
  GLOW_SHARED_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/meshes"
  GLOW_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  GLOW_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources"
  GLOW_CLI_PATH="$<TARGET_FILE:glow>")
# OpenMesh: the independent reader the project's own mesh readers are checked against.
# GCC 12 warns inside OpenMesh's own property containers (-Wmaybe-uninitialized, a false positive
# of the ASan build's inlining); our code in that file is checked by every other warning.
set_source_files_properties(io/mesh_readers_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
target_link_libraries(glow_tests PRIVATE glow_engine glow_ui_core OpenMeshCore OpenEXR::OpenEXR GTest::gtest_main)
add_dependencies(glow_tests glow)
if(GLOW_BUILD_EDITOR)
  target_compile_definitions(glow_tests PRIVATE GLOW_EDITOR_PATH="$<TARGET_FILE:glow-editor>")
  add_dependencies(glow_tests glow-editor)
endif()
gtest_discover_tests(glow_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Issue 14: install into a staging prefix, build the .deb, and render from each with the build
# and the source hidden (tests/install/installed_render_test.sh). It needs root for a private
# mount namespace, as CI runs it; elsewhere it exits 77, which ctest reports as skipped (the
# reason is in its output). Release only: it checks the install rules and relocation, which do
# not depend on the sanitizers, and the render it does is covered under ASan by the rest.
if(NOT GLOW_SANITIZE)
  add_test(NAME Install.InstalledGlowRendersWithBuildAndSourceHidden
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/installed_render_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(Install.InstalledGlowRendersWithBuildAndSourceHidden PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
