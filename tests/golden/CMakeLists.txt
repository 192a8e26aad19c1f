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

set(update_cmds "")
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
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.cmake)
    # GIMBAL_GL_DEBUG=1: a KHR_debug error anywhere in the run (destructors too) fails the test.
    set_tests_properties(golden.${name}.${backend} PROPERTIES LABELS golden
                         ENVIRONMENT GIMBAL_GL_DEBUG=1)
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
