cmake_minimum_required(VERSION 3.25)
# Renders every golden scene of one backend in one process (gimbal-demo --headless --batch): the
# setup of the golden.NAME.BACKEND tests, which compare what it wrote. It fails only when the
# batch did not run through (a crash, no context); a scene that fails is that golden's failure,
# reported by its own test from the log written here.
#   cmake -DDEMO=... -DBACKEND=egl -DLIST=batch.egl.txt -DOUT=dir -P run_batch.cmake
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(
  COMMAND ${DEMO} --headless --backend ${BACKEND} --batch ${LIST} --out-dir ${OUT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(WRITE ${OUT}/batch.log "${err}${out}")
message("${err}${out}")
if(NOT rc EQUAL 0 AND NOT rc EQUAL 1)
  message(FATAL_ERROR "gimbal-demo --batch (${BACKEND}) exit ${rc}: see ${OUT}/batch.log")
endif()
if(NOT out MATCHES "[0-9]+ rendered, [0-9]+ failed")
  message(FATAL_ERROR "gimbal-demo --batch (${BACKEND}) ended without its summary line")
endif()
