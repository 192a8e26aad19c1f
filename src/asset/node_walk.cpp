// See node_walk.h. Per primitive instance: read and range-check the indices, unroll strips and
// fans, keep only the vertices the triangles use, carry positions through the node's world matrix
// and normals through its normal matrix (flipping the winding when the matrix mirrors, as glTF
// requires), and mark a primitive without normals flat (the renderer shades it with its face
// normals, glTF's flat normals).
#include "asset/node_walk.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "asset/accessor_read.h"
#include "asset/gltf_validate.h"
#include "asset/image_decode.h"
#include "asset/limits.h"
#include "asset/normals.h"
#include "asset/problem.h"
#include "asset/triangulate.h"

namespace gd::asset {

namespace {

// Reads `count` floats of each used vertex of an attribute (missing components stay 1: glTF's
// colours without alpha), refusing NaN and infinities by the attribute's name; `set(j, v)`
// stores what vertex j got.
template <typename Set>
void read_vertices(const AccessorView& a, const std::vector<std::uint32_t>& used, int count,
                   const std::string& what, const std::string& name, Set set) {
  for (std::size_t j = 0; j < used.size(); ++j) {
    float v[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    read_floats(a, used[j], v, count);
    for (int k = 0; k < count; ++k)
      if (!std::isfinite(v[k]))
        fail(what + ": " + name + " of vertex " + std::to_string(used[j]) + " is NaN or infinite");
    set(j, v);
  }
}

bool finite3(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

struct Builder {
  tinygltf::Model& model;
  const std::string& warnings;
  gd::Model& out;
  std::size_t total_vertices = 0;
  std::size_t total_indices = 0;
  std::map<int, int> image_slot;  // glTF image index -> index in out.images

  Builder(tinygltf::Model& m, const std::string& w, gd::Model& o) : model(m), warnings(w), out(o) {}

  // Reserves room in the output caps before anything is allocated.
  void reserve(std::size_t vertices, std::size_t indices) {
    if (vertices > kMaxTotalVertices - total_vertices) {
      fail("the model has more than " + std::to_string(kMaxTotalVertices) +
           " vertices once every node's copy is counted (the limit)");
    }
    if (indices > kMaxTotalIndices - total_indices) {
      fail("the model has more than " + std::to_string(kMaxTotalIndices / 3) +
           " triangles (the limit)");
    }
    total_vertices += vertices;
    total_indices += indices;
  }

  int image_for(int texture, int material) {
    const tinygltf::Texture& tex = model.textures[static_cast<std::size_t>(texture)];
    if (tex.source < 0)
      return -1;  // e.g. only an extension source (KHR_texture_basisu): untextured
    auto found = image_slot.find(tex.source);
    if (found != image_slot.end()) return found->second;
    tinygltf::Image& img = model.images[static_cast<std::size_t>(tex.source)];
    gd::Image rgba;
    if (img.image.empty()) {
      std::string why = first_line(warnings);
      fail("image " + std::to_string(tex.source) + (img.uri.empty() ? "" : " " + quoted(img.uri)) +
           " used by material " + std::to_string(material) + " could not be loaded" +
           (why.empty() ? "" : " (" + why + ")"));
    }
    const std::size_t expected = static_cast<std::size_t>(img.width > 0 ? img.width : 0) *
                                 static_cast<std::size_t>(img.height > 0 ? img.height : 0) * 4;
    if (img.component == 4 && img.bits == 8 && img.image.size() == expected && expected > 0) {
      rgba.rgba = std::move(img.image);  // already RGBA8 (decode_image_rgba8 made it)
    } else if (!to_rgba8(img.width, img.height, img.component, img.bits, img.image, rgba.rgba)) {
      fail("image " + std::to_string(tex.source) + " has an unusable pixel format");
    }
    rgba.width = img.width;
    rgba.height = img.height;
    out.images.push_back(std::move(rgba));
    const int slot = static_cast<int>(out.images.size() - 1);
    image_slot[tex.source] = slot;
    return slot;
  }

  void add_primitive(std::size_t mesh, std::size_t p, const glm::dmat4& world) {
    const tinygltf::Primitive& prim = model.meshes[mesh].primitives[p];
    if (prim.mode < kModeTriangles) return;  // points and lines: nothing to shade
    const std::string what = "mesh " + std::to_string(mesh) + " primitive " + std::to_string(p);
    if (out.primitives.size() >= kMaxTotalPrimitives) {
      fail("the model has more than " + std::to_string(kMaxTotalPrimitives) +
           " primitives (the limit)");
    }
    const AccessorView pos = view_accessor(model, prim.attributes.at("POSITION"));
    const std::size_t n = pos.count;

    // Indices, each checked against the vertex count.
    std::vector<std::uint32_t> source;
    if (prim.indices >= 0) {
      const AccessorView iv = view_accessor(model, prim.indices);
      source.resize(iv.count);
      for (std::size_t i = 0; i < iv.count; ++i) {
        const std::uint32_t k = read_index(iv, i);
        if (k >= n) {
          fail(what + ": index " + std::to_string(k) + " (at position " + std::to_string(i) +
               ") is >= the vertex count " + std::to_string(n));
        }
        source[i] = k;
      }
    } else {
      source.resize(n);
      for (std::size_t i = 0; i < n; ++i) source[i] = static_cast<std::uint32_t>(i);
    }
    const std::size_t triangles = triangle_count(prim.mode, source.size());
    if (triangles == 0) return;
    const bool has_normals = prim.attributes.count("NORMAL") != 0;
    reserve(std::min(n, triangles * 3), triangles * 3);
    std::vector<std::uint32_t> tris = triangle_list(prim.mode, std::move(source));

    const glm::dmat3 linear(world);
    if (glm::determinant(linear) < 0.0) {
      // A mirroring transform turns counter-clockwise triangles clockwise; swap two corners back.
      for (std::size_t t = 0; t + 2 < tris.size(); t += 3) std::swap(tris[t + 1], tris[t + 2]);
    }

    // Keep only the vertices the triangles use (unused ones would still count in the bounding box),
    // in accessor order, so that vertex i of a fully used accessor stays vertex i.
    constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> remap(n, kUnused);
    for (std::uint32_t k : tris) remap[k] = 0;
    std::vector<std::uint32_t> used;
    for (std::size_t i = 0; i < n; ++i) {
      if (remap[i] != kUnused) {
        remap[i] = static_cast<std::uint32_t>(used.size());
        used.push_back(static_cast<std::uint32_t>(i));
      }
    }
    for (std::uint32_t& k : tris) k = remap[k];
    remap.clear();
    remap.shrink_to_fit();

    gd::Primitive outp;
    outp.vertices.resize(used.size());
    read_vertices(pos, used, 3, what, "POSITION", [&](std::size_t j, const float* v) {
      const glm::dvec4 w = world * glm::dvec4(v[0], v[1], v[2], 1.0);
      const glm::vec3 p(w);
      if (!finite3(p))
        fail(what + ": POSITION of vertex " + std::to_string(used[j]) +
             " is not finite after the node transforms");
      outp.vertices[j].position = p;
    });

    bool bad_normals = false;
    if (has_normals) {
      const AccessorView nv = view_accessor(model, prim.attributes.at("NORMAL"));
      const glm::dmat3 nm = normal_matrix(linear);
      const glm::vec3 no_normal(0.0f);
      read_vertices(nv, used, 3, what, "NORMAL", [&](std::size_t j, const float* v) {
        const glm::vec3 u = unit_or(nm * glm::dvec3(v[0], v[1], v[2]), no_normal);
        bad_normals = bad_normals || u == no_normal;
        outp.vertices[j].normal = u;
      });
    }

    if (auto it = prim.attributes.find("COLOR_0"); it != prim.attributes.end()) {
      const AccessorView cv = view_accessor(model, it->second);
      read_vertices(cv, used, cv.components, what, "COLOR_0", [&](std::size_t j, const float* c) {
        outp.vertices[j].color = glm::vec4(c[0], c[1], c[2], c[3]);
      });
    }

    int texcoord_set = 0;
    if (prim.material >= 0) {
      const tinygltf::Material& mat = model.materials[static_cast<std::size_t>(prim.material)];
      // The spec bounds each factor to [0, 1]; clamping (rather than refusing) forgives exporters
      // that write 1.0000001, and keeps 1e300 from becoming an infinite float.
      const std::vector<double>& f = mat.pbrMetallicRoughness.baseColorFactor;
      auto unit = [](double x) { return static_cast<float>(std::clamp(x, 0.0, 1.0)); };
      outp.base_color = glm::vec4(unit(f[0]), unit(f[1]), unit(f[2]), unit(f[3]));
      outp.double_sided = mat.doubleSided;
      const tinygltf::TextureInfo& tex = mat.pbrMetallicRoughness.baseColorTexture;
      if (tex.index >= 0) {
        outp.image = image_for(tex.index, prim.material);
        texcoord_set = tex.texCoord;
      }
    }
    if (auto it = prim.attributes.find(texcoord_name(texcoord_set)); it != prim.attributes.end()) {
      const AccessorView tv = view_accessor(model, it->second);
      read_vertices(
          tv, used, 2, what, texcoord_name(texcoord_set),
          [&](std::size_t j, const float* t) { outp.vertices[j].uv = glm::vec2(t[0], t[1]); });
    }

    outp.indices = std::move(tris);
    outp.flat_normals = !has_normals;
    if (bad_normals) {
      // Some NORMAL values were zero (or collapsed by a zero scale): use the surface's own normals
      // there.
      const std::vector<glm::vec3> smooth = smooth_normals(outp.vertices, outp.indices);
      for (std::size_t j = 0; j < outp.vertices.size(); ++j) {
        if (outp.vertices[j].normal == glm::vec3(0.0f)) outp.vertices[j].normal = smooth[j];
      }
    }
    out.primitives.push_back(std::move(outp));
  }
};

}  // namespace

void build_scene(tinygltf::Model& model, const std::string& warnings, gd::Model& out) {
  Builder b(model, warnings, out);
  struct Visit {
    int node;
    glm::dmat4 parent_world;
    std::size_t depth;
  };
  std::vector<bool> visited(model.nodes.size(), false);
  const std::vector<int> roots = scene_roots(model);
  std::vector<Visit> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it)
    stack.push_back({*it, glm::dmat4(1.0), 0});
  while (!stack.empty()) {
    const Visit v = stack.back();
    stack.pop_back();
    const auto index = static_cast<std::size_t>(v.node);
    // validate_model() already rejected cycles and shared children; the visited set and the depth
    // cap make this walk terminate even if it had not.
    if (visited[index])
      fail("node " + std::to_string(index) + " is reached twice (a cycle or a shared child)");
    if (v.depth >= kMaxNodeDepth)
      fail("nodes nest deeper than " + std::to_string(kMaxNodeDepth) + " levels");
    visited[index] = true;
    const tinygltf::Node& node = model.nodes[index];
    const glm::dmat4 world = v.parent_world * local_transform(node);
    if (node.mesh >= 0) {
      const auto mesh = static_cast<std::size_t>(node.mesh);
      for (std::size_t p = 0; p < model.meshes[mesh].primitives.size(); ++p)
        b.add_primitive(mesh, p, world);
    }
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) {
      stack.push_back({*it, world, v.depth + 1});
    }
  }
  if (out.primitives.empty()) {
    fail("the scene has no triangles to show (no meshes, or only points and lines)");
  }
}

}  // namespace gd::asset
