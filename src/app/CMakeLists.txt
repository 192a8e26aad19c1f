# Demo state, the command layer (keys and script lines become the same Commands), scripts and
# the command line. No GL.
add_library(gimbal_app STATIC
  # state/: what the demo shows, as plain data, and the motions that change it
  state/drag.cpp
  state/motion.cpp
  state/motion_types.cpp
  state/plot_history.cpp
  state/state.cpp
  # verbs/: the command layer: one table of verbs, the key table
  verbs/keymap.cpp
  verbs/pointer_map.cpp
  verbs/verb_args.cpp
  verbs/verb_table.cpp
  verbs/verbs_camera.cpp
  verbs/verbs_complex.cpp
  verbs/verbs_display.cpp
  verbs/verbs_forms.cpp
  verbs/verbs_motion.cpp
  verbs/verbs_orientation.cpp
  verbs/verbs_timeline.cpp
  # scenes/: scripts, lecture scenes and their timed playback
  scenes/animation.cpp
  scenes/lecture_scenes.cpp
  scenes/player.cpp
  scenes/script.cpp
  scenes/script_source.cpp
  # screen/: state -> what a frame shows: layout, HUD, plots, 3D stage
  screen/claims.cpp
  screen/frame_builder.cpp
  screen/grab_view.cpp
  screen/hud.cpp
  screen/hud_text.cpp
  screen/layout.cpp
  screen/lecture_geometry.cpp
  screen/plot_panel.cpp
  screen/scene_geometry.cpp
  screen/stage.cpp
  # session/: the command line, bundled data, and a session without the window
  session/cli.cpp
  session/batch_list.cpp
  session/data_paths.cpp
  session/session.cpp)
target_include_directories(gimbal_app PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(gimbal_app PUBLIC gimbal_core gimbal_text PRIVATE gimbal_warnings)
target_compile_definitions(gimbal_app PUBLIC GIMBAL_VERSION="${PROJECT_VERSION}"
                           PRIVATE GIMBAL_DATA_FROM_BIN="${GIMBAL_DATA_FROM_BIN}")
