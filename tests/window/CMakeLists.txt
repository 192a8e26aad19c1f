# The viewer in a real window (GLFW): an end-to-end test under our own Xvfb with xdotool key
# presses, the no-display message, and the viewer parts that need no display. See README.md.
if(NOT GIMBAL_HAVE_GLFW)
  add_test(NAME window.e2e_keys COMMAND ${CMAKE_COMMAND} -E echo
           "SKIPPED: built without the GLFW window viewer (libglfw3-dev not found)")
  set_tests_properties(window.e2e_keys PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:" LABELS window)
  return()
endif()

add_executable(viewer_tests viewer_test.cpp)
target_link_libraries(viewer_tests PRIVATE gimbal_viewer PkgConfig::GLFW GTest::gtest_main
                      gimbal_warnings)
target_compile_definitions(viewer_tests PRIVATE GLFW_INCLUDE_NONE)
gtest_discover_tests(viewer_tests TEST_PREFIX "window.")

add_test(NAME window.no_display COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_display.sh
                                        $<TARGET_FILE:gimbal-demo>)
set_tests_properties(window.no_display PROPERTIES LABELS window)

# The same comparison as the headless goldens (tests/golden/CMakeLists.txt explains the numbers);
# the screenshot is drawn into the same kind of framebuffer object, with llvmpipe through GLX.
set(tolerance ${GIMBAL_GOLDEN_TOLERANCE})
set(max_share ${GIMBAL_GOLDEN_MAX_SHARE})
set(max_mean ${GIMBAL_GOLDEN_MAX_MEAN})
if(NOT DEFINED GIMBAL_GOLDEN_TOLERANCE)
  set(tolerance 8)
  set(max_share 0.001)
  set(max_mean 0.1)
endif()
add_test(NAME window.e2e_keys
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e_keys.sh $<TARGET_FILE:gimbal-demo>
                 $<TARGET_FILE:compare_png> ${CMAKE_CURRENT_SOURCE_DIR}/golden/split_keys.png
                 ${CMAKE_CURRENT_BINARY_DIR}/e2e ${CMAKE_CURRENT_SOURCE_DIR}/e2e_start.txt
                 ${tolerance} ${max_share} ${max_mean})
# 77: Xvfb or xdotool missing (the reason is printed). Well under a minute: about 3 s here.
set_tests_properties(window.e2e_keys PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60 LABELS window)
add_test(NAME window.e2e_scene
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e_scene.sh $<TARGET_FILE:gimbal-demo>
                 $<TARGET_FILE:compare_png> ${CMAKE_CURRENT_BINARY_DIR}/e2e_scene
                 ${tolerance} ${max_share} ${max_mean})
set_tests_properties(window.e2e_scene PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 90 LABELS window)

# Issue 14's window cases: any size, a full disk, a lost display, a replaced model, the soak.
add_test(NAME window.sizes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window_sizes.sh $<TARGET_FILE:gimbal-demo>
                 $<TARGET_FILE:compare_png> ${CMAKE_CURRENT_BINARY_DIR}/sizes
                 ${CMAKE_CURRENT_SOURCE_DIR}/sizes_start.txt ${tolerance} ${max_share} ${max_mean})
# The 8192x8192 frame and its screenshot take about 20 s on llvmpipe and 1.7 GB of memory.
set_tests_properties(window.sizes PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400 LABELS window)

# Built with Xlib (the lost-display handler; grab_window reads what the window shows, for the
# tests that check an on-screen message). Without it these are not built: Xlib's own handler
# then prints its message and exits 1.
if(X11_FOUND)
  add_test(NAME window.lost_display
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window_lost_display.sh
                   $<TARGET_FILE:gimbal-demo> ${CMAKE_CURRENT_BINARY_DIR}/lost_display)
  # It times how fast the viewer ends (limit 2 s; 58-69 ms measured alone), with whatever test
  # runs beside it.
  set_tests_properties(window.lost_display PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120
                       LABELS window)
  add_executable(grab_window grab_window.cpp)
  target_link_libraries(grab_window PRIVATE PkgConfig::X11 PkgConfig::STB gimbal_warnings)
  add_test(NAME window.screenshot_full_disk
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window_full_disk.sh $<TARGET_FILE:gimbal-demo>
                   $<TARGET_FILE:grab_window> ${CMAKE_CURRENT_BINARY_DIR}/full_disk)
  set_tests_properties(window.screenshot_full_disk PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120
                       LABELS window)
  add_test(NAME window.model_replaced
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window_model_replaced.sh
                   $<TARGET_FILE:gimbal-demo> $<TARGET_FILE:compare_png> $<TARGET_FILE:grab_window>
                   ${CMAKE_CURRENT_BINARY_DIR}/model_replaced ${CMAKE_SOURCE_DIR}/assets/aircraft.glb
                   ${CMAKE_SOURCE_DIR}/tests/badinput/inputs/triangle.glb
                   ${tolerance} ${max_share} ${max_mean})
  set_tests_properties(window.model_replaced PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120
                       LABELS window)
  # Scene 6 resting at its peak: the same pixels 15 s later (5 s in a plain ctest run); blank +
  # PgDn keeps the step.
  add_test(NAME window.rest
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window_rest.sh $<TARGET_FILE:gimbal-demo>
                   $<TARGET_FILE:compare_png> $<TARGET_FILE:grab_window>
                   ${CMAKE_SOURCE_DIR}/assets/scenes/06-euler-rates.txt
                   ${CMAKE_CURRENT_BINARY_DIR}/rest ${tolerance} ${max_share} ${max_mean})
  set_tests_properties(window.rest PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 150 LABELS window)
  # Real mouse drags (a ring, then the arcball) give the pictures of the same `drag` lines.
  add_test(NAME window.mouse
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window_mouse.sh $<TARGET_FILE:gimbal-demo>
                   $<TARGET_FILE:compare_png> ${CMAKE_CURRENT_BINARY_DIR}/mouse
                   ${tolerance} ${max_share} ${max_mean})
  set_tests_properties(window.mouse PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 90 LABELS window)
endif()
add_test(NAME window.record
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window_record.sh $<TARGET_FILE:gimbal-demo>
                 ${CMAKE_CURRENT_BINARY_DIR}/record $<TARGET_FILE:compare_png>)
set_tests_properties(window.record PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS window)

# Three minutes of random keys in the real window in CI (GIMBAL_TEST_FULL=1, which .ci/run sets);
# 20 s, with the same checks, in a plain ctest run (soak.sh).
# Under the sanitizers it runs 20 s (GIMBAL_TEST_FULL=0), for what ASan and UBSan find; resident memory is not
# compared there, since ASan's quarantine holds freed memory on purpose.
set(soak_seconds 180)
set(soak_env "")
if(GIMBAL_SANITIZE)
  set(soak_seconds 20)
  set(soak_env ENVIRONMENT
      "GIMBAL_SOAK_NO_MEMORY_CHECK=AddressSanitizer keeps freed memory in its quarantine")
endif()
add_test(NAME window.soak
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak.sh $<TARGET_FILE:gimbal-demo>
                 $<TARGET_FILE:compare_png> ${CMAKE_CURRENT_BINARY_DIR}/soak
                 ${CMAKE_CURRENT_SOURCE_DIR}/soak_start.txt
                 3 ${CMAKE_SOURCE_DIR}/assets/scenes/03-three-orders.txt ${soak_seconds}
                 ${tolerance} ${max_share} ${max_mean})
set_tests_properties(window.soak PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400 LABELS "window;soak"
                     ${soak_env})

# COST: ctest -j starts the costliest first. A fresh tree (CI) has no timings of earlier runs,
# and in test order the long ones would start last and run alone at the end. Seconds measured
# here in a plain ctest run, 2026-12-22 (ctest's own figures after a run replace these); the
# soak's is CI's 3 minutes, and it starts first in both.
set_tests_properties(window.soak PROPERTIES COST 180)
if(TARGET grab_window)
  set_tests_properties(window.rest PROPERTIES COST 18)
  set_tests_properties(window.mouse PROPERTIES COST 14)
  set_tests_properties(window.screenshot_full_disk PROPERTIES COST 9)
endif()
set_tests_properties(window.sizes PROPERTIES COST 9)
set_tests_properties(window.e2e_scene PROPERTIES COST 6)
