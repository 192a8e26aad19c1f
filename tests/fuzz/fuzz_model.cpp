// Fuzz target for the glTF loader: the bytes are a whole model file, loaded from memory with no
// folder (base_dir empty: only data: URIs and the GLB BIN chunk can be followed), through every
// check of ours (GLB container, JSON pre-scan, URI policy, tinygltf, validation, scene build, fit).
//
// Built twice from this file: fuzz_gltf takes only inputs that are not GLB (JSON text) and
// fuzz_glb only GLB (the "glTF" magic), so that each corpus stays about one format; the other
// inputs are rejected (-1: not kept in the corpus). Properties checked beyond "no crash":
//   - the only exception is gd::LoadError, and its what() is one clean line "NAME: problem";
//   - a model that loads keeps every invariant the renderer relies on (model.h).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "asset/gltf_loader.h"
#include "fuzz_check.h"

#ifndef GIMBAL_FUZZ_GLB
#error "define GIMBAL_FUZZ_GLB to 0 (fuzz_gltf) or 1 (fuzz_glb)"
#endif

namespace {

const std::string kName = GIMBAL_FUZZ_GLB ? "fuzz.glb" : "fuzz.gltf";

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void check_model(const gd::Model& m) {
  using gd::fuzz::broken;
  if (m.source != kName) broken("Model::source", m.source);
  if (m.primitives.empty()) broken("model", "loaded with no primitives");
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (std::size_t p = 0; p < m.primitives.size(); ++p) {
    const gd::Primitive& prim = m.primitives[p];
    const std::string where = "primitive " + std::to_string(p);
    if (prim.indices.empty() || prim.indices.size() % 3 != 0)
      broken("index count", where + ": " + std::to_string(prim.indices.size()));
    for (std::uint32_t i : prim.indices) {
      if (i >= prim.vertices.size())
        broken("index range",
               where + ": " + std::to_string(i) + " >= " + std::to_string(prim.vertices.size()));
    }
    if (prim.image < -1 || prim.image >= static_cast<int>(m.images.size()))
      broken("image index", where + ": " + std::to_string(prim.image));
    for (int c = 0; c < 4; ++c) {
      if (!std::isfinite(prim.base_color[c])) broken("base colour", where + ": not finite");
    }
    for (const gd::Vertex& v : prim.vertices) {
      if (!finite(v.position) || !finite(v.normal)) broken("vertex", where + ": not finite");
      if (std::fabs(glm::length(v.normal) - 1.0f) > 1e-3f)
        broken("normal", where + ": length " + std::to_string(glm::length(v.normal)));
      for (int c = 0; c < 4; ++c) {
        if (!std::isfinite(v.color[c])) broken("colour", where + ": not finite");
      }
      if (!std::isfinite(v.uv.x) || !std::isfinite(v.uv.y)) broken("uv", where + ": not finite");
      lo = glm::min(lo, v.position);
      hi = glm::max(hi, v.position);
    }
  }
  // Centred and scaled to a largest extent of 1 (model.h); the fit is computed in double, so only
  // float rounding of the result is allowed for.
  const glm::vec3 size = hi - lo;
  const float extent = std::max(size.x, std::max(size.y, size.z));
  if (!(std::fabs(extent - 1.0f) <= 1e-4f))
    broken("fit", "largest extent " + std::to_string(extent));
  const glm::vec3 centre = (lo + hi) * 0.5f;
  if (!(glm::length(centre) <= 1e-4f)) broken("fit", "not centred");
  for (const gd::Image& img : m.images) {
    if (img.width < 1 || img.height < 1 ||
        img.rgba.size() != static_cast<std::size_t>(img.width) * img.height * 4)
      broken("image", std::to_string(img.width) + "x" + std::to_string(img.height) + ", " +
                          std::to_string(img.rgba.size()) + " bytes");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  if (glb != static_cast<bool>(GIMBAL_FUZZ_GLB)) return -1;
  try {
    check_model(gd::load_model_from_memory(data, size, kName, ""));
  } catch (const gd::LoadError& e) {
    const std::string what = e.what();
    if (what.rfind(kName + ": ", 0) != 0 || what.size() <= kName.size() + 2)
      gd::fuzz::broken("LoadError must be \"NAME: problem\"", what);
    if (!gd::fuzz::is_one_clean_line(what))
      gd::fuzz::broken("LoadError must be one clean line", what);
  }
  // Any other exception escapes and libFuzzer reports it: load_model_from_memory promises
  // LoadError.
  return 0;
}
