# Recording (issue 13). record_tests needs no GL: scene time, the window recorder's timing, the
# GIF palette, the sinks (video ones where the build has FFmpeg) and the command line. The shell
# tests run the real binary: an MP4 checked with ffprobe and against the --out image, the other
# formats, Ctrl-C and a full file system leaving no file.
add_executable(record_tests scene_clock_test.cpp timed_recorder_test.cpp gif_palette_test.cpp
  sink_test.cpp record_cli_test.cpp ${CMAKE_SOURCE_DIR}/tests/platform/png_read.cpp)
target_include_directories(record_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/platform)
target_link_libraries(record_tests PRIVATE gimbal_record GTest::gtest_main gimbal_warnings)
target_compile_definitions(record_tests PRIVATE
                           GIMBAL_SCENES_DIR="${CMAKE_SOURCE_DIR}/assets/scenes")
if(GIMBAL_HAVE_FFMPEG)
  target_link_libraries(record_tests PRIVATE PkgConfig::FFMPEG)
  target_compile_definitions(record_tests PRIVATE GIMBAL_HAVE_FFMPEG=1)
endif()
gtest_discover_tests(record_tests TEST_PREFIX "record.")
