# Demo state, the command layer (keys and script lines become the same Commands), scripts and
# the command line. No GL.
add_library(gimbal_app STATIC
  cli.cpp
  commands.cpp
  data_paths.cpp
  hud.cpp
  keymap.cpp
  player.cpp
  scene_builder.cpp
  scenes.cpp
  script.cpp
  session.cpp
  state.cpp)
target_include_directories(gimbal_app PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(gimbal_app PUBLIC gimbal_core PRIVATE gimbal_warnings)
target_compile_definitions(gimbal_app PUBLIC GIMBAL_VERSION="${PROJECT_VERSION}"
                           PRIVATE GIMBAL_DATA_FROM_BIN="${GIMBAL_DATA_FROM_BIN}")
