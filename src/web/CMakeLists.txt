# The demo in a web page (Emscripten, WebGL 2): bash .ci/web. The driver (main.cpp, web_app.cpp)
# is this folder's; core, app, asset, render and text are the desktop's libraries unchanged, and
# the frame clock is the desktop viewer's. Two pages from the same objects:
#   gimbal-demo.html   one file: WebAssembly, aircraft, scenes and font inlined (opens from disk)
#   site/              index.html, gimbal-demo.js, .wasm and .data, for a web server
target_compile_definitions(gimbal_render PRIVATE GIMBAL_GLSL_ES=1)

add_library(gimbal_web_driver STATIC
  dom_keys.cpp
  web_app.cpp
  third_party_impl.cpp
  ${CMAKE_SOURCE_DIR}/src/viewer/frame_clock.cpp)
target_include_directories(gimbal_web_driver PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(gimbal_web_driver PUBLIC gimbal_app gimbal_asset gimbal_render
                      PRIVATE TinyGLTF::TinyGLTF gimbal_warnings)
# tinygltf's and stb_image's own code is not ours to keep warning-free; its *_IMPLEMENTATION
# macros must not reach other files of a unity build (.ci/web).
set_source_files_properties(third_party_impl.cpp PROPERTIES COMPILE_OPTIONS "-w"
                            SKIP_UNITY_BUILD_INCLUSION ON)

# What the page embeds, at the paths the program reads: the bundled data folder (main.cpp) and
# the HUD font's own path (text/CMakeLists.txt). SHELL: keeps each option with its file (CMake
# would otherwise fold the repeated --embed-file into one).
set(web_data
  "SHELL:--embed-file ${CMAKE_SOURCE_DIR}/assets/aircraft.glb@/gimbal/aircraft.glb"
  "SHELL:--embed-file ${CMAKE_SOURCE_DIR}/assets/scenes@/gimbal/scenes"
  "SHELL:--embed-file ${GIMBAL_FONT}@${GIMBAL_FONT}")
string(REPLACE "--embed-file" "--preload-file" site_data "${web_data}")
set(web_link
  -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sALLOW_MEMORY_GROWTH=1
  -sEXPORTED_RUNTIME_METHODS=ccall,UTF8ToString,FS -sFORCE_FILESYSTEM=1
  -sENVIRONMENT=web)
# The page's own files: a change to one relinks (and rewrites the page, POST_BUILD).
set(web_inputs ${CMAKE_CURRENT_SOURCE_DIR}/page.html ${CMAKE_CURRENT_SOURCE_DIR}/page.js
    ${CMAKE_SOURCE_DIR}/cmake/WebPage.cmake ${CMAKE_SOURCE_DIR}/assets/aircraft.glb)
file(GLOB scene_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/assets/scenes/*.txt)

# One file: the JS with the WebAssembly and the data inside, written into our own page.
add_executable(gimbal-demo-single main.cpp)
target_link_libraries(gimbal-demo-single PRIVATE gimbal_web_driver gimbal_warnings)
target_link_options(gimbal-demo-single PRIVATE ${web_link} -sSINGLE_FILE=1 ${web_data})
set_target_properties(gimbal-demo-single PROPERTIES LINK_DEPENDS "${scene_files};${web_inputs}")
add_custom_command(TARGET gimbal-demo-single POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/page.html
          -DPAGE_JS=${CMAKE_CURRENT_SOURCE_DIR}/page.js
          -DMODULE_JS=$<TARGET_FILE:gimbal-demo-single> -DINLINE=ON
          -DOUT=${CMAKE_BINARY_DIR}/gimbal-demo.html -P ${CMAKE_SOURCE_DIR}/cmake/WebPage.cmake
  COMMENT "Writing gimbal-demo.html" VERBATIM)

# The site: the same program with its data in a separate .data file.
add_executable(gimbal-demo-site main.cpp)
target_link_libraries(gimbal-demo-site PRIVATE gimbal_web_driver gimbal_warnings)
target_link_options(gimbal-demo-site PRIVATE ${web_link} ${site_data})
set_target_properties(gimbal-demo-site PROPERTIES OUTPUT_NAME gimbal-demo
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/site
                      LINK_DEPENDS "${scene_files};${web_inputs}")
add_custom_command(TARGET gimbal-demo-site POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/page.html
          -DPAGE_JS=${CMAKE_CURRENT_SOURCE_DIR}/page.js -DMODULE_JS=gimbal-demo.js -DINLINE=OFF
          -DOUT=${CMAKE_BINARY_DIR}/site/index.html -P ${CMAKE_SOURCE_DIR}/cmake/WebPage.cmake
  COMMENT "Writing site/index.html" VERBATIM)
