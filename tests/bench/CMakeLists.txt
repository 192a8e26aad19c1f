# Benchmarks. Built by default, never run as timed tests: run
#   tests/bench/run_benchmarks.sh BUILD_DIR
# for the figures. The only CTest entry is bench.smoke (label bench-smoke): each program runs once,
# for one iteration, and must exit 0. It measures nothing.
find_package(benchmark REQUIRED)

set(bench_asset_dir GIMBAL_ASSET_DIR="${CMAKE_SOURCE_DIR}/assets")

# Steady-state frame time against the clear + readback floor, per backend and size.
add_executable(frame_bench frame_bench.cpp)
target_link_libraries(frame_bench PRIVATE gimbal_app gimbal_asset gimbal_platform gimbal_render
                      gimbal_warnings)
target_compile_definitions(frame_bench PRIVATE ${bench_asset_dir})

# The batch's baseline: each script's own steady frame + its PNG (run_benchmarks.sh, section 5).
add_executable(batch_baseline batch_baseline.cpp)
target_link_libraries(batch_baseline PRIVATE gimbal_app gimbal_asset gimbal_platform gimbal_render
                      gimbal_warnings)
target_compile_definitions(batch_baseline PRIVATE ${bench_asset_dir})

# The floor process for a one-shot render: context + clear + readback + PNG.
add_executable(bench_floor_process floor_process.cpp)
target_link_libraries(bench_floor_process PRIVATE gimbal_platform gimbal_warnings)

# Wall time and peak RSS (wait4) of whole processes, interleaved, medians.
add_executable(bench_spawn spawn.cpp)
target_link_libraries(bench_spawn PRIVATE gimbal_warnings)

# UV spheres of N triangles as .glb, for the scale benchmark.
add_executable(bench_make_sphere make_sphere.cpp)
target_link_libraries(bench_make_sphere PRIVATE gimbal_warnings)

# Phases and peak memory of a one-shot render of one (large) model, in one process.
add_executable(scale_bench scale_bench.cpp)
target_link_libraries(scale_bench PRIVATE gimbal_app gimbal_asset gimbal_platform gimbal_render
                      gimbal_warnings)

# The viewer's frame-rate floor: a window that only clears and swaps (needs GLFW and a display).
if(GIMBAL_HAVE_GLFW)
  add_executable(bench_window_floor window_floor.cpp)
  target_link_libraries(bench_window_floor PRIVATE gimbal_glad PkgConfig::GLFW gimbal_warnings)
  target_compile_definitions(bench_window_floor PRIVATE GLFW_INCLUDE_NONE)
endif()

# Per-step cost of quaternion and matrix accumulation (Google Benchmark).
add_executable(accumulate_bench accumulate_bench.cpp)
target_link_libraries(accumulate_bench PRIVATE gimbal_core benchmark::benchmark gimbal_warnings)

# Per-tick cost of the plots' history and per-frame cost of the plot panel (Google Benchmark).
add_executable(motion_bench motion_bench.cpp)
target_link_libraries(motion_bench PRIVATE gimbal_app benchmark::benchmark gimbal_warnings)

add_test(NAME bench.smoke
         COMMAND ${CMAKE_COMMAND} -DFRAME_BENCH=$<TARGET_FILE:frame_bench>
                 -DFLOOR=$<TARGET_FILE:bench_floor_process> -DSPAWN=$<TARGET_FILE:bench_spawn>
                 -DACCUMULATE=$<TARGET_FILE:accumulate_bench> -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -DSPHERE=$<TARGET_FILE:bench_make_sphere> -DSCALE=$<TARGET_FILE:scale_bench>
                 -DMOTION=$<TARGET_FILE:motion_bench> -DBASELINE=$<TARGET_FILE:batch_baseline>
                 -DSCENE=${CMAKE_SOURCE_DIR}/tests/golden/scenes/lock_yxz.txt
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke.cmake)
set_tests_properties(bench.smoke PROPERTIES LABELS bench-smoke SKIP_REGULAR_EXPRESSION "SKIPPED:"
                     TIMEOUT 60)
