// Fuzz builds only: tinygltf 2.7 and stb_image compiled from Debian's own headers (the same code as
// libtinygltf.so and libstb.so, which are built from them), so that libFuzzer sees their coverage
// and ASan/UBSan check them. The product links the shared libraries (Debian's packages); nothing
// else defines these implementation macros.
#define TINYGLTF_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <tiny_gltf.h>
