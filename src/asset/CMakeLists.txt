# gimbal_asset: glTF 2.0 (.gltf, .glb) -> the plain data in model.h. tinygltf parses; our own checks
# run before it (json_prescan, glb_container, uri_policy) and after it (gltf_validate, accessor_read),
# because tinygltf 2.7 is not safe on hostile input by itself (see json_prescan.h).
#
# nlohmann_json is tinygltf's own JSON library (libtinygltf-dev depends on nlohmann-json3-dev), used
# here header-only for the pre-scan.
# (The web build, cmake/WebDeps.cmake, defines the target itself.)
if(NOT TARGET nlohmann_json::nlohmann_json)
  find_package(nlohmann_json 3 REQUIRED)
endif()

add_library(gimbal_asset STATIC
  gltf_loader.cpp     # the pipeline and the one-line LoadError
  problem.cpp         # internal error type and one-line message helpers
  file_read.cpp       # whole-file reads: regular files only, size cap
  glb_container.cpp   # GLB header and chunk bounds
  json_prescan.cpp    # JSON checks made before tinygltf runs
  uri_policy.cpp      # which URIs may be followed
  confined_fs.cpp     # tinygltf filesystem callbacks confined to the model's folder
  image_decode.cpp    # PNG/JPEG -> RGBA8 with size caps, for tinygltf
  gltf_validate.cpp   # checks on the parsed tinygltf::Model; scene roots; node transforms
  accessor_read.cpp   # bounds-checked accessor views and reads
  triangulate.cpp     # strips and fans -> triangle lists
  normals.cpp         # normal matrix, flat and smooth normals
  node_walk.cpp     # node walk -> world-space primitives
  fit.cpp             # centre and scale to a largest extent of 1
)
target_include_directories(gimbal_asset PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(gimbal_asset
  PUBLIC glm::glm
  PRIVATE TinyGLTF::TinyGLTF PkgConfig::STB nlohmann_json::nlohmann_json gimbal_warnings)
set_target_properties(gimbal_asset PROPERTIES POSITION_INDEPENDENT_CODE ON)
