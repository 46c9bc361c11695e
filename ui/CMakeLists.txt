# glow_ui_core: the editor's logic that needs no window (the document and its undo, the recovery file, the look-dev
# defaults, the drag pacing, the display transform, the export job, the script's parser); unit
# tested without a display. glow_ui: ImGui panels, the viewport and its OpenGL proxy, the
# editor's main loop.
set(GLOW_UI_CORE_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/document/scene_document.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/document/look_dev_defaults.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/document/recovery.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/editor/export_job.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/script/script_parser.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/viewport/display_image.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/viewport/drag_pacer.cpp)
add_library(glow_ui_core STATIC ${GLOW_UI_CORE_SOURCES})
target_include_directories(glow_ui_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glow_ui_core PUBLIC glow_engine)

if(NOT GLOW_BUILD_EDITOR)
  return()
endif()
file(GLOB_RECURSE GLOW_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM GLOW_UI_SOURCES ${GLOW_UI_CORE_SOURCES})
find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(glow_ui STATIC ${GLOW_UI_SOURCES})
target_link_libraries(glow_ui PUBLIC glow_ui_core glfw OpenGL::GL PkgConfig::IMGUI ${CMAKE_DL_LIBS})
