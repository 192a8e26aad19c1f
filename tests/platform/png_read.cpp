// The tests' one copy of stb_image, to read back what write_png wrote. STATIC: Debian's libstb
// (linked through gimbal_platform) exports the same names.
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#include <stb/stb_image.h>

#include "test_util.h"

namespace gd::test {

Image read_png(const std::string& path) {
  Image image;
  int channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &image.width, &image.height, &channels, 4);
  if (data == nullptr) return {};
  image.rgba.assign(data, data + static_cast<std::size_t>(image.width) * image.height * 4);
  stbi_image_free(data);
  return image;
}

}  // namespace gd::test
