find_package(GTest REQUIRED)
# Under the sanitizers the tests' own code is compiled without optimisation: it is most of the
# sanitizer build's compile time (gtest's assertions, instrumented) and little of the suite's run
# time, which the engine it calls (still -O1) and the programs it starts take (docs/testing.md
# "What CI runs": the asan build 1039 s -> 814 s with app/ at -O0 too).
if(GLOW_SANITIZE OR GLOW_TSAN)
  add_compile_options(-O0)
endif()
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
    GLOW_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources"
    GLOW_SHARED_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/meshes")
  target_link_libraries(glow_thread_tests PRIVATE glow_engine GTest::gtest_main)
  gtest_discover_tests(glow_thread_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)
  return()
endif()
file(GLOB_RECURSE GLOW_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# The GUI tests drive the real editor window: glow_gui_tests below.
list(FILTER GLOW_TEST_SOURCES EXCLUDE REGEX "/gui/")
# The editor's background export is one of the threaded parts (tests/threads), and autosave and
# recovery are tested without a window (tests/document); none of the three needs GL. The tests of
# the panels on headless ImGui (tests/ui/headless) link the whole editor library: their own binary.
list(FILTER GLOW_TEST_SOURCES EXCLUDE REGEX "/ui/headless/")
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
# OpenVDB to read the exported volumes back (the export itself loads the module).
target_link_libraries(glow_tests PRIVATE glow_engine glow_ui_core OpenMeshCore OpenImageIO::OpenImageIO OpenVDB::openvdb GTest::gtest_main)
glow_export_engine(glow_tests)
add_dependencies(glow_tests glow)
if(GLOW_BUILD_EDITOR)
  target_compile_definitions(glow_tests PRIVATE GLOW_EDITOR_PATH="$<TARGET_FILE:glow-editor>")
  add_dependencies(glow_tests glow-editor)
endif()
gtest_discover_tests(glow_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The tests of the real editor window under Xvfb (tests/gui) run one at a time among themselves
# (each starts an X server with `xvfb-run -a`, whose choice of a free display races with another
# starting at once) and beside the other tests. The editor they start renders at the other tests'
# priority (--background-nice 0): at its default nice 19 it got almost no CPU beside another
# test, and they had to run alone, with one of CI's two cores idle (docs/testing.md). Their COST
# starts them first on a fresh machine (ctest runs tests without a recorded time by descending
# COST, then in order): one after another on one core while the rest share the other, instead of
# one after another at the end with the other core idle.
if(GLOW_BUILD_EDITOR)
  file(GLOB GLOW_GUI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*_test.cpp)
  add_executable(glow_gui_tests ${GLOW_GUI_TEST_SOURCES})
  target_include_directories(glow_gui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(glow_gui_tests PRIVATE
    GLOW_SHARED_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/meshes"
    GLOW_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    GLOW_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources"
    GLOW_CLI_PATH="$<TARGET_FILE:glow>"
    GLOW_EDITOR_PATH="$<TARGET_FILE:glow-editor>")
  target_link_libraries(glow_gui_tests PRIVATE glow_engine OpenImageIO::OpenImageIO GTest::gtest_main)
  add_dependencies(glow_gui_tests glow glow-editor)
  gtest_discover_tests(glow_gui_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 RESOURCE_LOCK xvfb COST 100)
endif()

if(GLOW_BUILD_EDITOR)
  file(GLOB GLOW_UI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/headless/*_test.cpp)
  add_executable(glow_ui_tests ${GLOW_UI_TEST_SOURCES})
  target_include_directories(glow_ui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(glow_ui_tests PRIVATE GLOW_SHARED_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/meshes"
    GLOW_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
  target_link_libraries(glow_ui_tests PRIVATE glow_ui GTest::gtest_main)
  gtest_discover_tests(glow_ui_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

# The Python module's suite (tests/python), with Debian's pytest. In a sanitizer build the
# module is instrumented and the interpreter is not, so the sanitizer runtimes are preloaded,
# and leak detection is off: CPython keeps its interned objects alive at exit by design.
if(GLOW_BUILD_PYTHON)
  set(GLOW_PYTEST_ENV
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
    "GLOW_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "GLOW_CLI=$<TARGET_FILE:glow>"
    "PYTHONDONTWRITEBYTECODE=1")
  if(GLOW_SANITIZE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE GLOW_LIBASAN OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE GLOW_LIBUBSAN OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND GLOW_PYTEST_ENV "LD_PRELOAD=${GLOW_LIBASAN}:${GLOW_LIBUBSAN}"
         "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  add_test(NAME python.glow
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.glow PROPERTIES ENVIRONMENT "${GLOW_PYTEST_ENV}" TIMEOUT 600)
  add_dependencies(glow_tests glow_python)
endif()

# The Slurm scripts on a real one-node cluster on localhost (docs/farm.md).
add_test(NAME slurm.local_cluster COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm/test-local-cluster.sh ${PROJECT_BINARY_DIR})
set_tests_properties(slurm.local_cluster PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77 COST 40)  # started early too

# Issue 14: install into a staging prefix, build the .deb, and render from each with the build
# and the source hidden (tests/install/installed_render_test.sh). It needs root for a private
# mount namespace, as CI runs it; elsewhere it exits 77, which ctest reports as skipped (the
# reason is in its output).
add_test(NAME Install.InstalledGlowRendersWithBuildAndSourceHidden
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/installed_render_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(Install.InstalledGlowRendersWithBuildAndSourceHidden PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 COST 60)
