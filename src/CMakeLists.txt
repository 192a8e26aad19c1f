add_subdirectory(core)
add_subdirectory(asset)
add_subdirectory(app)
add_subdirectory(platform)
add_subdirectory(render)
add_subdirectory(tools)

add_executable(gimbal-demo main.cpp)
target_link_libraries(gimbal-demo PRIVATE gimbal_app gimbal_warnings)
