# The lecture's second half through the real binary (--print-state): example 6.1 under the
# sandwich product, example 3.1's results as axis and angle, a complex product, and the half
# angle of a quaternion set by axis and angle.
#   cmake -DDEMO=gimbal-demo -DWORK=dir -P second_half_test.cmake
function(state name text out_var)
  file(WRITE ${WORK}/${name}.txt "${text}")
  execute_process(COMMAND ${DEMO} --script ${WORK}/${name}.txt --print-state
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: exit ${rc}: ${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

# |got - want| <= 1e-4, with the JSON path in the message.
function(near json want)
  string(JSON got GET "${json}" ${ARGN})
  # CMake has no floating point: compare in 1e-5 units, as integers.
  foreach(v got want)
    set(x "${${v}}")
    if(x MATCHES "e-([0-9]+)$")  # 1.2e-08 and the like: zero at this precision
      set(x 0)
    endif()
    string(REGEX MATCH "^(-?)([0-9]*)\\.?([0-9]*)$" m "${x}")
    set(frac "${CMAKE_MATCH_3}00000")
    string(SUBSTRING "${frac}" 0 5 frac)
    string(REGEX REPLACE "^0+([0-9])" "\\1" frac "${frac}")
    set(int "${CMAKE_MATCH_2}")
    if(int STREQUAL "")
      set(int 0)
    endif()
    math(EXPR units "${int} * 100000 + ${frac}")
    if(CMAKE_MATCH_1 STREQUAL "-")
      math(EXPR units "0 - ${units}")
    endif()
    set(${v}_units ${units})
  endforeach()
  math(EXPR diff "${got_units} - ${want_units}")
  if(diff GREATER 10 OR diff LESS -10)  # 1e-4
    message(FATAL_ERROR "${ARGN}: ${got}, want ${want} (to 1e-4)\n${json}")
  endif()
endfunction()

state(ex61 "set axis 1 0 0 90\nvector 1 1 1\n" j)
near("${j}" 1 vector rotated 0)
near("${j}" -1 vector rotated 1)
near("${j}" 1 vector rotated 2)
near("${j}" -0.7071 vector qv w)
near("${j}" 0.7071 vector qv x)
near("${j}" 0 vector qv y)
near("${j}" 1.4142 vector qv z)
# The half angle: 90 degrees about x is (cos 45, sin 45, 0, 0).
near("${j}" 0.7071 quaternion w)
near("${j}" 0.7071 quaternion x)

foreach(frame global local)
  state(ex31_${frame} "mode matrix\nframe ${frame}\nrotate y -90\nrotate x 90\nrotate y 90\n" j)
  near("${j}" 0 axis_angle axis 0)
  near("${j}" 0 axis_angle axis 1)
  near("${j}" 90 axis_angle angle_deg)
  if(frame STREQUAL "global")
    near("${j}" -1 axis_angle axis 2)
  else()
    near("${j}" 1 axis_angle axis 2)
  endif()
endforeach()

# Section 5: magnitudes multiply, angles add: (|z| 1, 45 deg) times 2i is |z| 2, 135 deg.
state(complex "mode complex\ncset 0.70710678 0.70710678\ncmul 0 2\n" j)
near("${j}" 2 complex length)
near("${j}" 135 complex angle_deg)
near("${j}" -1.4142 complex re)
near("${j}" 1.4142 complex im)
message(STATUS "examples 6.1, 3.1 (axis-angle) and section 5 come out of the program")
