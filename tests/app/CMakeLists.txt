# Command layer, scripts, command line and state dump: no GL.
add_executable(app_tests cli_test.cpp data_paths_test.cpp script_test.cpp
  claims_test.cpp drag_test.cpp scene_captions_test.cpp keymap_test.cpp layout_test.cpp motion_test.cpp
  player_session_test.cpp scenes_frames_test.cpp
  viewer_commands_test.cpp)
find_package(nlohmann_json 3 REQUIRED)  # scene_captions_test reads --print-state's JSON
target_link_libraries(app_tests PRIVATE gimbal_app gimbal_asset GTest::gtest_main nlohmann_json::nlohmann_json
  gimbal_warnings)
target_compile_definitions(app_tests PRIVATE GIMBAL_SCENES_DIR="${CMAKE_SOURCE_DIR}/assets/scenes"
  GIMBAL_GOLDEN_SCENES_DIR="${CMAKE_SOURCE_DIR}/tests/golden/scenes"
  GIMBAL_AIRCRAFT="${CMAKE_SOURCE_DIR}/assets/aircraft.glb"
  GIMBAL_DATA_FROM_BIN="${GIMBAL_DATA_FROM_BIN}")
gimbal_test_pch(app_tests)
gtest_discover_tests(app_tests TEST_PREFIX "app.")

# The real binary: example 3.1 through --print-state, in both frames.
add_test(NAME cli.print_state_example_3_1
         COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:gimbal-demo> -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/print_state_test.cmake)

# The real binary: the rate map at YXZ (0, 80, 0) and at lock, and the long way of interpolate.
add_test(NAME cli.print_state_rate_map_and_interpolation
         COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:gimbal-demo> -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/print_state_motion_test.cmake)

# README's command table against the verb table (and the target that rewrites it).
add_executable(readme_commands readme_commands.cpp)
target_link_libraries(readme_commands PRIVATE gimbal_app gimbal_warnings)
add_test(NAME app.readme_commands_up_to_date
         COMMAND readme_commands --check ${CMAKE_SOURCE_DIR}/README.md)
add_custom_target(update-readme-commands
                  COMMAND readme_commands --update ${CMAKE_SOURCE_DIR}/README.md
                  DEPENDS readme_commands COMMENT "Writing README's command table" VERBATIM)
add_test(NAME cli.commands_lists_every_verb
         COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:gimbal-demo> -DREADME=${CMAKE_SOURCE_DIR}/README.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/commands_listing_test.cmake)
# --help and README's "Command line" section name the same options (help_matches_readme.cmake).
add_test(NAME cli.help_matches_readme
         COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:gimbal-demo>
                 -DREADME=${CMAKE_SOURCE_DIR}/README.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/help_matches_readme.cmake)
# The lecture's second half: examples 6.1 and 3.1 (axis-angle) and section 5 through the binary.
add_test(NAME cli.second_half_examples
         COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:gimbal-demo> -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/second_half_test.cmake)

# --script -, <(...), a FIFO, an endless pipe and /dev/zero through the real binary.
add_test(NAME cli.script_from_stdin_and_pipes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/script_pipes.sh $<TARGET_FILE:gimbal-demo>)
set_tests_properties(cli.script_from_stdin_and_pipes PROPERTIES TIMEOUT 60)
# --headless --batch: a folder, a list, stdin, and each kind of bad list (needs a GL context).
add_test(NAME batch.lists_and_bad_input
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batch_test.sh $<TARGET_FILE:gimbal-demo>)
set_tests_properties(batch.lists_and_bad_input PROPERTIES LABELS batch TIMEOUT 240
                     SKIP_RETURN_CODE 77)
