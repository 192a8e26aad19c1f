// See json_prescan.h for why this exists. Element names in messages follow the JSON
// ("meshes[0].primitives[1].mode"), so a user can find the culprit in the file.
#include "asset/json_prescan.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "asset/limits.h"
#include "asset/problem.h"
#include "asset/uri_policy.h"

namespace gd::asset {

namespace {

using nlohmann::json;

// tinygltf stores indices in `int`: anything above this would be truncated.
constexpr std::int64_t kMaxIndex = std::numeric_limits<std::int32_t>::max();

std::string at(const std::string& where, const char* key) { return where + "." + key; }
std::string at(const std::string& where, std::size_t i) {
  return where + "[" + std::to_string(i) + "]";
}

// A short description of a JSON value for a message (never dumps a large value whole).
std::string describe(const json& v) {
  if (v.is_object()) return "an object";
  if (v.is_array()) return "an array";
  if (v.is_string()) return "the string " + quoted(v.get_ref<const std::string&>());
  return v.dump();  // number, boolean or null: short
}

const json* member(const json& obj, const char* key) {
  auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

void need_object(const json& v, const std::string& where) {
  if (!v.is_object()) fail(where + " must be a JSON object, not " + describe(v));
}

// The integer value of v when it is a JSON integer in [lo, hi]; fails otherwise.
std::int64_t integer_in(const json& v, const std::string& where, std::int64_t lo, std::int64_t hi) {
  std::int64_t value = 0;
  if (v.is_number_unsigned()) {
    const std::uint64_t u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(hi)) {
      fail(where + " = " + std::to_string(u) + " is too large (limit " + std::to_string(hi) + ")");
    }
    value = static_cast<std::int64_t>(u);
  } else if (v.is_number_integer()) {
    value = v.get<std::int64_t>();
  } else {
    fail(where + " must be an integer, not " + describe(v));
  }
  if (value < lo) fail(where + " = " + std::to_string(value) + " must be >= " + std::to_string(lo));
  if (value > hi) {
    fail(where + " = " + std::to_string(value) + " is too large (limit " + std::to_string(hi) +
         ")");
  }
  return value;
}

// An optional index property: -1 when absent.
std::int64_t optional_index(const json& obj, const char* key, const std::string& where) {
  const json* v = member(obj, key);
  return v ? integer_in(*v, at(where, key), 0, kMaxIndex) : -1;
}

std::int64_t required_index(const json& obj, const char* key, const std::string& where) {
  const json* v = member(obj, key);
  if (!v) fail(where + " has no '" + key + "'");
  return integer_in(*v, at(where, key), 0, kMaxIndex);
}

// An optional byte count or element count: `fallback` when absent.
std::uint64_t optional_size(const json& obj, const char* key, const std::string& where,
                            std::uint64_t limit, std::uint64_t fallback) {
  const json* v = member(obj, key);
  if (!v) return fallback;
  return static_cast<std::uint64_t>(
      integer_in(*v, at(where, key), 0, static_cast<std::int64_t>(limit)));
}

std::uint64_t required_size(const json& obj, const char* key, const std::string& where,
                            std::uint64_t limit) {
  if (!member(obj, key)) fail(where + " has no '" + key + "'");
  return optional_size(obj, key, where, limit, 0);
}

// A top-level array: empty when absent; must be an array of objects no longer than `limit`.
const json& top_array(const json& root, const char* key, std::size_t limit) {
  static const json empty = json::array();
  const json* v = member(root, key);
  if (!v) return empty;
  if (!v->is_array()) fail(std::string("'") + key + "' must be an array, not " + describe(*v));
  if (v->size() > limit) {
    fail("too many " + std::string(key) + ": " + std::to_string(v->size()) + " (limit " +
         std::to_string(limit) + ")");
  }
  for (std::size_t i = 0; i < v->size(); ++i) need_object((*v)[i], at(key, i));
  return *v;
}

void index_array(const json& obj, const char* key, const std::string& where) {
  const json* v = member(obj, key);
  if (!v) return;
  if (!v->is_array()) fail(at(where, key) + " must be an array, not " + describe(*v));
  for (std::size_t i = 0; i < v->size(); ++i)
    integer_in((*v)[i], at(at(where, key), i), 0, kMaxIndex);
}

void number_array(const json& obj, const char* key, const std::string& where, std::size_t length) {
  const json* v = member(obj, key);
  if (!v) return;
  if (!v->is_array()) fail(at(where, key) + " must be an array, not " + describe(*v));
  if (length != 0 && v->size() != length) {
    fail(at(where, key) + " has " + std::to_string(v->size()) + " numbers, not " +
         std::to_string(length));
  }
  for (std::size_t i = 0; i < v->size(); ++i) {
    if (!(*v)[i].is_number())
      fail(at(at(where, key), i) + " must be a number, not " + describe((*v)[i]));
  }
}

const json* optional_string(const json& obj, const char* key, const std::string& where) {
  const json* v = member(obj, key);
  if (v && !v->is_string()) fail(at(where, key) + " must be a string, not " + describe(*v));
  return v;
}

void check_asset(const json& root) {
  const json* asset = member(root, "asset");
  if (!asset) fail("no 'asset' object (is this a glTF 2.0 file?)");
  need_object(*asset, "asset");
  const json* version = optional_string(*asset, "version", "asset");
  if (!version) fail("asset has no 'version'");
  const std::string v = version->get<std::string>();
  if (v.size() < 2 || v[0] != '2' || v[1] != '.') {
    fail("glTF version " + quoted(v) + " is not supported (only 2.x)");
  }
  const json* min_version = optional_string(*asset, "minVersion", "asset");
  if (min_version && min_version->get<std::string>() != "2.0") {
    fail("asset.minVersion " + quoted(min_version->get<std::string>()) +
         " is newer than this loader (2.0)");
  }
}

void check_required_extensions(const json& root) {
  const json* req = member(root, "extensionsRequired");
  if (!req) return;
  if (!req->is_array()) fail("'extensionsRequired' must be an array");
  std::string names;
  for (const json& e : *req) {
    if (!e.is_string()) fail("'extensionsRequired' must hold strings, not " + describe(e));
    names += (names.empty() ? "" : ", ") + quoted(e.get<std::string>());
  }
  if (!names.empty()) {
    fail("the file requires glTF extension(s) " + names + ", which this loader does not support");
  }
}

// Declared byteLength of each buffer; the caller sums them against kMaxBufferBytes.
// A buffer's or an image's URI: allowed by the policy, and external only where files may be read.
UriDecision check_uri_allowed(const std::string& uri, const std::string& where,
                              const PrescanInput& in) {
  const UriDecision d = check_uri(uri);
  if (!d.allowed) fail(where + ": " + d.why);
  if (d.kind == UriKind::kRelativeFile && !in.external_files_allowed) {
    fail(where + ": external file " + quoted(d.path) +
         " not allowed (loading from memory without a base folder)");
  }
  return d;
}

std::vector<std::uint64_t> check_buffers(const json& root, const PrescanInput& in) {
  const json& buffers = top_array(root, "buffers", kMaxBuffers);
  std::vector<std::uint64_t> lengths;
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    const json& b = buffers[i];
    const std::string where = at("buffers", i);
    const std::uint64_t length = required_size(b, "byteLength", where, kMaxBufferBytes);
    if (length == 0) fail(where + ".byteLength must be at least 1");
    if (length > kMaxBufferBytes - total) {
      fail("buffers total more than " + std::to_string(kMaxBufferBytes) + " bytes (the limit)");
    }
    total += length;
    lengths.push_back(length);
    const json* uri = optional_string(b, "uri", where);
    if (!uri) {
      // Only a GLB's first buffer may omit the uri: it is the BIN chunk.
      if (!in.is_glb || i != 0)
        fail(where + " has no 'uri' (only a .glb's first buffer may omit it)");
      if (in.glb_bin_size == 0) fail(where + " refers to the GLB BIN chunk, but the file has none");
      if (length > in.glb_bin_size) {
        fail(where + ".byteLength " + std::to_string(length) +
             " is larger than the GLB BIN chunk (" + std::to_string(in.glb_bin_size) + " bytes)");
      }
      continue;
    }
    const UriDecision d = check_uri_allowed(uri->get<std::string>(), where, in);
    if (d.kind == UriKind::kData) {
      // tinygltf would fail too, but with the whole base64 text in its message.
      const std::size_t holds = data_uri_decoded_size(uri->get<std::string>());
      if (holds != length) {
        fail(where + ": the data URI holds " + std::to_string(holds) + " bytes, byteLength says " +
             std::to_string(length));
      }
    }
  }
  return lengths;
}

void check_buffer_views(const json& root, const std::vector<std::uint64_t>& buffer_lengths) {
  const json& views = top_array(root, "bufferViews", kMaxArrayEntries);
  for (std::size_t i = 0; i < views.size(); ++i) {
    const json& v = views[i];
    const std::string where = at("bufferViews", i);
    const std::int64_t buffer = required_index(v, "buffer", where);
    if (static_cast<std::uint64_t>(buffer) >= buffer_lengths.size()) {
      fail(at(where, "buffer") + " " + std::to_string(buffer) + " does not exist (" +
           std::to_string(buffer_lengths.size()) + " buffers)");
    }
    const std::uint64_t offset = optional_size(v, "byteOffset", where, kMaxBufferBytes, 0);
    const std::uint64_t length = required_size(v, "byteLength", where, kMaxBufferBytes);
    if (length == 0) fail(where + ".byteLength must be at least 1");
    const std::uint64_t have = buffer_lengths[static_cast<std::size_t>(buffer)];
    // Both values are <= kMaxBufferBytes (2^29), so the sum cannot overflow 64 bits.
    if (offset > have || length > have - offset) {
      fail(where + " (byteOffset " + std::to_string(offset) + ", byteLength " +
           std::to_string(length) + ") runs past the end of buffer " + std::to_string(buffer) +
           " (" + std::to_string(have) + " bytes)");
    }
    if (const json* stride = member(v, "byteStride")) {
      const std::int64_t s = integer_in(*stride, at(where, "byteStride"), 4, 252);
      if (s % 4 != 0)
        fail(at(where, "byteStride") + " " + std::to_string(s) + " is not a multiple of 4");
    }
    optional_index(v, "target", where);
  }
}

void check_accessors(const json& root) {
  const json& accessors = top_array(root, "accessors", kMaxArrayEntries);
  for (std::size_t i = 0; i < accessors.size(); ++i) {
    const json& a = accessors[i];
    const std::string where = at("accessors", i);
    optional_index(a, "bufferView", where);
    optional_size(a, "byteOffset", where, kMaxBufferBytes, 0);
    required_index(a, "componentType", where);
    const std::uint64_t count = required_size(a, "count", where, kMaxAccessorCount);
    if (count == 0) fail(where + ".count must be at least 1");
    if (!optional_string(a, "type", where)) fail(where + " has no 'type'");
    if (const json* n = member(a, "normalized"); n && !n->is_boolean()) {
      fail(at(where, "normalized") + " must be true or false");
    }
    number_array(a, "min", where, 0);
    number_array(a, "max", where, 0);
    if (member(a, "sparse")) fail(where + " is sparse; sparse accessors are not supported");
  }
}

void check_meshes(const json& root) {
  const json& meshes = top_array(root, "meshes", kMaxArrayEntries);
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const std::string where = at("meshes", m);
    const json* prims = member(meshes[m], "primitives");
    if (!prims || !prims->is_array() || prims->empty()) {
      fail(where + " has no 'primitives' array");
    }
    if (prims->size() > kMaxArrayEntries) fail(where + " has too many primitives");
    for (std::size_t p = 0; p < prims->size(); ++p) {
      const json& prim = (*prims)[p];
      const std::string pw = at(at(where, "primitives"), p);
      need_object(prim, pw);
      const json* attrs = member(prim, "attributes");
      if (!attrs) fail(pw + " has no 'attributes'");
      need_object(*attrs, at(pw, "attributes"));
      for (auto it = attrs->begin(); it != attrs->end(); ++it) {
        integer_in(it.value(), at(pw, "attributes") + "." + it.key(), 0, kMaxIndex);
      }
      optional_index(prim, "indices", pw);
      optional_index(prim, "material", pw);
      if (const json* mode = member(prim, "mode")) {
        const std::int64_t value =
            integer_in(*mode, at(pw, "mode"), std::numeric_limits<std::int32_t>::min(), kMaxIndex);
        if (value < 0 || value > 6) {
          fail(at(pw, "mode") + " " + std::to_string(value) +
               " is not a glTF primitive mode (0..6)");
        }
      }
    }
  }
}

