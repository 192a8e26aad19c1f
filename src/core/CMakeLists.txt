# Orientation math only: no GL, no GLFW, no files.
add_library(gimbal_core STATIC
  angles.cpp
  arcball.cpp
  axis.cpp
  axis_angle.cpp
  complex2d.cpp
  double_cover.cpp
  euler.cpp
  euler_continuity.cpp
  euler_solutions.cpp
  frame.cpp
  interpolation.cpp
  matrix_model.cpp
  quaternion_math.cpp
  quaternion_model.cpp
  rate_map.cpp
  singular_values.cpp
  stack_follow.cpp
  user_orientation.cpp)
target_include_directories(gimbal_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(gimbal_core PUBLIC glm::glm PRIVATE gimbal_warnings)
set_target_properties(gimbal_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
