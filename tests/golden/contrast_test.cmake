# Renders the aircraft seen from below (belly) or above (canopy) and checks its contrast.
#   cmake -DDEMO=... -DCONTRAST=... -DPART=belly|canopy -DWORK=dir -P contrast_test.cmake
file(MAKE_DIRECTORY ${WORK})
if(PART STREQUAL "belly")
  set(view "view 20 -70 4.2")  # from below, a little to the side
else()
  set(view "view 20 70 4.2")
endif()
file(WRITE ${WORK}/${PART}.txt "mode quaternion\nhud off\n${view}\nzoom 0.5\n")
foreach(args "--headless;--out;${WORK}/${PART}.png" "--print-layout")
  execute_process(COMMAND ${DEMO} ${args} --size 800x600 --script ${WORK}/${PART}.txt
                  RESULT_VARIABLE rc OUTPUT_FILE ${WORK}/${PART}.out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gimbal-demo ${args}: exit ${rc}: ${err}")
  endif()
endforeach()
execute_process(COMMAND ${CONTRAST} ${PART} ${WORK}/${PART}.png ${WORK}/${PART}.out
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the ${PART} does not stand out 3:1 (${WORK}/${PART}.png)")
endif()
