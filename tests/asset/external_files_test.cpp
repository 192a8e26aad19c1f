// External files: .bin and images next to a .gltf load; nothing outside the model's folder is
// opened, whether named by '..', an absolute path, a file: URI or a symlink; a missing file is a
// clean error.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include "asset/confined_fs.h"
#include "asset/gltf_loader.h"
#include "asset_test_support.h"

namespace gd::test {
namespace {

namespace fs = std::filesystem;

std::string model_with_bin_uri(const TempDir& dir, const std::string& model_name,
                               const std::string& uri) {
  return dir.write(model_name, tetra_json(uri).dump());
}

TEST(ExternalFiles, BinNextToTheGltfLoads) {
  TempDir dir;
  dir.write("tetra.bin", tetra_bin());
  const gd::Model ext = gd::load_model(model_with_bin_uri(dir, "model.gltf", "tetra.bin"));
  const gd::Model emb = gd::load_model(dir.write("embedded.gltf", tetra_json().dump()));
  EXPECT_EQ(check_model_invariants(ext), "");
  ASSERT_EQ(ext.primitives.size(), 1u);
  EXPECT_EQ(triangle_total(ext), 4u);
  ASSERT_EQ(ext.primitives[0].vertices.size(), emb.primitives[0].vertices.size());
  for (std::size_t i = 0; i < ext.primitives[0].vertices.size(); ++i) {
    EXPECT_EQ(ext.primitives[0].vertices[i].position, emb.primitives[0].vertices[i].position);
  }
}

TEST(ExternalFiles, SubfolderAndPercentEncodedNamesLoad) {
  TempDir dir;
  dir.write("data/my tetra.bin", tetra_bin());
  EXPECT_NO_THROW(gd::load_model(model_with_bin_uri(dir, "a.gltf", "data/my%20tetra.bin")));
  EXPECT_NO_THROW(gd::load_model(model_with_bin_uri(dir, "b.gltf", "./data/my%20tetra.bin")));
}

TEST(ExternalFiles, GlbWithExternalBufferLoads) {
  TempDir dir;
  dir.write("tetra.bin", tetra_bin());
  const std::string path = dir.write("model.glb", make_glb(tetra_json("tetra.bin"), Bytes()));
  EXPECT_NO_THROW(gd::load_model(path));
}

TEST(ExternalFiles, MissingBinIsTinygltfsFileNotFound) {
  TempDir dir;
  const std::string path = model_with_bin_uri(dir, "model.gltf", "missing.bin");
  EXPECT_EQ(check_load_error(path, "tinygltf: File not found : missing.bin"), "");
}

TEST(ExternalFiles, DirectoryAsBinIsRefused) {
  TempDir dir;
  fs::create_directory(dir.path() / "folder.bin");
  EXPECT_EQ(check_load_error(model_with_bin_uri(dir, "model.gltf", "folder.bin"), "File not found"),
            "");
}

TEST(ExternalFiles, FifoAsBinDoesNotHang) {
  TempDir dir;
  const fs::path fifo = dir.path() / "pipe.bin";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(check_load_error(model_with_bin_uri(dir, "model.gltf", "pipe.bin"), "File not found"),
            "");
}

// For each escape, the target really exists and holds a valid buffer, so a loader that followed it
// would succeed: only a refusal makes these tests pass.
class Escape : public ::testing::Test {
 protected:
  void SetUp() override {
    outside_ = dir_.write("outside.bin", tetra_bin());
    fs::create_directory(dir_.path() / "sub");
  }
  std::string model(const std::string& uri) {
    return model_with_bin_uri(dir_, "sub/model.gltf", uri);
  }
  TempDir dir_;
  std::string outside_;
};

TEST_F(Escape, DotDot) { EXPECT_EQ(check_load_error(model("../outside.bin"), "'..' segment"), ""); }

TEST_F(Escape, PercentEncodedDotDot) {
  EXPECT_EQ(check_load_error(model("%2E%2E/outside.bin"), "'..' segment"), "");
}

TEST_F(Escape, AbsolutePath) { EXPECT_EQ(check_load_error(model(outside_), "absolute path"), ""); }

TEST_F(Escape, FileUri) {
  EXPECT_EQ(check_load_error(model("file://" + outside_), "URI scheme 'file:' is not allowed"), "");
}

TEST_F(Escape, SymlinkLeavingTheFolder) {
  fs::create_symlink(outside_, dir_.path() / "sub" / "link.bin");
  EXPECT_EQ(check_load_error(model("link.bin"), "outside the model's folder"), "");
}

TEST_F(Escape, SymlinkInsideTheFolderIsFine) {
  dir_.write("sub/real.bin", tetra_bin());
  fs::create_symlink(dir_.path() / "sub" / "real.bin", dir_.path() / "sub" / "link.bin");
  EXPECT_NO_THROW(gd::load_model(model("link.bin")));
}

TEST_F(Escape, WorkingDirectoryFallbackIsNotUsed) {
  // tinygltf looks a file up in base_dir, then in "."; the second lookup must not happen.
  const fs::path old = fs::current_path();
  fs::current_path(dir_.path());
  const std::string result = check_load_error(model("outside.bin"), "File not found : outside.bin");
  fs::current_path(old);
  EXPECT_EQ(result, "");
}

TEST(ExternalFiles, MemoryLoadAllowsNoFiles) {
  TempDir dir;
  dir.write("tetra.bin", tetra_bin());
  const Bytes text = to_bytes(tetra_json("tetra.bin").dump());
  EXPECT_EQ(check_memory_load_error(text, "mem.gltf", "", "not allowed (loading from memory"), "");
  // With a base folder the same bytes load.
  EXPECT_NO_THROW(
      gd::load_model_from_memory(text.data(), text.size(), "mem.gltf", dir.path().string()));
}

TEST(ExternalFiles, ImageNextToTheModel) {
  TempDir dir;
  dir.write("tex.png", make_png(3, 2, 3));
  const std::string path =
      dir.write("model.gltf", tetra_textured_json(data_uri(tetra_uv_bin()), "tex.png").dump());
  const gd::Model m = gd::load_model(path);
  ASSERT_EQ(m.images.size(), 1u);
  EXPECT_EQ(m.images[0].width, 3);
  EXPECT_EQ(m.images[0].height, 2);
  EXPECT_EQ(m.primitives[0].image, 0);
  EXPECT_EQ(m.primitives[0].base_color, glm::vec4(0.5f, 1.0f, 1.0f, 1.0f));
}

TEST(ExternalFiles, MissingImageThatIsUsed) {
  TempDir dir;
  const std::string path =
      dir.write("model.gltf", tetra_textured_json(data_uri(tetra_uv_bin()), "tex.png").dump());
  EXPECT_EQ(
      check_load_error(
          path,
          "image 0 'tex.png' used by material 0 could not be loaded (File not found : tex.png)"),
      "");
}

TEST(ConfinedFs, RefusesEverythingOutsideTheBase) {
  TempDir dir;
  dir.write("in.bin", tetra_bin());
  const std::string outside = dir.write("../gimbal_confined_outside_probe.bin", tetra_bin());
  asset::ConfinedFs cfs;
  cfs.base_dir = dir.path().string();
  std::string why;
  EXPECT_NE(asset::confined_path(cfs, cfs.base_dir + "/in.bin", &why), "");
  EXPECT_EQ(asset::confined_path(cfs, cfs.base_dir + "/../gimbal_confined_outside_probe.bin", &why),
            "");
  EXPECT_NE(why.find("'..' segment"), std::string::npos) << why;
  EXPECT_EQ(asset::confined_path(cfs, "./in.bin", &why), "");
  EXPECT_EQ(asset::confined_path(cfs, "/etc/passwd", &why), "");
  EXPECT_EQ(asset::confined_path(cfs, cfs.base_dir + "//etc/passwd", &why), "");
  // The callbacks as tinygltf calls them: refuse, never write.
  tinygltf::FsCallbacks cb = asset::confined_fs_callbacks(&cfs);
  std::vector<unsigned char> out;
  std::string err;
  EXPECT_FALSE(cb.ReadWholeFile(&out, &err, cfs.base_dir + "/../gimbal_confined_outside_probe.bin",
                                cb.user_data));
  EXPECT_TRUE(cb.ReadWholeFile(&out, &err, cfs.base_dir + "/in.bin", cb.user_data));
  EXPECT_EQ(out.size(), 72u);
  EXPECT_FALSE(cb.WriteWholeFile(&err, cfs.base_dir + "/new.bin", out, cb.user_data));
  EXPECT_FALSE(fs::exists(dir.path() / "new.bin"));
  EXPECT_EQ(cb.ExpandFilePath("~/$HOME", cb.user_data), "~/$HOME");
  asset::ConfinedFs none;  // no base folder: nothing at all
  EXPECT_EQ(asset::confined_path(none, cfs.base_dir + "/in.bin", &why), "");
  fs::remove(outside);
}

}  // namespace
}  // namespace gd::test