void check_nodes_and_scenes(const json& root) {
  const json& nodes = top_array(root, "nodes", kMaxNodes);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const json& n = nodes[i];
    const std::string where = at("nodes", i);
    optional_index(n, "mesh", where);
    optional_index(n, "camera", where);
    optional_index(n, "skin", where);
    index_array(n, "children", where);
    number_array(n, "matrix", where, 16);
    number_array(n, "rotation", where, 4);
    number_array(n, "translation", where, 3);
    number_array(n, "scale", where, 3);
    if (member(n, "matrix") &&
        (member(n, "rotation") || member(n, "translation") || member(n, "scale"))) {
      fail(where + " has both a matrix and translation/rotation/scale");
    }
  }
  const json& scenes = top_array(root, "scenes", kMaxArrayEntries);
  for (std::size_t i = 0; i < scenes.size(); ++i) index_array(scenes[i], "nodes", at("scenes", i));
  optional_index(root, "scene", "glTF");
}

void check_materials_and_textures(const json& root) {
  const json& materials = top_array(root, "materials", kMaxArrayEntries);
  for (std::size_t i = 0; i < materials.size(); ++i) {
    const std::string where = at("materials", i);
    const json* pbr = member(materials[i], "pbrMetallicRoughness");
    if (!pbr) continue;
    const std::string pw = at(where, "pbrMetallicRoughness");
    need_object(*pbr, pw);
    number_array(*pbr, "baseColorFactor", pw, 4);
    if (const json* tex = member(*pbr, "baseColorTexture")) {
      const std::string tw = at(pw, "baseColorTexture");
      need_object(*tex, tw);
      required_index(*tex, "index", tw);
      optional_index(*tex, "texCoord", tw);
    }
  }
  const json& textures = top_array(root, "textures", kMaxArrayEntries);
  for (std::size_t i = 0; i < textures.size(); ++i) {
    optional_index(textures[i], "source", at("textures", i));
    optional_index(textures[i], "sampler", at("textures", i));
  }
  top_array(root, "samplers", kMaxArrayEntries);
}

