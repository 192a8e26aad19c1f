// The loading pipeline, in the order the checks must happen:
//   1. read the file ourselves (regular file, size cap), find GLB or JSON by content;
//   2. check the GLB container and pre-scan the JSON (json_prescan.h) before tinygltf runs, because
//      tinygltf opens files and decodes images while it parses;
//   3. let tinygltf parse with our confined filesystem callbacks and our image decoder;
//   4. validate what tinygltf produced, build the triangle lists, fit the unit box.
// Every internal Problem becomes one LoadError line here, as does any other exception (bad_alloc
// included), so a caller sees exactly one exception type.
#include "asset/gltf_loader.h"

#include <filesystem>
#include <new>
#include <vector>

#include <tiny_gltf.h>

#include "asset/confined_fs.h"
#include "asset/file_read.h"
#include "asset/fit.h"
#include "asset/glb_container.h"
#include "asset/gltf_validate.h"
#include "asset/image_decode.h"
#include "asset/json_prescan.h"
#include "asset/limits.h"
#include "asset/node_walk.h"
#include "asset/problem.h"

namespace gd {

namespace {

using asset::fail;

bool is_json_space(unsigned char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// True when the first byte after an optional UTF-8 byte order mark and whitespace opens a JSON
// object.
bool looks_like_json_object(const unsigned char* data, std::size_t size) {
  std::size_t i = 0;
  if (size >= 3 && data[0] == 0xEF && data[1] == 0xBB && data[2] == 0xBF) i = 3;
  while (i < size && is_json_space(data[i])) ++i;
  return i < size && data[i] == '{';
}

// `owned`, when given, holds `data` and is freed once tinygltf has its own copy of the buffers: a
// large model then builds its meshes in the memory the file bytes had (no new pages to fault in).
Model load_bytes(const unsigned char* data, std::size_t size, const std::string& name,
                 const std::string& base_dir, std::vector<unsigned char>* owned = nullptr) {
  if (data == nullptr || size == 0) fail("file is empty");
  if (size > asset::kMaxFileBytes) {
    fail("file is too large (" + std::to_string(size) + " bytes; the limit is " +
         std::to_string(asset::kMaxFileBytes) + ")");
  }
  asset::PrescanInput scan;
  scan.external_files_allowed = !base_dir.empty();
  if (asset::has_glb_magic(data, size)) {
    const asset::GlbChunks chunks = asset::parse_glb(data, size);
    scan.is_glb = true;
    scan.json = reinterpret_cast<const char*>(chunks.json);
    scan.size = chunks.json_size;
    scan.glb_bin_size = chunks.bin ? chunks.bin_size : 0;
  } else if (looks_like_json_object(data, size)) {
    scan.json = reinterpret_cast<const char*>(data);
    scan.size = size;
  } else {
    fail("not a glTF file: it starts with neither the GLB magic \"glTF\" nor a JSON object");
  }
  asset::prescan_json(scan);

  asset::ConfinedFs fs;
  fs.base_dir = base_dir;
  asset::ImageBudget budget;
  tinygltf::TinyGLTF parser;
  parser.SetFsCallbacks(asset::confined_fs_callbacks(&fs));
  parser.SetImageLoader(&asset::decode_image_rgba8, &budget);
  tinygltf::Model parsed;
  std::string err, warn;
  // size <= kMaxFileBytes < 2^32, so the casts to tinygltf's unsigned int are exact.
  const bool ok =
      scan.is_glb
          ? parser.LoadBinaryFromMemory(&parsed, &err, &warn, data, static_cast<unsigned int>(size),
                                        base_dir)
          : parser.LoadASCIIFromString(&parsed, &err, &warn, reinterpret_cast<const char*>(data),
                                       static_cast<unsigned int>(size), base_dir);
  // tinygltf sometimes records an error and carries on (a primitive it could not parse is dropped),
  // so any error text counts as failure.
  if (!ok || !err.empty()) {
    if (!fs.last_refusal.empty()) fail(fs.last_refusal);
    const std::string line = asset::first_line(err);
    fail("tinygltf: " + (line.empty() ? std::string("failed without a message") : line));
  }
  if (owned != nullptr) std::vector<unsigned char>().swap(*owned);

  asset::validate_model(parsed);
  Model model;
  model.source = name;
  asset::build_scene(parsed, warn, model);
  asset::fit_unit_box(model);
  return model;
}

// Runs `load` and turns whatever it throws into LoadError("NAME: problem").
template <typename F>
Model guarded(const std::string& name, F&& load) {
  auto error = [&name](const std::string& problem) {
    return LoadError(asset::one_line(name + ": " + problem));
  };
  try {
    return load();
  } catch (const asset::Problem& p) {
    throw error(p.what());
  } catch (const LoadError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw error("out of memory");
  } catch (const std::exception& e) {
    throw error(std::string("internal error: ") + e.what());
  } catch (...) {
    throw error("internal error");
  }
}

}  // namespace

Model load_model(const std::string& path) {
  return guarded(path, [&]() {
    std::vector<unsigned char> bytes;
    std::string why;
    if (!asset::read_regular_file(path, asset::kMaxFileBytes, bytes, why)) fail(why);
    // External files live next to the model; "model.gltf" alone means the current folder.
    std::string base = std::filesystem::path(path).parent_path().string();
    if (base.empty()) base = ".";
    return load_bytes(bytes.data(), bytes.size(), path, base, &bytes);
  });
}

Model load_model_from_memory(const unsigned char* data, std::size_t size, const std::string& name,
                             const std::string& base_dir) {
  return guarded(name, [&]() { return load_bytes(data, size, name, base_dir); });
}

}  // namespace gd
