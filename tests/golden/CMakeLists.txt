# Golden-image tests: every scene in scenes/ is rendered by the real binary through each headless
# backend built in, and compared with images/NAME.png (see README.md here).
add_executable(compare_png compare_png.cpp)
target_link_libraries(compare_png PRIVATE PkgConfig::STB gimbal_warnings)

# Thresholds (README.md here: per-channel tolerance, share of pixels beyond it, mean absolute error).
# llvmpipe gives identical images on one build and CPU, and EGL and OSMesa match each other
# exactly here (worst difference 0). Across CPUs LLVM may pick other vector code paths, so lit
# colours can round differently by a few levels and triangle or glyph edges can move by a pixel:
# - tolerance 8 levels per channel absorbs that rounding;
# - 0.1% of the pixels (230 of 640x360) may exceed it: a few edge pixels moving;
# - mean absolute error 0.1 levels.
# Checked by breaking things on purpose: recolouring the Y axis changed 286 to 6803 pixels
# beyond the tolerance per scene, so every scene failed; see tests/golden/README.md.
set(GIMBAL_GOLDEN_TOLERANCE 8 CACHE STRING "Per-channel tolerance for golden images")
set(GIMBAL_GOLDEN_MAX_SHARE 0.001 CACHE STRING "Share of pixels allowed beyond the tolerance")
set(GIMBAL_GOLDEN_MAX_MEAN 0.1 CACHE STRING "Mean absolute error bound (levels)")

set(samples_dir ${CMAKE_SOURCE_DIR}/tests/data/gltf-samples)  # the Khronos models, see its README

file(GLOB scenes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.txt)
set(backends "")
if(GIMBAL_HAVE_EGL)
  list(APPEND backends egl)
endif()
if(GIMBAL_HAVE_OSMESA)
  list(APPEND backends osmesa)
endif()

# One batch per backend renders every scene in one process (golden.batch.BACKEND, a fixture);
# then golden.NAME.BACKEND compares NAME's image with its golden, one result per golden, writing
# the diff image on a mismatch as before. batch.oneshot_identical.BACKEND renders each scene
# one-shot too and requires the two images to be identical.
set(update_cmds "")
foreach(backend IN LISTS backends)
  set(batch_out ${CMAKE_CURRENT_BINARY_DIR}/batch-${backend})
  set(list_text "# written by tests/golden/CMakeLists.txt: every golden scene, as run_golden.cmake renders it\n")
  foreach(scene IN LISTS scenes)
    get_filename_component(name ${scene} NAME_WE)
    file(STRINGS ${scene} header REGEX "^# golden-args:")
    set(args "")
    if(header)
      # A list line takes --model only; anything else in golden-args makes that line fail.
      string(REGEX REPLACE "^# golden-args:[ ]*" "" args "${header}")
      string(REPLACE "@SAMPLES@" "${samples_dir}" args "${args}")
    endif()
    string(APPEND list_text "${scene} ${name}.png 640x360 ${args}\n")
  endforeach()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/batch.${backend}.txt "${list_text}")
  add_test(NAME golden.batch.${backend}
           COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:gimbal-demo> -DBACKEND=${backend}
                   -DLIST=${CMAKE_CURRENT_BINARY_DIR}/batch.${backend}.txt -DOUT=${batch_out}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_batch.cmake)
  # GIMBAL_GL_DEBUG=1: a KHR_debug error anywhere in the run (destructors too) fails the test.
  set_tests_properties(golden.batch.${backend} PROPERTIES LABELS golden
                       ENVIRONMENT GIMBAL_GL_DEBUG=1 FIXTURES_SETUP golden_batch_${backend})
  add_test(NAME batch.oneshot_identical.${backend}
           COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:gimbal-demo>
                   -DCOMPARE=$<TARGET_FILE:compare_png> -DSCENES=${CMAKE_CURRENT_SOURCE_DIR}/scenes
                   -DBACKEND=${backend} -DBATCH_OUT=${batch_out} -DSAMPLES=${samples_dir}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/oneshot-${backend}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/oneshot_vs_batch.cmake)
  set_tests_properties(batch.oneshot_identical.${backend} PROPERTIES LABELS batch
                       ENVIRONMENT GIMBAL_GL_DEBUG=1 FIXTURES_REQUIRED golden_batch_${backend})
endforeach()

foreach(scene IN LISTS scenes)
  get_filename_component(name ${scene} NAME_WE)
  set(golden ${CMAKE_CURRENT_SOURCE_DIR}/images/${name}.png)
  set(common -DDEMO=$<TARGET_FILE:gimbal-demo> -DCOMPARE=$<TARGET_FILE:compare_png>
             -DSCENE=${scene} -DGOLDEN=${golden} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/out
             -DSAMPLES=${samples_dir} -DTOLERANCE=${GIMBAL_GOLDEN_TOLERANCE}
             -DMAX_SHARE=${GIMBAL_GOLDEN_MAX_SHARE} -DMAX_MEAN=${GIMBAL_GOLDEN_MAX_MEAN})
  foreach(backend IN LISTS backends)
    add_test(NAME golden.${name}.${backend}
             COMMAND ${CMAKE_COMMAND} ${common} -DBACKEND=${backend}
                     -DBATCH_OUT=${CMAKE_CURRENT_BINARY_DIR}/batch-${backend}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.cmake)
    set_tests_properties(golden.${name}.${backend} PROPERTIES LABELS golden
                         FIXTURES_REQUIRED golden_batch_${backend})
  endforeach()
  list(APPEND update_cmds COMMAND ${CMAKE_COMMAND} ${common} -DBACKEND=egl -DUPDATE=ON
                          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.cmake)
endforeach()

# Explicit update only: renders every scene through EGL into tests/golden/images/. Look at each
# image before committing it.
add_custom_target(update-goldens ${update_cmds} DEPENDS gimbal-demo
                  COMMENT "Rendering golden images into ${CMAKE_CURRENT_SOURCE_DIR}/images" VERBATIM)

# The aircraft's belly and canopy against the background and the grid (at least 3:1).
add_executable(contrast contrast.cpp)
target_link_libraries(contrast PRIVATE gimbal_app PkgConfig::STB gimbal_warnings)
if(backends)
  foreach(part belly canopy)
    add_test(NAME golden.contrast_${part}
             COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:gimbal-demo>
                     -DCONTRAST=$<TARGET_FILE:contrast> -DPART=${part}
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/contrast_out
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/contrast_test.cmake)
  endforeach()
endif()
