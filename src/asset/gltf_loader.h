// glTF 2.0 loader: a .gltf or .glb file -> gd::Model (model.h), with every transform baked in, the
// model centred and scaled to a largest extent of 1, and images decoded to RGBA8.
//
// The file is untrusted: any failure, including a malformed or hostile file, is a gd::LoadError
// whose what() is one line "NAME: problem". Nothing outside the model's own folder is ever opened
// (see uri_policy.h), and every size in the file is capped (see limits.h).
#pragma once

#include <cstddef>
#include <string>

#include "asset/model.h"

namespace gd {

// Loads the .gltf or .glb at `path`. External buffers and images may be files in the folder of
// `path` or below it. The format is taken from the content (the GLB magic "glTF"), not from the
// extension. Throws LoadError("PATH: problem").
Model load_model(const std::string& path);

// Loads a model from memory (for fuzzing and for embedded assets). `name` is used in messages and
// as Model::source. External files are looked up in `base_dir`; an empty base_dir allows none (only
// data: URIs and the GLB BIN chunk). Throws LoadError("NAME: problem").
Model load_model_from_memory(const unsigned char* data, std::size_t size, const std::string& name,
                             const std::string& base_dir);

}  // namespace gd
