# Renderer tests. Shapes.* and Winding.* need no GL: generated shapes and the bundled aircraft are
# closed and wind counter-clockwise outward, which back-face culling relies on. Lines.* (no GL
# either): the quads of lines wider than a pixel. RenderGL.* draw
# small frames on a headless context and skip with the reason where none can be made.
add_executable(render_tests shapes_test.cpp line_quads_test.cpp render_gl_test.cpp)
target_link_libraries(render_tests PRIVATE gimbal_render gimbal_asset gimbal_platform
                      GTest::gtest_main gimbal_warnings)
target_compile_definitions(render_tests PRIVATE GIMBAL_ASSET_DIR="${CMAKE_SOURCE_DIR}/assets")
set(render_env "")
if(GIMBAL_SANITIZE)
  set(render_env ENVIRONMENT "LSAN_OPTIONS=detect_leaks=0")  # Mesa's own leaks (tests/platform)
endif()
gtest_discover_tests(render_tests TEST_PREFIX "render." DISCOVERY_TIMEOUT 30
                     PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED" ${render_env})
