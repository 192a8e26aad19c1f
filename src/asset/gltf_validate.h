// Our checks on the tinygltf::Model, after tinygltf parsed the file: tinygltf itself is not trusted
// to have checked any index, size or reference, so everything we later follow is checked here once.
#pragma once

#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/glm.hpp>

namespace gd::asset {

// Throws Problem on the first thing that is wrong: a reference to something that does not exist, an
// accessor outside its bufferView or buffer, an attribute with the wrong type, a primitive mode
// outside 0..6, a node with two parents or in a cycle, a non-finite transform, a scene root that is
// a child.
void validate_model(const tinygltf::Model& model);

// The root nodes to draw: the default scene's, else scene 0's, else (no scenes) every node without
// a parent. Throws Problem when that is empty. Call after validate_model().
std::vector<int> scene_roots(const tinygltf::Model& model);

// The node's local transform: its matrix, or T * R * S with the glTF rotation [x, y, z, w] taken as
// glm::dquat(w, x, y, z) and normalised. Call after validate_model().
glm::dmat4 local_transform(const tinygltf::Node& node);

// "TEXCOORD_<n>" for the texture coordinate set n.
std::string texcoord_name(int set);

}  // namespace gd::asset
