cmake_minimum_required(VERSION 3.25)
# Compares one golden scene's image with its golden image. The image is either rendered here by
# the real binary (one-shot, and for update-goldens) or, with -DBATCH_OUT=dir, the one the
# backend's batch (run_batch.cmake, a CTest fixture) already wrote there.
#   cmake -DDEMO=... -DCOMPARE=... -DSCENE=scenes/x.txt -DGOLDEN=images/x.png -DBACKEND=egl
#         -DWORK=dir -DSAMPLES=dir -DTOLERANCE=n -DMAX_SHARE=f -DMAX_MEAN=f [-DUPDATE=ON]
#         [-DBATCH_OUT=dir] -P run_golden.cmake
# A scene may start with "# golden-args: ..." for extra command-line arguments; @SAMPLES@ in them
# is tests/data/gltf-samples (the Khronos sample models).
get_filename_component(name ${SCENE} NAME_WE)
file(STRINGS ${SCENE} header REGEX "^# golden-args:")
set(extra "")
if(header)
  string(REGEX REPLACE "^# golden-args:[ ]*" "" args "${header}")
  string(REPLACE "@SAMPLES@" "${SAMPLES}" args "${args}")
  separate_arguments(extra UNIX_COMMAND "${args}")
endif()

file(MAKE_DIRECTORY ${WORK})
set(diff ${WORK}/${name}.${BACKEND}.diff.png)
file(REMOVE ${diff})
if(BATCH_OUT)
  set(actual ${BATCH_OUT}/${name}.png)
  if(NOT EXISTS ${actual})
    set(log "")
    if(EXISTS ${BATCH_OUT}/batch.log)
      file(STRINGS ${BATCH_OUT}/batch.log log REGEX "/${name}\\.txt")
    endif()
    message(FATAL_ERROR "${name} (${BACKEND}): the batch wrote no ${actual}: ${log} "
                        "(whole log: ${BATCH_OUT}/batch.log)")
  endif()
else()
  set(actual ${WORK}/${name}.${BACKEND}.png)
  file(REMOVE ${actual})
  execute_process(
    COMMAND ${DEMO} --headless --backend ${BACKEND} --size 640x360 --script ${SCENE} ${extra}
            --out ${actual}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} (${BACKEND}): gimbal-demo exit ${rc}\n${out}${err}")
  endif()
endif()

if(UPDATE)
  file(COPY_FILE ${actual} ${GOLDEN})
  message(STATUS "updated ${GOLDEN}: open it and check it shows what tests/golden/README.md says")
  return()
endif()
if(NOT EXISTS ${GOLDEN})
  message(FATAL_ERROR "${name}: no golden ${GOLDEN}; render it with the update-goldens target, "
                      "look at it, then commit it. Actual image: ${actual}")
endif()
execute_process(
  COMMAND ${COMPARE} ${actual} ${GOLDEN} ${diff} --tolerance ${TOLERANCE} --max-share ${MAX_SHARE}
          --max-mean ${MAX_MEAN}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${name} (${BACKEND}) differs from its golden; see the actual and diff paths above")
endif()
