// Scene -> gd::Model: walks the node tree of the chosen scene and bakes every mesh primitive it
// meets into world-space triangle lists (model.h). Call after validate_model().
#pragma once

#include <string>

#include <tiny_gltf.h>

#include "asset/model.h"

namespace gd::asset {

// Fills out.primitives and out.images (RGBA8). Primitives come in walk order: the scene's root
// nodes as listed, each node before its children, children as listed, a mesh's primitives in order.
// Point and line primitives are skipped. `warnings` is tinygltf's warning text, quoted when an
// image that a material uses failed to load. Throws Problem; the model is not yet centred or
// scaled.
void build_scene(tinygltf::Model& model, const std::string& warnings, gd::Model& out);

}  // namespace gd::asset
