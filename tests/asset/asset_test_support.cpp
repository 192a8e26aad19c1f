#include "asset_test_support.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <stdexcept>

#include <stb/stb_image_write.h>

#include "asset/gltf_loader.h"

#ifndef GIMBAL_GLTF_SAMPLES_DIR
#error "GIMBAL_GLTF_SAMPLES_DIR must be defined by tests/asset/CMakeLists.txt"
#endif

namespace gd::test {

namespace {
const char kB64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

void put_u32(Bytes& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
}
}  // namespace

std::string base64(const Bytes& data) {
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < data.size(); i += 3) {
    const std::uint32_t v = (data[i] << 16) | (data[i + 1] << 8) | data[i + 2];
    out += kB64[(v >> 18) & 63];
    out += kB64[(v >> 12) & 63];
    out += kB64[(v >> 6) & 63];
    out += kB64[v & 63];
  }
  if (i + 1 == data.size()) {
    const std::uint32_t v = data[i] << 16;
    out += kB64[(v >> 18) & 63];
    out += kB64[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == data.size()) {
    const std::uint32_t v = (data[i] << 16) | (data[i + 1] << 8);
    out += kB64[(v >> 18) & 63];
    out += kB64[(v >> 12) & 63];
    out += kB64[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

Bytes base64_decode(const std::string& text) {
  Bytes out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (char c : text) {
    const char* p = std::strchr(kB64, c);
    if (c == '=' || c == '\0' || p == nullptr) break;
    acc = (acc << 6) | static_cast<std::uint32_t>(p - kB64);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((acc >> bits) & 0xFF));
    }
  }
  return out;
}

Bytes tetra_bin_with_positions(const std::vector<float>& xyz) {
  Bytes out(72, 0);
  std::memcpy(out.data(), xyz.data(), 48);
  const std::uint16_t idx[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  std::memcpy(out.data() + 48, idx, 24);
  return out;
}

Bytes tetra_bin() { return tetra_bin_with_positions({0, 0, 0, 2, 0, 0, 0, 1, 0, 0, 0, 1}); }

Bytes tetra_bin_with_indices(const std::vector<std::uint16_t>& idx) {
  Bytes out = tetra_bin();
  std::memcpy(out.data() + 48, idx.data(), 24);
  return out;
}

std::string data_uri(const Bytes& bin) {
  return "data:application/octet-stream;base64," + base64(bin);
}

Json tetra_json(const std::string& uri) {
  Json j = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
      {"accessors",
       {{{"bufferView", 0},
         {"componentType", 5126},
         {"count", 4},
         {"type", "VEC3"},
         {"min", {0, 0, 0}},
         {"max", {2, 1, 1}}},
        {{"bufferView", 1}, {"componentType", 5123}, {"count", 12}, {"type", "SCALAR"}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 48}, {"target", 34962}},
        {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 24}, {"target", 34963}}}},
      {"buffers", {{{"byteLength", 72}}}},
  };
  if (!uri.empty()) j["buffers"][0]["uri"] = uri;
  return j;
}

Json tetra_json() { return tetra_json(data_uri(tetra_bin())); }

Bytes tetra_uv_bin() {
  Bytes out = tetra_bin();
  const float uv[8] = {0, 0, 1, 0, 0, 1, 1, 1};
  out.resize(104);
  std::memcpy(out.data() + 72, uv, 32);
  return out;
}

Json tetra_textured_json(const std::string& buffer_uri, const std::string& image_uri) {
  Json j = tetra_json(buffer_uri);
  j["buffers"][0]["byteLength"] = 104;
  j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 72}, {"byteLength", 32}});
  j["accessors"].push_back(
      {{"bufferView", 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}});
  j["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 2;
  j["meshes"][0]["primitives"][0]["material"] = 0;
  j["materials"] = {
      {{"pbrMetallicRoughness",
        {{"baseColorFactor", {0.5, 1.0, 1.0, 1.0}}, {"baseColorTexture", {{"index", 0}}}}}}};
  j["textures"] = {{{"source", 0}}};
  j["images"] = {{{"uri", image_uri}}};
  return j;
}

Bytes make_png(int w, int h, int channels) {
  std::vector<unsigned char> pixels(static_cast<std::size_t>(w * h * channels));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < channels; ++c) {
        pixels[static_cast<std::size_t>((y * w + x) * channels + c)] =
            static_cast<unsigned char>(x * 16 + y * 64 + c * 8);
      }
    }
  }
  Bytes out;
  stbi_write_png_to_func(
      [](void* ctx, void* data, int size) {
        auto* o = static_cast<Bytes*>(ctx);
        o->insert(o->end(), static_cast<unsigned char*>(data),
                  static_cast<unsigned char*>(data) + size);
      },
      &out, w, h, channels, pixels.data(), w * channels);
  return out;
}

Bytes to_bytes(const std::string& s) { return Bytes(s.begin(), s.end()); }

