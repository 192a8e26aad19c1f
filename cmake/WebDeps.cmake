# The web build's (Emscripten's) view of the Debian header-only libraries. Emscripten searches only
# its own sysroot, and -I/usr/include would put glibc's headers in front of its libc, so each
# library gets a folder of its own: symbolic links to just its headers, under the build folder.
set(GIMBAL_WEB_INCLUDE ${CMAKE_BINARY_DIR}/web-include)
file(MAKE_DIRECTORY ${GIMBAL_WEB_INCLUDE}/glm ${GIMBAL_WEB_INCLUDE}/json ${GIMBAL_WEB_INCLUDE}/gltf
     ${GIMBAL_WEB_INCLUDE}/stb)
foreach(link glm/glm json/nlohmann gltf/tiny_gltf.h stb/stb)
  get_filename_component(name ${link} NAME)
  if(NOT EXISTS /usr/include/${name})
    message(FATAL_ERROR "/usr/include/${name} not found: install libglm-dev, nlohmann-json3-dev, "
                        "libtinygltf-dev and libstb-dev (bash .ci/install-deps)")
  endif()
  file(CREATE_LINK /usr/include/${name} ${GIMBAL_WEB_INCLUDE}/${link} SYMBOLIC)
endforeach()

add_library(glm::glm INTERFACE IMPORTED)
target_include_directories(glm::glm SYSTEM INTERFACE ${GIMBAL_WEB_INCLUDE}/glm)
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
target_include_directories(nlohmann_json::nlohmann_json SYSTEM INTERFACE ${GIMBAL_WEB_INCLUDE}/json)
# stb is included both as <stb_truetype.h> and as <stb/stb_image.h>, as pkg-config's -I gives.
add_library(PkgConfig::STB INTERFACE IMPORTED)
target_include_directories(PkgConfig::STB SYSTEM INTERFACE ${GIMBAL_WEB_INCLUDE}/stb/stb
                           ${GIMBAL_WEB_INCLUDE}/stb)
# Debian's tinygltf is a shared library for the desktop; the web build compiles its header's
# implementation (and stb_image's, which Debian's libstb holds) in one web-only file,
# src/web/third_party_impl.cpp.
add_library(TinyGLTF::TinyGLTF INTERFACE IMPORTED)
target_include_directories(TinyGLTF::TinyGLTF SYSTEM INTERFACE ${GIMBAL_WEB_INCLUDE}/gltf)
target_link_libraries(TinyGLTF::TinyGLTF INTERFACE nlohmann_json::nlohmann_json PkgConfig::STB)
