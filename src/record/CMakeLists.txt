# Recording scenes to video (issue 13): frame sinks (MP4, WebM, GIF through FFmpeg's libraries
# where found; numbered PNGs always), the scene-time frame driver, and the window recorder's
# timing. FFmpeg is optional: without it --record OUT.mp4 says so in one line and DIR/ still works.
add_library(gimbal_record STATIC
  frame_sink.cpp
  gif_palette.cpp
  interrupt.cpp
  png_folder_sink.cpp
  progress.cpp
  record_scene.cpp
  scene_clock.cpp
  threaded_sink.cpp
  timed_recorder.cpp)
find_package(Threads REQUIRED)
target_include_directories(gimbal_record PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(gimbal_record PUBLIC gimbal_app PRIVATE gimbal_platform Threads::Threads
                      gimbal_warnings)
if(GIMBAL_HAVE_FFMPEG)
  # Only the headers: the libraries are opened with dlopen when a video is recorded (av_api.h).
  target_sources(gimbal_record PRIVATE av_api.cpp av_sink.cpp)
  target_include_directories(gimbal_record PRIVATE ${FFMPEG_INCLUDE_DIRS})
  target_link_libraries(gimbal_record PRIVATE ${CMAKE_DL_LIBS})
  target_compile_definitions(gimbal_record PRIVATE GIMBAL_HAVE_FFMPEG=1)
else()
  target_compile_definitions(gimbal_record PRIVATE GIMBAL_HAVE_FFMPEG=0)
endif()