Bytes make_glb(const Json& json, const Bytes& bin) {
  std::string text = json.dump();
  while (text.size() % 4 != 0) text += ' ';
  Bytes padded = bin;
  while (padded.size() % 4 != 0) padded.push_back(0);
  Bytes out;
  put_u32(out, 0x46546C67);  // "glTF"
  put_u32(out, 2);
  const std::size_t total = 12 + 8 + text.size() + (bin.empty() ? 0 : 8 + padded.size());
  put_u32(out, static_cast<std::uint32_t>(total));
  put_u32(out, static_cast<std::uint32_t>(text.size()));
  put_u32(out, 0x4E4F534A);
  out.insert(out.end(), text.begin(), text.end());
  if (!bin.empty()) {
    put_u32(out, static_cast<std::uint32_t>(padded.size()));
    put_u32(out, 0x004E4942);
    out.insert(out.end(), padded.begin(), padded.end());
  }
  return out;
}

TempDir::TempDir() {
  static std::mt19937_64 rng(std::random_device{}());
  for (int attempt = 0; attempt < 100; ++attempt) {
    const auto p = std::filesystem::temp_directory_path() /
                   ("gimbal_asset_test_" + std::to_string(rng() % 1000000000ULL));
    if (std::filesystem::create_directory(p)) {
      path_ = p;
      return;
    }
  }
  throw std::runtime_error("cannot create a temporary folder");
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string TempDir::write(const std::string& name, const Bytes& data) const {
  const auto p = path_ / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream f(p, std::ios::binary);
  f.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
  if (!f) throw std::runtime_error("cannot write " + p.string());
  return p.string();
}

std::string TempDir::write(const std::string& name, const std::string& text) const {
  return write(name, to_bytes(text));
}

std::filesystem::path samples_dir() { return std::filesystem::path(GIMBAL_GLTF_SAMPLES_DIR); }

namespace {
std::string judge(const std::string& what, const std::string& name, const std::string& expected) {
  if (what.find('\n') != std::string::npos || what.find('\r') != std::string::npos) {
    return "message is not one line: " + what;
  }
  if (what.rfind(name + ": ", 0) != 0) return "message does not start with the name: " + what;
  if (what.find(expected) == std::string::npos) {
    return "message lacks \"" + expected + "\": " + what;
  }
  return std::string();
}
}  // namespace

std::string check_load_error(const std::string& path, const std::string& expected) {
  try {
    gd::load_model(path);
  } catch (const gd::LoadError& e) {
    return judge(e.what(), path, expected);
  } catch (const std::exception& e) {
    return std::string("threw something other than LoadError: ") + e.what();
  }
  return "loaded without an error";
}

std::string check_memory_load_error(const Bytes& data, const std::string& name,
                                    const std::string& base_dir, const std::string& expected) {
  try {
    gd::load_model_from_memory(data.data(), data.size(), name, base_dir);
  } catch (const gd::LoadError& e) {
    return judge(e.what(), name, expected);
  } catch (const std::exception& e) {
    return std::string("threw something other than LoadError: ") + e.what();
  }
  return "loaded without an error";
}

std::string check_model_invariants(const gd::Model& m) {
  if (m.primitives.empty()) return "no primitives";
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (std::size_t p = 0; p < m.primitives.size(); ++p) {
    const gd::Primitive& prim = m.primitives[p];
    const std::string where = "primitive " + std::to_string(p) + ": ";
    if (prim.indices.empty() || prim.indices.size() % 3 != 0) return where + "index count";
    for (std::uint32_t i : prim.indices) {
      if (i >= prim.vertices.size()) return where + "index out of range";
    }
    if (prim.image < -1 || prim.image >= static_cast<int>(m.images.size()))
      return where + "image index";
    for (int c = 0; c < 4; ++c) {
      if (!(prim.base_color[c] >= 0.0f && prim.base_color[c] <= 1.0f))
        return where + "base colour outside [0, 1]";
    }
    for (const gd::Vertex& v : prim.vertices) {
      for (int c = 0; c < 3; ++c) {
        if (!std::isfinite(v.position[c]) || !std::isfinite(v.normal[c]))
          return where + "not finite";
      }
      if (std::fabs(glm::length(v.normal) - 1.0f) > 1e-4f) return where + "normal not unit length";
      for (int c = 0; c < 4; ++c) {
        if (!std::isfinite(v.color[c])) return where + "colour not finite";
      }
      if (!std::isfinite(v.uv.x) || !std::isfinite(v.uv.y)) return where + "uv not finite";
      lo = glm::min(lo, v.position);
      hi = glm::max(hi, v.position);
    }
  }
  const glm::vec3 size = hi - lo, centre = (lo + hi) * 0.5f;
  const float extent = std::max(size.x, std::max(size.y, size.z));
  if (std::fabs(extent - 1.0f) > 1e-5f) return "largest extent is " + std::to_string(extent);
  if (glm::length(centre) > 1e-5f) return "not centred";
  for (const gd::Image& img : m.images) {
    if (img.width < 1 || img.height < 1 ||
        img.rgba.size() !=
            static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 4) {
      return "image size";
    }
  }
  return std::string();
}

std::size_t triangle_total(const gd::Model& m) {
  std::size_t n = 0;
  for (const gd::Primitive& p : m.primitives) n += p.indices.size() / 3;
  return n;
}

}  // namespace gd::test
