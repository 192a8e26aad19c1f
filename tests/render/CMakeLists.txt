# The renderer's CPU parts (generated shapes): no GL context.
add_executable(render_tests shapes_test.cpp)
target_link_libraries(render_tests PRIVATE gimbal_render GTest::gtest_main gimbal_warnings)
gtest_discover_tests(render_tests TEST_PREFIX "render.")
