// Plain mesh data: what the glTF loader produces and the renderer consumes. No GL, no tinygltf.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace gd {

struct Vertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};  // unit length; unused (left at +Y) in a flat primitive
  glm::vec4 color{1.0f};               // COLOR_0, white when absent; multiplies base_color
  glm::vec2 uv{0.0f};                  // TEXCOORD_0
};

// RGBA8, rows top to bottom (as stored in the image file).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
};

// One triangle list with one material. Front faces wind counter-clockwise.
struct Primitive {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  // always present: 3 per triangle, each < vertices.size()
  glm::vec4 base_color{1.0f};          // pbrMetallicRoughness.baseColorFactor
  int image = -1;                      // index into Model::images for baseColorTexture, or -1
  // No NORMAL in the file: shaded with each triangle's own normal (glTF's flat normals), which
  // the renderer derives per pixel, so vertices stay shared.
  bool flat_normals = false;
  bool double_sided = false;  // material.doubleSided: back faces are drawn (else culled)
};

// Node transforms are baked into the vertices. The whole model is centred on the origin (bounding
// box centre) and scaled so that its largest bounding-box extent is 1.
struct Model {
  std::string source;  // file it came from, for messages
  std::vector<Primitive> primitives;
  std::vector<Image> images;
};

// Thrown for any file that cannot be used; what() is one line: "FILE: problem".
class LoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gd
