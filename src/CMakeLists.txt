add_subdirectory(core)
add_subdirectory(asset)
add_subdirectory(app)
add_subdirectory(platform)
add_subdirectory(render)
add_subdirectory(tools)

add_executable(gimbal-demo main.cpp headless.cpp)
target_link_libraries(gimbal-demo PRIVATE gimbal_app gimbal_asset gimbal_platform gimbal_render
                      gimbal_warnings)
target_compile_definitions(gimbal-demo PRIVATE GIMBAL_ASSET_DIR="${CMAKE_SOURCE_DIR}/assets")
