# Demo state, the command layer (keys and script lines become the same Commands), scripts and
# the command line. No GL.
add_library(gimbal_app STATIC
  animation.cpp
  cli.cpp
  data_paths.cpp
  hud.cpp
  hud_text.cpp
  keymap.cpp
  motion.cpp
  motion_types.cpp
  player.cpp
  plot_history.cpp
  plot_panel.cpp
  scene_geometry.cpp
  frame_builder.cpp
  layout.cpp
  lecture_geometry.cpp
  lecture_scenes.cpp
  script.cpp
  script_source.cpp
  session.cpp
  stage.cpp
  state.cpp
  verb_args.cpp
  verb_table.cpp
  verbs_camera.cpp
  verbs_complex.cpp
  verbs_display.cpp
  verbs_forms.cpp
  verbs_motion.cpp
  verbs_orientation.cpp
  verbs_timeline.cpp)
target_include_directories(gimbal_app PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(gimbal_app PUBLIC gimbal_core gimbal_text PRIVATE gimbal_warnings)
target_compile_definitions(gimbal_app PUBLIC GIMBAL_VERSION="${PROJECT_VERSION}"
                           PRIVATE GIMBAL_DATA_FROM_BIN="${GIMBAL_DATA_FROM_BIN}")
