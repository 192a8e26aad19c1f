# GL 3.3 core renderer: consumes FrameData and plain meshes. No GLFW, EGL or OSMesa here.
set(GIMBAL_SHADERS
  ${CMAKE_SOURCE_DIR}/shaders/mesh.vert ${CMAKE_SOURCE_DIR}/shaders/mesh.frag
  ${CMAKE_SOURCE_DIR}/shaders/hud.vert ${CMAKE_SOURCE_DIR}/shaders/hud.frag)
set(shader_cpp ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp)
# '|' separates the files: a ';' list would be split by the shell.
string(JOIN "|" shader_arg ${GIMBAL_SHADERS})
add_custom_command(OUTPUT ${shader_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${shader_cpp} -DSHADERS=${shader_arg}
          -P ${CMAKE_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${GIMBAL_SHADERS} ${CMAKE_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding shaders" VERBATIM)

add_library(gimbal_render STATIC
  font.cpp
  gpu_mesh.cpp
  line_quads.cpp
  mesh_pass.cpp
  mesh_programs.cpp
  renderer.cpp
  shader_program.cpp
  shapes.cpp
  ${shader_cpp})
target_include_directories(gimbal_render PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(gimbal_render PUBLIC gimbal_glad gimbal_text glm::glm PRIVATE PkgConfig::STB gimbal_warnings)

# Its Impl holds types from its own anonymous namespace, which gcc's -Wsubobject-linkage rejects
# when the file is not the main file of a unity build (CMAKE_UNITY_BUILD, .ci/sanitize).
set_source_files_properties(renderer.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
