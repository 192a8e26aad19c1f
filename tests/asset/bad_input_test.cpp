// Malformed and hostile files, each generated from the valid tetrahedron (asset_test_support.h) by
// one edit, written to a temporary folder and loaded by path. Every one must fail with a
// gd::LoadError whose what() is one line "PATH: problem" naming the problem.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>

#include <sys/stat.h>

#include <gtest/gtest.h>
#include <stb/stb_image_write.h>

#include "asset/gltf_loader.h"
#include "asset_test_support.h"

namespace gd::test {
namespace {

struct BadCase {
  std::string name;
  std::string ext;  // ".gltf" or ".glb"
  std::function<Bytes()> make;
  std::string expected;  // substring of the message
};

Bytes gltf(const std::function<void(Json&)>& edit) {
  Json j = tetra_json();
  edit(j);
  return to_bytes(j.dump());
}

Bytes gltf_with_bin(
    const Bytes& bin, const std::function<void(Json&)>& edit = [](Json&) {}) {
  Json j = tetra_json(data_uri(bin));
  edit(j);
  return to_bytes(j.dump());
}

Json tetra_glb_json() {
  Json j = tetra_json("");
  return j;
}

Bytes tetra_glb() { return make_glb(tetra_glb_json(), tetra_bin()); }

void set_u32(Bytes& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i)
    b[at + static_cast<std::size_t>(i)] = static_cast<unsigned char>(v >> (8 * i));
}

Bytes png(int w, int h) {
  std::vector<unsigned char> pixels(static_cast<std::size_t>(w * h * 3));
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<unsigned char>(i * 37);
  Bytes out;
  stbi_write_png_to_func(
      [](void* ctx, void* data, int size) {
        auto* o = static_cast<Bytes*>(ctx);
        o->insert(o->end(), static_cast<unsigned char*>(data),
                  static_cast<unsigned char*>(data) + size);
      },
      &out, w, h, 3, pixels.data(), w * 3);
  return out;
}

// A PNG signature and an IHDR chunk claiming w x h, nothing else: enough for the header check.
Bytes png_header_only(std::uint32_t w, std::uint32_t h) {
  Bytes out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
  for (std::uint32_t v : {w, h}) {
    for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<unsigned char>(v >> s));
  }
  for (unsigned char c : {8, 2, 0, 0, 0, 0, 0, 0, 0}) out.push_back(c);
  return out;
}

