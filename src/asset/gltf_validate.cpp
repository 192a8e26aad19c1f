// See gltf_validate.h.
#include "asset/gltf_validate.h"

#include <cmath>
#include <set>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "asset/accessor_read.h"
#include "asset/limits.h"
#include "asset/problem.h"
#include "asset/triangulate.h"

namespace gd::asset {

namespace {

std::string str(std::size_t i) { return std::to_string(i); }
std::string str(int i) { return std::to_string(i); }

bool all_finite(const std::vector<double>& v) {
  for (double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

// A reference to element `index` of an array of `size`: -1 (absent) is allowed when `optional`.
void check_ref(int index, std::size_t size, bool optional, const std::string& what,
               const std::string& target) {
  if (optional && index == -1) return;
  if (index < 0 || static_cast<std::size_t>(index) >= size) {
    fail(what + " refers to " + target + " " + str(index) + ", which does not exist (" + str(size) +
         " " + target + (size == 1 ? "" : "s") + ")");
  }
}

bool is_unsigned_normalized(const AccessorView& v) {
  return v.normalized && (v.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                          v.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
}

void check_attribute_format(const std::string& what, const std::string& semantic,
                            const AccessorView& v) {
  const bool is_float = v.component_type == TINYGLTF_COMPONENT_TYPE_FLOAT;
  bool ok = true;
  std::string want;
  if (semantic == "POSITION" || semantic == "NORMAL") {
    ok = v.type == TINYGLTF_TYPE_VEC3 && is_float;
    want = "VEC3 of FLOAT";
  } else if (semantic == "COLOR_0") {
    ok = (v.type == TINYGLTF_TYPE_VEC3 || v.type == TINYGLTF_TYPE_VEC4) &&
         (is_float || is_unsigned_normalized(v));
    want = "VEC3/VEC4 of FLOAT or normalized UNSIGNED_BYTE/UNSIGNED_SHORT";
  } else if (semantic.rfind("TEXCOORD_", 0) == 0) {
    ok = v.type == TINYGLTF_TYPE_VEC2 && (is_float || is_unsigned_normalized(v));
    want = "VEC2 of FLOAT or normalized UNSIGNED_BYTE/UNSIGNED_SHORT";
  }
  if (!ok) {
    fail(what + ": " + semantic + " is " + describe_format(v) + " (accessor " + str(v.index) +
         "); it must be " + want);
  }
}

void check_primitive(const tinygltf::Model& model, std::size_t mesh, std::size_t p) {
  const tinygltf::Primitive& prim = model.meshes[mesh].primitives[p];
  const std::string what = "mesh " + str(mesh) + " primitive " + str(p);
  if (prim.mode < kModePoints || prim.mode > kModeTriangleFan) {
    fail(what + ": mode " + str(prim.mode) + " is not a glTF primitive mode (0..6)");
  }
  check_ref(prim.material, model.materials.size(), true, what, "material");
  std::size_t count = 0;
  for (const auto& [semantic, index] : prim.attributes) {
    const AccessorView v = view_accessor(model, index);
    check_attribute_format(what, semantic, v);
    if (count != 0 && v.count != count) {
      fail(what + ": attribute " + semantic + " has " + str(v.count) +
           " elements, the others have " + str(count));
    }
    count = v.count;
  }
  const bool draws_triangles = prim.mode >= kModeTriangles;
  if (draws_triangles && prim.attributes.find("POSITION") == prim.attributes.end()) {
    fail(what + " has no POSITION attribute");
  }
  if (prim.mode == kModeTriangles) {
    // Indices, or else vertices, come in threes.
    const std::size_t n = prim.indices >= 0 ? view_accessor(model, prim.indices).count : count;
    if (n % 3 != 0) {
      fail(what + ": TRIANGLES primitive has " + str(n) +
           (prim.indices >= 0 ? " indices" : " vertices") + ", not a multiple of 3");
    }
  }
  if (prim.indices >= 0) {
    const AccessorView v = view_accessor(model, prim.indices);
    const bool unsigned_int = v.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                              v.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                              v.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    if (v.type != TINYGLTF_TYPE_SCALAR || !unsigned_int || v.normalized) {
      fail(what + ": indices are " + describe_format(v) + " (accessor " + str(v.index) +
           "); they must be SCALAR of UNSIGNED_BYTE/UNSIGNED_SHORT/UNSIGNED_INT");
    }
  } else if (prim.indices != -1) {
    fail(what + ": indices accessor " + str(prim.indices) + " does not exist");
  }
  if (draws_triangles && prim.material >= 0) {
    // A texture needs the texture coordinates it names.
    const tinygltf::TextureInfo& tex = model.materials[static_cast<std::size_t>(prim.material)]
                                           .pbrMetallicRoughness.baseColorTexture;
    if (tex.index >= 0 &&
        prim.attributes.find(texcoord_name(tex.texCoord)) == prim.attributes.end()) {
      fail(what + ": its material's baseColorTexture uses " + texcoord_name(tex.texCoord) +
           ", which the primitive does not have");
    }
  }
}

void check_materials(const tinygltf::Model& model) {
  for (std::size_t i = 0; i < model.materials.size(); ++i) {
    const std::string what = "material " + str(i);
    const tinygltf::PbrMetallicRoughness& pbr = model.materials[i].pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() != 4 || !all_finite(pbr.baseColorFactor)) {
      fail(what + ": baseColorFactor must be 4 finite numbers");
    }
    const tinygltf::TextureInfo& tex = pbr.baseColorTexture;
    check_ref(tex.index, model.textures.size(), true, what + " baseColorTexture", "texture");
    if (tex.index >= 0 && (tex.texCoord < 0 || tex.texCoord > 255)) {
      fail(what + ": baseColorTexture.texCoord " + str(tex.texCoord) + " is out of range");
    }
  }
  for (std::size_t i = 0; i < model.textures.size(); ++i) {
    check_ref(model.textures[i].source, model.images.size(), true, "texture " + str(i), "image");
  }
}

void check_node(const tinygltf::Model& model, std::size_t i) {
  const tinygltf::Node& n = model.nodes[i];
  const std::string what = "node " + str(i);
  check_ref(n.mesh, model.meshes.size(), true, what, "mesh");
  auto sized = [&](const std::vector<double>& v, std::size_t len, const char* name) {
    if (!v.empty() && v.size() != len) {
      fail(what + ": " + name + " has " + str(v.size()) + " numbers, not " + str(len));
    }
    if (!all_finite(v)) fail(what + ": " + name + " is not finite");
  };
  sized(n.matrix, 16, "matrix");
  sized(n.translation, 3, "translation");
  sized(n.rotation, 4, "rotation");
  sized(n.scale, 3, "scale");
  if (n.rotation.size() == 4) {
    const double len2 = n.rotation[0] * n.rotation[0] + n.rotation[1] * n.rotation[1] +
                        n.rotation[2] * n.rotation[2] + n.rotation[3] * n.rotation[3];
    if (!(len2 > 1e-12) || !std::isfinite(len2))
      fail(what + ": rotation quaternion has zero (or not finite) length");
  }
}

// One parent per node, no cycles, a bounded depth. parent[i] is -1 for a root.
void check_node_graph(const tinygltf::Model& model, std::vector<int>& parent) {
  const std::size_t n = model.nodes.size();
  parent.assign(n, -1);
  for (std::size_t p = 0; p < n; ++p) {
    for (int c : model.nodes[p].children) {
      if (c < 0 || static_cast<std::size_t>(c) >= n) {
        fail("node " + str(p) + " has child " + str(c) + ", which does not exist (" + str(n) +
             " nodes)");
      }
      const auto child = static_cast<std::size_t>(c);
      if (child == p) fail("node " + str(p) + " is its own child (a node cycle)");
      if (parent[child] == static_cast<int>(p)) {
        fail("node " + str(c) + " is listed twice as a child of node " + str(p));
      }
      if (parent[child] != -1) {
        fail("node " + str(c) + " has two parents (nodes " + str(parent[child]) + " and " + str(p) +
             ")");
      }
      parent[child] = static_cast<int>(p);
    }
  }
  // With one parent each, the graph is a forest unless following parents from some node comes back
  // to a node on the same path. state: 0 unseen, 1 on the current path, 2 known to reach a root.
  std::vector<unsigned char> state(n, 0);
  std::vector<std::size_t> depth(n, 0);
  std::vector<std::size_t> path;
  for (std::size_t start = 0; start < n; ++start) {
    path.clear();
    int x = static_cast<int>(start);
    while (x != -1 && state[static_cast<std::size_t>(x)] == 0) {
      state[static_cast<std::size_t>(x)] = 1;
      path.push_back(static_cast<std::size_t>(x));
      x = parent[static_cast<std::size_t>(x)];
    }
    if (x != -1 && state[static_cast<std::size_t>(x)] == 1) {
      fail("node " + str(x) + " is its own ancestor (a node cycle)");
    }
    // Depths, from the known end of the path down to `start`.
    std::size_t d = x == -1 ? 0 : depth[static_cast<std::size_t>(x)] + 1;
    for (auto it = path.rbegin(); it != path.rend(); ++it, ++d) {
      if (d >= kMaxNodeDepth) {
        fail("node " + str(*it) + " is nested deeper than " + str(kMaxNodeDepth) + " levels");
      }
      depth[*it] = d;
      state[*it] = 2;
    }
  }
}

void check_scenes(const tinygltf::Model& model, const std::vector<int>& parent) {
  if (model.defaultScene != -1) {
    check_ref(model.defaultScene, model.scenes.size(), false, "the default 'scene'", "scene");
  }
  for (std::size_t s = 0; s < model.scenes.size(); ++s) {
    std::set<int> seen;
    const std::string what = "scene " + str(s);
    for (int r : model.scenes[s].nodes) {
      check_ref(r, model.nodes.size(), false, what, "node");
      if (!seen.insert(r).second) fail(what + " lists node " + str(r) + " twice");
      if (parent[static_cast<std::size_t>(r)] != -1) {
        fail(what + " lists node " + str(r) + " as a root, but it is a child of node " +
             str(parent[static_cast<std::size_t>(r)]));
      }
    }
  }
}

}  // namespace

std::string texcoord_name(int set) { return "TEXCOORD_" + std::to_string(set); }

void validate_model(const tinygltf::Model& model) {
  if (model.nodes.size() > kMaxNodes) {
    fail("too many nodes: " + str(model.nodes.size()) + " (limit " + str(kMaxNodes) + ")");
  }
  std::size_t total = 0;
  for (const tinygltf::Buffer& b : model.buffers) {
    if (!checked_add(total, b.data.size(), &total) || total > kMaxBufferBytes) {
      fail("buffers total more than " + str(kMaxBufferBytes) + " bytes (the limit)");
    }
  }
  // Every accessor, used or not, lies inside its bufferView and buffer.
  for (std::size_t i = 0; i < model.accessors.size(); ++i)
    view_accessor(model, static_cast<int>(i));
  for (std::size_t m = 0; m < model.meshes.size(); ++m) {
    for (std::size_t p = 0; p < model.meshes[m].primitives.size(); ++p)
      check_primitive(model, m, p);
  }
  check_materials(model);
  for (std::size_t i = 0; i < model.nodes.size(); ++i) check_node(model, i);
  std::vector<int> parent;
  check_node_graph(model, parent);
  check_scenes(model, parent);
}

std::vector<int> scene_roots(const tinygltf::Model& model) {
  if (model.scenes.empty()) {
    // No scenes: draw every node that has no parent.
    std::vector<bool> is_child(model.nodes.size(), false);
    for (const tinygltf::Node& n : model.nodes) {
      for (int c : n.children) is_child[static_cast<std::size_t>(c)] = true;
    }
    std::vector<int> roots;
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
      if (!is_child[i]) roots.push_back(static_cast<int>(i));
    }
    if (roots.empty()) fail("the file has no nodes, so there is nothing to show");
    return roots;
  }
  const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
  const std::vector<int>& roots = model.scenes[static_cast<std::size_t>(scene)].nodes;
  if (roots.empty()) fail("scene " + str(scene) + " has no nodes, so there is nothing to show");
  return roots;
}

glm::dmat4 local_transform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());  // column-major, as glTF
  glm::dmat4 m(1.0);
  if (node.translation.size() == 3) {
    m = glm::translate(m,
                       glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
  }
  if (node.rotation.size() == 4) {
    // glTF stores [x, y, z, w]; glm::dquat's constructor takes (w, x, y, z).
    const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    m = m * glm::mat4_cast(glm::normalize(q));
  }
  if (node.scale.size() == 3)
    m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  return m;
}

}  // namespace gd::asset
