# The lecture viewer: a GLFW window (src/platform/glfw_window.cpp, behind the same GlContext as the
# headless backends) and its event loop. Built only where GLFW was found (GIMBAL_HAVE_GLFW), so
# the rest builds and the headless path works without it.
add_library(gimbal_viewer STATIC
  ${CMAKE_SOURCE_DIR}/src/platform/glfw_window.cpp
  frame_clock.cpp
  ${CMAKE_SOURCE_DIR}/src/platform/x11_display_lost.cpp
  file_watch.cpp
  frame_target.cpp
  glfw_input.cpp
  model_watch.cpp
  render_size.cpp
  screenshot.cpp
  viewer.cpp
  window_recorder.cpp)
target_include_directories(gimbal_viewer PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(gimbal_viewer
  PUBLIC gimbal_app gimbal_platform gimbal_render gimbal_asset gimbal_record
  PRIVATE PkgConfig::GLFW gimbal_warnings)
# GLFW must not pull in a GL header: glad provides GL.
target_compile_definitions(gimbal_viewer PRIVATE GLFW_INCLUDE_NONE PUBLIC GIMBAL_HAVE_GLFW=1)
if(X11_FOUND)
  target_link_libraries(gimbal_viewer PRIVATE PkgConfig::X11)
  target_compile_definitions(gimbal_viewer PRIVATE GIMBAL_HAVE_X11=1)
endif()
# X11's headers define Complex, None, Success and Bool as macros: in a unity build
# (CMAKE_UNITY_BUILD, as .ci/sanitize uses) they would reach the files compiled after them.
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/platform/glfw_window.cpp
                            ${CMAKE_SOURCE_DIR}/src/platform/x11_display_lost.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