// The tetrahedron with a textured material and image `img` (as a data URI).
void add_texture(Json& j, const Bytes& img, const char* mime = "image/png") {
  j["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  j["textures"] = {{{"source", 0}}};
  j["images"] = {{{"uri", std::string("data:") + mime + ";base64," + base64(img)}}};
  j["meshes"][0]["primitives"][0]["material"] = 0;
}

Json deep_array(int depth) {
  Json v = Json::array();
  for (int i = 0; i < depth; ++i) v = Json::array({v});
  return v;
}

std::vector<BadCase> cases() {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<BadCase> c;
  // --- Containers
  // ---------------------------------------------------------------------------------
  c.push_back({"empty_file", ".gltf", [] { return Bytes(); }, "file is empty"});
  c.push_back({"truncated_glb", ".glb",
               [] {
                 Bytes b = tetra_glb();
                 b.resize(b.size() / 2);
                 return b;
               },
               "truncated GLB"});
  c.push_back({"truncated_glb_header", ".glb",
               [] {
                 Bytes b = tetra_glb();
                 b.resize(10);
                 return b;
               },
               "truncated GLB: 10 bytes"});
  c.push_back({"wrong_magic", ".glb",
               [] {
                 Bytes b = tetra_glb();
                 b[3] = 'X';
                 return b;
               },
               "GLB magic"});
  c.push_back({"glb_length_mismatch", ".glb",
               [] {
                 Bytes b = tetra_glb();
                 set_u32(b, 8, static_cast<std::uint32_t>(b.size() - 4));
                 return b;
               },
               "GLB length mismatch"});
  c.push_back({"glb_version_1", ".glb",
               [] {
                 Bytes b = tetra_glb();
                 set_u32(b, 4, 1);
                 return b;
               },
               "GLB version 1"});
  c.push_back({"glb_json_chunk_too_long", ".glb",
               [] {
                 Bytes b = tetra_glb();
                 set_u32(b, 12, 0x7ffffff0);
                 return b;
               },
               "truncated GLB: chunk 0 (JSON)"});
  c.push_back({"glb_without_bin_chunk", ".glb", [] { return make_glb(tetra_glb_json(), Bytes()); },
               "the file has none"});
  c.push_back({"glb_second_chunk_not_bin", ".glb",
               [] {
                 Bytes b = tetra_glb();
                 const std::uint32_t json_len =
                     b[12] | (b[13] << 8) | (b[14] << 16) | (b[15] << 24);
                 set_u32(b, 20 + json_len + 4, 0x12345678);
                 return b;
               },
               "only BIN is supported"});
  c.push_back({"broken_json", ".gltf",
               [] { return to_bytes("{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [}"); },
               "broken JSON"});
  c.push_back({"not_json_at_all", ".gltf",
               [] { return to_bytes("solid cube\nfacet normal 0 0 1\n"); },
               "neither the GLB magic"});
  c.push_back({"json_nested_too_deep", ".gltf",
               [] { return gltf([](Json& j) { j["extras"] = deep_array(200); }); },
               "nests deeper than 64"});
  c.push_back(
      {"no_asset", ".gltf", [] { return gltf([](Json& j) { j.erase("asset"); }); }, "no 'asset'"});
  c.push_back({"gltf_version_1", ".gltf",
               [] { return gltf([](Json& j) { j["asset"]["version"] = "1.0"; }); },
               "glTF version '1.0'"});
  c.push_back({"required_extension", ".gltf",
               [] {
                 return gltf(
                     [](Json& j) { j["extensionsRequired"] = {"KHR_draco_mesh_compression"}; });
               },
               "'KHR_draco_mesh_compression'"});
  // --- Buffers, views, accessors -----------------------------------------------------------------
  c.push_back({"accessor_outside_buffer_view", ".gltf",
               [] { return gltf([](Json& j) { j["accessors"][0]["byteOffset"] = 40; }); },
               "accessor 0 (byteOffset 40, count 4, stride 12) runs past the end of bufferView 0"});
  c.push_back({"buffer_view_outside_buffer", ".gltf",
               [] { return gltf([](Json& j) { j["bufferViews"][1]["byteLength"] = 100; }); },
               "bufferViews[1] (byteOffset 48, byteLength 100) runs past the end of buffer 0"});
  c.push_back(
      {"huge_count", ".gltf",
       [] { return gltf([](Json& j) { j["accessors"][0]["count"] = 4611686018427387904ULL; }); },
       "accessors[0].count = 4611686018427387904 is too large"});
  c.push_back({"count_over_limit", ".gltf",
               [] { return gltf([](Json& j) { j["accessors"][1]["count"] = 10000001; }); },
               "accessors[1].count = 10000001 is too large (limit 10000000)"});
  c.push_back({"huge_byte_offset", ".gltf",
               [] {
                 return gltf(
                     [](Json& j) { j["accessors"][0]["byteOffset"] = 18446744073709551615ULL; });
               },
               "accessors[0].byteOffset = 18446744073709551615 is too large"});
  c.push_back({"negative_byte_offset", ".gltf",
               [] { return gltf([](Json& j) { j["bufferViews"][1]["byteOffset"] = -8; }); },
               "bufferViews[1].byteOffset = -8 must be >= 0"});
  c.push_back(
      {"byte_stride_smaller_than_element", ".gltf",
       [] { return gltf([](Json& j) { j["bufferViews"][0]["byteStride"] = 8; }); },
       "byteStride 8 of bufferView 0 is smaller than one VEC3 of FLOAT element (12 bytes)"});
  c.push_back({"byte_stride_not_multiple_of_4", ".gltf",
               [] { return gltf([](Json& j) { j["bufferViews"][0]["byteStride"] = 13; }); },
               "byteStride 13 is not a multiple of 4"});
  c.push_back({"buffer_length_differs_from_data", ".gltf",
               [] {
                 return gltf([](Json& j) {
                   j["buffers"][0]["byteLength"] = 80;
                   j["bufferViews"][1]["byteLength"] = 32;
                 });
               },
               "buffers[0]: the data URI holds 72 bytes, byteLength says 80"});
  c.push_back({"sparse_accessor", ".gltf",
               [] {
                 return gltf([](Json& j) {
                   j["accessors"][0]["sparse"] = {
                       {"count", 1},
                       {"indices", {{"bufferView", 1}, {"componentType", 5123}}},
                       {"values", {{"bufferView", 0}}}};
                 });
               },
               "sparse accessors are not supported"});
  c.push_back({"index_out_of_range", ".gltf",
               [] {
                 return gltf_with_bin(tetra_bin_with_indices({0, 2, 1, 0, 1, 3, 0, 7, 2, 1, 2, 3}));
               },
               "index 7 (at position 7) is >= the vertex count 4"});
  c.push_back({"indices_are_float", ".gltf",
               [] {
                 return gltf([](Json& j) {
                   j["accessors"][1]["componentType"] = 5126;
                   j["accessors"][1]["count"] = 6;
                 });
               },
               "indices are SCALAR of FLOAT"});
  c.push_back({"triangles_not_multiple_of_3", ".gltf",
               [] { return gltf([](Json& j) { j["accessors"][1]["count"] = 11; }); },
               "mesh 0 primitive 0: TRIANGLES primitive has 11 indices, not a multiple of 3"});
  c.push_back({"invalid_component_type", ".gltf",
               [] { return gltf([](Json& j) { j["accessors"][0]["componentType"] = 5130; }); },
               "componentType 5130 is not valid"});
  // --- Meshes ------------------------------------------------------------------------------------
  c.push_back({"primitive_mode_9", ".gltf",
               [] { return gltf([](Json& j) { j["meshes"][0]["primitives"][0]["mode"] = 9; }); },
               "mode 9 is not a glTF primitive mode (0..6)"});
  c.push_back({"missing_position", ".gltf",
               [] {
                 return gltf([](Json& j) {
                   j["meshes"][0]["primitives"][0]["attributes"] = Json::object();
                 });
               },
               "mesh 0 primitive 0 has no POSITION attribute"});
  c.push_back({"position_wrong_type", ".gltf",
               [] { return gltf([](Json& j) { j["accessors"][0]["type"] = "VEC2"; }); },
               "POSITION is VEC2 of FLOAT (accessor 0); it must be VEC3 of FLOAT"});
  c.push_back({"position_wrong_component_type", ".gltf",
               [] { return gltf([](Json& j) { j["accessors"][0]["componentType"] = 5121; }); },
               "POSITION is VEC3 of UNSIGNED_BYTE"});
  c.push_back(
      {"nan_position", ".gltf",
       [nan] {
         return gltf_with_bin(tetra_bin_with_positions({0, 0, 0, 2, 0, 0, 0, nan, 0, 0, 0, 1}));
       },
       "POSITION of vertex 2 is NaN or infinite"});
  c.push_back(
      {"infinite_position", ".gltf",
       [inf] {
         return gltf_with_bin(tetra_bin_with_positions({0, 0, 0, inf, 0, 0, 0, 1, 0, 0, 0, 1}));
       },
       "POSITION of vertex 1 is NaN or infinite"});
  c.push_back(
      {"zero_size_model", ".gltf",
       [] {
         return gltf_with_bin(tetra_bin_with_positions({1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1}));
       },
       "zero extent"});
  c.push_back({"only_points", ".gltf",
               [] { return gltf([](Json& j) { j["meshes"][0]["primitives"][0]["mode"] = 0; }); },
               "no triangles to show"});
  c.push_back({"no_meshes", ".gltf",
               [] {
                 return gltf([](Json& j) {
                   j.erase("meshes");
                   j["nodes"][0].erase("mesh");
                 });
               },
               "no triangles to show"});
  c.push_back({"empty_scene", ".gltf",
               [] { return gltf([](Json& j) { j["scenes"][0]["nodes"] = Json::array(); }); },
               "scene 0 has no nodes"});
  c.push_back({"default_scene_missing", ".gltf",
               [] { return gltf([](Json& j) { j["scene"] = 3; }); },
               "refers to scene 3, which does not exist"});
  c.push_back({"mesh_index_missing", ".gltf",
               [] { return gltf([](Json& j) { j["nodes"][0]["mesh"] = 5; }); },
               "node 0 refers to mesh 5, which does not exist"});
  c.push_back({"index_that_tinygltf_would_truncate", ".gltf",
               [] { return gltf([](Json& j) { j["nodes"][0]["mesh"] = 4294967296ULL; }); },
               "nodes[0].mesh = 4294967296 is too large"});
  c.push_back({"fractional_index", ".gltf",
               [] { return gltf([](Json& j) { j["nodes"][0]["mesh"] = 0.5; }); },
               "nodes[0].mesh must be an integer"});
  c.push_back(
      {"material_missing", ".gltf",
       [] { return gltf([](Json& j) { j["meshes"][0]["primitives"][0]["material"] = 3; }); },
       "refers to material 3, which does not exist"});
  // --- Nodes -------------------------------------------------------------------------------------
  c.push_back({"node_cycle", ".gltf",
               [] {
                 return gltf([](Json& j) {
                   j["nodes"] = {{{"mesh", 0}}, {{"children", {2}}}, {{"children", {1}}}};
                 });
               },
               "is its own ancestor (a node cycle)"});
  c.push_back({"node_is_own_child", ".gltf",
               [] { return gltf([](Json& j) { j["nodes"][0]["children"] = {0}; }); },
               "node 0 is its own child"});
  c.push_back({"node_with_two_parents", ".gltf",
               [] {
                 return gltf([](Json& j) {
                   j["nodes"] = {{{"children", {2}}}, {{"children", {2}}}, {{"mesh", 0}}};
                   j["scenes"][0]["nodes"] = {0, 1};
                 });
               },
               "node 2 has two parents (nodes 0 and 1)"});
  c.push_back({"scene_root_is_a_child", ".gltf",
               [] {
                 return gltf([](Json& j) {
                   j["nodes"] = {{{"children", {1}}}, {{"mesh", 0}}};
                   j["scenes"][0]["nodes"] = {0, 1};
                 });
               },
               "lists node 1 as a root, but it is a child of node 0"});
  c.push_back({"child_missing", ".gltf",
               [] { return gltf([](Json& j) { j["nodes"][0]["children"] = {5}; }); },
               "node 0 has child 5, which does not exist"});
  c.push_back({"matrix_and_trs", ".gltf",
               [] {
                 return gltf([](Json& j) {
                   j["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
                   j["nodes"][0]["translation"] = {1, 2, 3};
                 });
               },
               "has both a matrix and translation/rotation/scale"});
  c.push_back({"matrix_wrong_length", ".gltf",
               [] { return gltf([](Json& j) {
                      j["nodes"][0]["matrix"] = {1, 0, 0, 1};
                    }); },
               "nodes[0].matrix has 4 numbers, not 16"});
  c.push_back({"zero_quaternion", ".gltf",
               [] { return gltf([](Json& j) {
                      j["nodes"][0]["rotation"] = {0, 0, 0, 0};
                    }); },
               "rotation quaternion has zero (or not finite) length"});
  c.push_back({"too_many_nodes", ".gltf",
               [] {
                 return gltf([](Json& j) {
                   j["nodes"] = Json::array();
                   for (int i = 0; i < 4097; ++i) j["nodes"].push_back({{"mesh", 0}});
                 });
               },
               "too many nodes: 4097 (limit 4096)"});
  // --- URIs (no files exist for these: each must be refused by rule, not by "not found")
  // ----------
  c.push_back({"uri_dotdot", ".gltf", [] { return to_bytes(tetra_json("../x.bin").dump()); },
               "'..' segment"});
  c.push_back({"uri_dotdot_inside", ".gltf",
               [] { return to_bytes(tetra_json("sub/../../x.bin").dump()); }, "'..' segment"});
  c.push_back({"uri_percent_encoded_dotdot", ".gltf",
               [] { return to_bytes(tetra_json("%2e%2e/x.bin").dump()); }, "'..' segment"});
  c.push_back({"uri_absolute", ".gltf", [] { return to_bytes(tetra_json("/etc/passwd").dump()); },
               "URI '/etc/passwd' leaves the model's folder: absolute path"});
  c.push_back({"uri_http", ".gltf",
               [] { return to_bytes(tetra_json("http://example.com/x.bin").dump()); },
               "URI scheme 'http:' is not allowed"});
  c.push_back({"uri_file_scheme", ".gltf",
               [] { return to_bytes(tetra_json("file:///etc/passwd").dump()); },
               "URI scheme 'file:' is not allowed"});
  c.push_back({"uri_backslash", ".gltf", [] { return to_bytes(tetra_json("..\\x.bin").dump()); },
               "backslash in path"});
  c.push_back({"uri_windows_drive", ".gltf", [] { return to_bytes(tetra_json("C:/x.bin").dump()); },
               "URI scheme 'C:' is not allowed"});
  c.push_back({"uri_unsupported_data", ".gltf",
               [] { return to_bytes(tetra_json("data:text/html;base64,AAAA").dump()); },
               "unsupported data: URI"});
  c.push_back({"image_uri_absolute", ".gltf",
               [] {
                 return gltf([](Json& j) {
                   add_texture(j, png(2, 2));
                   j["images"][0]["uri"] = "/etc/passwd";
                 });
               },
               "images[0]: URI '/etc/passwd' leaves the model's folder"});
  c.push_back({"buffer_without_uri_in_gltf", ".gltf",
               [] { return to_bytes(tetra_json("").dump()); }, "buffers[0] has no 'uri'"});
  // --- Images
  // --------------------------------------------------------------------------------------
  c.push_back({"image_not_png_or_jpeg", ".gltf",
               [] {
                 return gltf([](Json& j) {
                   add_texture(j, to_bytes("BM this is not a bitmap"), "image/bmp");
                 });
               },
               "image 0 is not a PNG or JPEG file"});
  c.push_back({"image_too_large", ".gltf",
               [] { return gltf([](Json& j) { add_texture(j, png_header_only(20000, 1)); }); },
               "image 0 is 20000x1, outside 1x1 .. 16384x16384"});
  c.push_back({"image_corrupt", ".gltf",
               [] {
                 return gltf([](Json& j) {
                   Bytes p = png(4, 4);
                   p.resize(p.size() - 20);
                   add_texture(j, p);
                 });
               },
               "image 0: cannot decode"});
  c.push_back(
      {"image_buffer_view_outside_buffer", ".gltf",
       [] {
         // The image read tinygltf would make without any range check (a heap over-read).
         return gltf([](Json& j) {
           add_texture(j, png(2, 2));
           j["images"][0] = {{"bufferView", 2}, {"mimeType", "image/png"}};
           j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 60}, {"byteLength", 100000}});
         });
       },
       "bufferViews[2] (byteOffset 60, byteLength 100000) runs past the end of buffer 0 (72 "
       "bytes)"});
  c.push_back({"texture_without_texcoords", ".gltf",
               [] { return gltf([](Json& j) { add_texture(j, png(2, 2)); }); },
               "uses TEXCOORD_0, which the primitive does not have"});
  return c;
}