void check_images(const json& root, const PrescanInput& in, std::size_t view_count) {
  const json& images = top_array(root, "images", kMaxImages);
  for (std::size_t i = 0; i < images.size(); ++i) {
    const json& img = images[i];
    const std::string where = at("images", i);
    const json* uri = optional_string(img, "uri", where);
    const std::int64_t view = optional_index(img, "bufferView", where);
    optional_string(img, "mimeType", where);
    if (uri && view >= 0) fail(where + " has both 'uri' and 'bufferView'");
    if (!uri && view < 0) fail(where + " has neither 'uri' nor 'bufferView'");
    if (view >= 0) {
      // The byte range was checked with the bufferViews; tinygltf does not check it.
      if (static_cast<std::uint64_t>(view) >= view_count) {
        fail(at(where, "bufferView") + " " + std::to_string(view) + " does not exist");
      }
      continue;
    }
    check_uri_allowed(uri->get<std::string>(), where, in);
  }
}

}  // namespace

void check_json_depth(const char* text, std::size_t size) {
  int depth = 0;
  bool in_string = false;
  bool escaped = false;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        fail("JSON nests deeper than " + std::to_string(kMaxJsonDepth) + " levels");
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

void prescan_json(const PrescanInput& in) {
  check_json_depth(in.json, in.size);
  json root;
  try {
    root = json::parse(in.json, in.json + in.size);
  } catch (const json::exception& e) {
    // nlohmann's what() starts with "[json.exception.parse_error.101] "; keep what follows.
    std::string what = e.what();
    const std::size_t close = what.find("] ");
    if (what.rfind("[json.exception.", 0) == 0 && close != std::string::npos) {
      what = what.substr(close + 2);
    }
    fail("broken JSON: " + what);
  }
  if (!root.is_object()) fail("the JSON top level is not an object");
  check_asset(root);
  check_required_extensions(root);
  const std::vector<std::uint64_t> lengths = check_buffers(root, in);
  check_buffer_views(root, lengths);
  check_accessors(root);
  check_meshes(root);
  check_nodes_and_scenes(root);
  check_materials_and_textures(root);
  check_images(root, in, top_array(root, "bufferViews", kMaxArrayEntries).size());
  for (const char* key : {"skins", "cameras", "animations"}) top_array(root, key, kMaxArrayEntries);
}

}  // namespace gd::asset
