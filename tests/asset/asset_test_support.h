// Helpers for the loader tests: a small valid model to break in specific ways, GLB packing, temp
// folders, and the checks every LoadError must pass.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "asset/model.h"

namespace gd::test {

using Json = nlohmann::json;
using Bytes = std::vector<unsigned char>;

std::string base64(const Bytes& data);
Bytes base64_decode(const std::string& text);

// The base model's binary buffer: a tetrahedron with vertices (0,0,0), (2,0,0), (0,1,0), (0,0,1)
// (48 bytes of float VEC3 at offset 0) and 12 UNSIGNED_SHORT indices, outward counter-clockwise
// (24 bytes at offset 48). 72 bytes.
Bytes tetra_bin();
Bytes tetra_bin_with_positions(const std::vector<float>& xyz);        // 12 floats
Bytes tetra_bin_with_indices(const std::vector<std::uint16_t>& idx);  // 12 indices

// A valid glTF JSON for the tetrahedron: buffers[0] is `uri` (default: the bin as a data URI), one
// bufferView each for positions (0) and indices (1), accessors 0 (POSITION) and 1 (indices), one
// mesh, one node, one scene.
Json tetra_json(const std::string& uri);
Json tetra_json();  // with the data URI of tetra_bin()
std::string data_uri(const Bytes& bin);

// The tetrahedron with TEXCOORD_0 (4 float VEC2 at offset 72 of a 104-byte buffer, accessor 2,
// bufferView 2) and a material whose baseColorTexture is texture 0 -> image 0 with `image_uri`.
Bytes tetra_uv_bin();
Json tetra_textured_json(const std::string& buffer_uri, const std::string& image_uri);

// A PNG of w x h pixels with `channels` (1..4) 8-bit channels, pixel value (x * 16 + y * 64 + c *
// 8).
Bytes make_png(int w, int h, int channels);

// A GLB: header, JSON chunk (space padded), BIN chunk (zero padded) when `bin` is not empty.
Bytes make_glb(const Json& json, const Bytes& bin);
Bytes to_bytes(const std::string& s);

// A fresh folder under the system temp folder, removed on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string write(const std::string& name, const Bytes& data) const;  // returns the full path
  std::string write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

// tests/data/gltf-samples, the Khronos sample models (GIMBAL_GLTF_SAMPLES_DIR).
std::filesystem::path samples_dir();

// Loads `path`, expecting a LoadError. Returns "" when the error is as it must be: what() is one
// line, starts with "<path>: " and contains `expected`. Otherwise returns a description of what
// went wrong.
std::string check_load_error(const std::string& path, const std::string& expected);
std::string check_memory_load_error(const Bytes& data, const std::string& name,
                                    const std::string& base_dir, const std::string& expected);

// Invariants every loaded model must satisfy; "" when they hold, else the first one broken.
std::string check_model_invariants(const gd::Model& m);

std::size_t triangle_total(const gd::Model& m);

}  // namespace gd::test
