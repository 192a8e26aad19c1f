# Recording. record_tests needs no GL: scene time, the window recorder's timing, the
# GIF palette, the sinks (video ones where the build has FFmpeg) and the command line. The shell
# tests run the real binary: an MP4 checked with ffprobe and against the --out image, the other
# formats, Ctrl-C and a full file system leaving no file.
add_executable(record_tests scene_clock_test.cpp timed_recorder_test.cpp gif_palette_test.cpp
  sink_test.cpp threaded_sink_test.cpp record_cli_test.cpp)
target_link_libraries(record_tests PRIVATE gimbal_record test_png_read GTest::gtest_main
                      gimbal_warnings)
target_compile_definitions(record_tests PRIVATE
                           GIMBAL_SCENES_DIR="${CMAKE_SOURCE_DIR}/assets/scenes")
if(GIMBAL_HAVE_FFMPEG)
  target_link_libraries(record_tests PRIVATE PkgConfig::FFMPEG)
  target_compile_definitions(record_tests PRIVATE GIMBAL_HAVE_FFMPEG=1)
endif()
gimbal_test_pch(record_tests)
gtest_discover_tests(record_tests TEST_PREFIX "record.")

set(lock_scene ${CMAKE_SOURCE_DIR}/assets/scenes/01-gimbal-lock.txt)
set(ex31_scene ${CMAKE_SOURCE_DIR}/assets/scenes/02-example-3-1.txt)
add_test(NAME record.mp4_gimbal_lock
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mp4_test.sh $<TARGET_FILE:gimbal-demo>
                 $<TARGET_FILE:compare_png> ${lock_scene} ${CMAKE_CURRENT_BINARY_DIR}/mp4)
add_test(NAME record.formats
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/formats_test.sh $<TARGET_FILE:gimbal-demo>
                 $<TARGET_FILE:compare_png> ${ex31_scene} ${CMAKE_CURRENT_BINARY_DIR}/formats)
add_test(NAME record.sigint_leaves_no_file
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/signal_test.sh $<TARGET_FILE:gimbal-demo>
                 ${CMAKE_CURRENT_BINARY_DIR}/sigint)
add_test(NAME record.disk_full_leaves_no_file
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/disk_full_test.sh $<TARGET_FILE:gimbal-demo>
                 ${lock_scene} ${CMAKE_CURRENT_BINARY_DIR}/disk_full)
set_tests_properties(record.mp4_gimbal_lock record.formats record.sigint_leaves_no_file
                     record.disk_full_leaves_no_file
                     PROPERTIES LABELS record SKIP_RETURN_CODE 77 TIMEOUT 300)
