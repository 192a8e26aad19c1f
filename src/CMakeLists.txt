if(EMSCRIPTEN)
  # The web build takes these folders unchanged and its own driver, src/web/.
  foreach(dir core text asset app render web)
    add_subdirectory(${dir})
  endforeach()
  return()
endif()
add_subdirectory(core)
add_subdirectory(text)
add_subdirectory(asset)
add_subdirectory(app)
add_subdirectory(platform)
add_subdirectory(render)
add_subdirectory(record)
add_subdirectory(tools)
if(GIMBAL_HAVE_GLFW)
  add_subdirectory(viewer)
endif()

add_executable(gimbal-demo main.cpp run_batch.cpp run_headless.cpp)
target_link_libraries(gimbal-demo PRIVATE gimbal_app gimbal_asset gimbal_platform gimbal_record
                      gimbal_render gimbal_warnings)
if(GIMBAL_HAVE_GLFW)
  target_link_libraries(gimbal-demo PRIVATE gimbal_viewer)
endif()

# The README's recording of the gimbal-lock scene (docs/images/gimbal-lock.gif). Run it again
# whenever the scene's look changes, and look at the result: cmake --build BUILD --target
# update-readme-media
add_custom_target(update-readme-media
                  COMMAND gimbal-demo --headless
                          --script ${CMAKE_SOURCE_DIR}/assets/scenes/01-gimbal-lock.txt
                          --size 640x360 --fps 10
                          --record ${CMAKE_SOURCE_DIR}/docs/images/gimbal-lock.gif
                  DEPENDS gimbal-demo
                  COMMENT "Recording docs/images/gimbal-lock.gif" VERBATIM)
