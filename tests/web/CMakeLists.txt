# The web build (bash .ci/web) in headless Chromium against this build's program: every bundled
# scene at every step (state and canvas), keys, mouse and touch, a dropped bad model, deep links,
# resize, a lost context, PNG and WebM downloads, a hidden tab, no WebGL 2. Skipped (exit 77) where chromium, puppeteer-core (build-tools/, installed by
# .ci/web) or the web page is missing, with a line saying which.
set(GIMBAL_WEB_BUILD ${CMAKE_SOURCE_DIR}/build-web CACHE PATH "The web build folder (bash .ci/web)")
find_program(GIMBAL_NODE node)
if(GIMBAL_NODE)
  add_test(NAME web.browser
           COMMAND ${GIMBAL_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs
                   $<TARGET_FILE:gimbal-demo> ${GIMBAL_WEB_BUILD}/gimbal-demo.html
                   ${CMAKE_SOURCE_DIR}/assets/scenes ${CMAKE_CURRENT_BINARY_DIR}/out)
else()
  add_test(NAME web.browser
           COMMAND sh -c "echo 'SKIPPED: node not found (apt-get install nodejs)'; exit 77")
endif()
# COST (tests/window/CMakeLists.txt says why): 34-42 s here.
set_tests_properties(web.browser PROPERTIES SKIP_RETURN_CODE 77 LABELS web TIMEOUT 900 COST 40
                     ENVIRONMENT "GIMBAL_NODE_TOOLS=${CMAKE_SOURCE_DIR}/build-tools")
