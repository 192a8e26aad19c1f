cmake_minimum_required(VERSION 3.25)
# bench.smoke: every benchmark program runs once, for one iteration, and exits 0. No figures.
#   cmake -DFRAME_BENCH=... -DFLOOR=... -DSPAWN=... -DACCUMULATE=... -DSPHERE=... -DSCALE=...
#         -DMOTION=... -DBASELINE=... -DSCENE=script.txt -DWORK=dir -P smoke.cmake
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(rc ${rc} PARENT_SCOPE)
  if(NOT rc EQUAL 0 AND NOT rc EQUAL 77)
    message(FATAL_ERROR "${ARGN}: exit ${rc}\n${out}${err}")
  endif()
  if(rc EQUAL 77)
    message("SKIPPED: ${out}${err}")  # frame_bench: no headless backend makes a context here
  endif()
endfunction()

run(${ACCUMULATE} --benchmark_min_time=0 --benchmark_filter=Step)
run(${MOTION} --benchmark_min_time=0)
run(${FRAME_BENCH} --smoke)
run(${SPHERE} --triangles 200 ${WORK}/smoke_sphere.glb)
if(rc EQUAL 0)  # the floor process and the scale phases need a context too
  run(${SPAWN} --reps 1 --warmup 0
      "floor=${FLOOR} --backend auto --size 64x36 --out ${WORK}/smoke_floor.png"
      "nopng=${FLOOR} --backend auto --size 64x36 --no-png")
  run(${SCALE} --model ${WORK}/smoke_sphere.glb --backend egl --size 64x36 --frames 1)
  file(WRITE ${WORK}/smoke_batch.txt "${SCENE} smoke_batch.png 64x36\n")
  run(${BASELINE} --backend egl --frames 1 ${WORK}/smoke_batch.txt)
endif()
