# Orientation core: no GL, runs anywhere.
add_executable(core_tests
  arcball_test.cpp
  axis_angle_test.cpp
  complex2d_test.cpp
  double_cover_test.cpp
  euler_continuity_test.cpp
  euler_solutions_test.cpp
  euler_test.cpp
  interpolation_test.cpp
  lecture_test.cpp
  matrix_test.cpp
  quaternion_test.cpp
  rate_map_test.cpp
  sandwich_test.cpp
  stack_follow_test.cpp
  user_orientation_test.cpp)
target_link_libraries(core_tests PRIVATE gimbal_core GTest::gtest_main gimbal_warnings)
gimbal_test_pch(core_tests)
gtest_discover_tests(core_tests TEST_PREFIX "core.")
