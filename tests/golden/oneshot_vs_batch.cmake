cmake_minimum_required(VERSION 3.25)
# Every golden scene rendered one-shot (a process of its own) must be pixel-identical to the
# image the backend's batch made of it (tolerance 0, no pixel beyond it, mean 0): nothing a
# script leaves (state, plot history, HUD sizes, caches) reaches the next script of a batch.
#   cmake -DDEMO=... -DCOMPARE=... -DSCENES=dir -DBACKEND=egl -DBATCH_OUT=dir -DWORK=dir
#         -DSAMPLES=dir -P oneshot_vs_batch.cmake
file(GLOB scenes ${SCENES}/*.txt)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(failed "")
set(count 0)
foreach(scene IN LISTS scenes)
  get_filename_component(name ${scene} NAME_WE)
  file(STRINGS ${scene} header REGEX "^# golden-args:")
  set(extra "")
  if(header)
    string(REGEX REPLACE "^# golden-args:[ ]*" "" args "${header}")
    string(REPLACE "@SAMPLES@" "${SAMPLES}" args "${args}")
    separate_arguments(extra UNIX_COMMAND "${args}")
  endif()
  execute_process(
    COMMAND ${DEMO} --headless --backend ${BACKEND} --size 640x360 --script ${scene} ${extra}
            --out ${WORK}/${name}.png
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} (${BACKEND}): one-shot gimbal-demo exit ${rc}\n${out}${err}")
  endif()
  if(NOT EXISTS ${BATCH_OUT}/${name}.png)
    message(FATAL_ERROR "${name} (${BACKEND}): the batch wrote no ${BATCH_OUT}/${name}.png")
  endif()
  execute_process(
    COMMAND ${COMPARE} ${WORK}/${name}.png ${BATCH_OUT}/${name}.png ${WORK}/${name}.diff.png
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message("${out}${err}")
    list(APPEND failed ${name})
  endif()
  math(EXPR count "${count} + 1")
endforeach()
if(count LESS 1)
  message(FATAL_ERROR "no scenes in ${SCENES}")
endif()
if(failed)
  message(FATAL_ERROR "batch and one-shot images differ (${BACKEND}): ${failed}; diffs in ${WORK}")
endif()
message("${count} scenes (${BACKEND}): batch and one-shot images identical")
