// The web build's implementations of header-only libraries that the desktop build links as
// Debian's shared libraries (libtinygltf, libstb): one file, so each is compiled once.
// stb_truetype is implemented in text/font_face.cpp in both builds.
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>
// tinygltf's class refers to its image writer wherever the header is included without
// TINYGLTF_NO_STB_IMAGE_WRITE (asset/gltf_loader.cpp), so the writer is linked though unused.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_INCLUDE_STB_IMAGE
#define TINYGLTF_NO_INCLUDE_STB_IMAGE_WRITE
#include <tiny_gltf.h>