// gtest prints a parameter in test listings: the case name, not the bytes of the struct.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, FailsWithOneLineNamingTheProblem) {
  const BadCase& bad = GetParam();
  TempDir dir;
  const std::string path = dir.write(bad.name + bad.ext, bad.make());
  EXPECT_EQ(check_load_error(path, bad.expected), "");
  if (std::getenv("GIMBAL_PRINT_LOAD_ERRORS")) {  // to review the wording of every message
    try {
      gd::load_model(path);
    } catch (const gd::LoadError& e) {
      std::printf("%-36s %s\n", bad.name.c_str(),
                  e.what() + path.size() - bad.name.size() - bad.ext.size());
    }
  }
  // The same bytes from memory (no base folder) fail too, under the given name.
  std::vector<unsigned char> bytes = bad.make();
  try {
    gd::load_model_from_memory(bytes.data(), bytes.size(), bad.name, "");
    ADD_FAILURE() << "loaded from memory";
  } catch (const gd::LoadError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(bad.name + ": ", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(All, BadInput, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<BadCase>& info) {
                           return info.param.name;
                         });

TEST(BadInputList, HasAtLeast25Cases) { EXPECT_GE(cases().size(), 25u); }

TEST(BadFiles, MissingModelFile) {
  TempDir dir;
  const std::string path = (dir.path() / "nope.gltf").string();
  EXPECT_EQ(check_load_error(path, "cannot open: No such file or directory"), "");
}

TEST(BadFiles, DirectoryInsteadOfFile) {
  TempDir dir;
  std::filesystem::create_directory(dir.path() / "model.gltf");
  EXPECT_EQ(check_load_error((dir.path() / "model.gltf").string(), "is a directory, not a file"),
            "");
}

TEST(BadFiles, UnreadableFile) {
  TempDir dir;
  const std::string path = dir.write("locked.gltf", to_bytes(tetra_json().dump()));
  std::filesystem::permissions(path, std::filesystem::perms::none);
  // root ignores file permissions; then the file is readable and must simply load.
  if (std::ifstream(path).good()) GTEST_SKIP() << "running as root: permissions are not enforced";
  EXPECT_EQ(check_load_error(path, "cannot open: Permission denied"), "");
}

TEST(BadFiles, PathThroughAFile) {
  TempDir dir;
  const std::string file = dir.write("model.gltf", to_bytes(tetra_json().dump()));
  EXPECT_EQ(check_load_error(file + "/inner.gltf", "cannot open: Not a directory"), "");
}

TEST(BadFiles, FifoInsteadOfFileDoesNotBlock) {
  TempDir dir;
  const std::string path = (dir.path() / "pipe.gltf").string();
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  EXPECT_EQ(check_load_error(path, "is not a regular file"), "");
}

TEST(BadFiles, DeviceInsteadOfFile) {
  EXPECT_EQ(check_load_error("/dev/zero", "is not a regular file"), "");
}

TEST(BadFiles, EmptyPathAndNullMemory) {
  EXPECT_EQ(check_load_error("", "empty file name"), "");
  EXPECT_EQ(check_memory_load_error(Bytes(), "mem", "", "file is empty"), "");
}

TEST(BadFiles, NameWithNewlineStillGivesOneLine) {
  const Bytes b = to_bytes("{broken");
  try {
    gd::load_model_from_memory(b.data(), b.size(), "two\nlines", "");
    FAIL();
  } catch (const gd::LoadError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

}  // namespace
}  // namespace gd::test
