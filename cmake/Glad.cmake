# The GL loader is generated at configure time by Debian's glad 2 into the build tree.
# --reproducible uses the specs shipped with the package instead of downloading them.
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(GLAD_OUT ${CMAKE_BINARY_DIR}/glad)
set(GLAD_ARGS --reproducible --quiet --api gl:core=3.3 --extensions GL_KHR_debug --out-path ${GLAD_OUT} c)
if(NOT EXISTS ${GLAD_OUT}/src/gl.c OR NOT "${GLAD_ARGS}" STREQUAL "${GIMBAL_GLAD_ARGS_DONE}")
  execute_process(COMMAND ${GLAD_EXECUTABLE} ${GLAD_ARGS}
                  RESULT_VARIABLE glad_rc OUTPUT_VARIABLE glad_out ERROR_VARIABLE glad_out)
  if(NOT glad_rc EQUAL 0)
    message(FATAL_ERROR "glad failed (${glad_rc}):\n${glad_out}")
  endif()
  set(GIMBAL_GLAD_ARGS_DONE "${GLAD_ARGS}" CACHE INTERNAL "")
endif()
add_library(gimbal_glad STATIC ${GLAD_OUT}/src/gl.c)
target_include_directories(gimbal_glad SYSTEM PUBLIC ${GLAD_OUT}/include)
set_target_properties(gimbal_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
message(STATUS "GL loader: glad 2 (gl:core=3.3 + GL_KHR_debug) in ${GLAD_OUT}")
