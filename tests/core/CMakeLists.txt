# Orientation core: no GL, runs anywhere.
add_executable(core_tests euler_test.cpp lecture_test.cpp matrix_test.cpp quaternion_test.cpp)
target_link_libraries(core_tests PRIVATE gimbal_core GTest::gtest_main gimbal_warnings)
gtest_discover_tests(core_tests TEST_PREFIX "core.")
