// Where the program looks for its data: $GIMBAL_ASSET_DIR, else beside its own executable.
#include "app/session/data_paths.h"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace gd {
namespace {

namespace fs = std::filesystem;

// Sets or clears GIMBAL_ASSET_DIR for one test, and puts the old value back.
class AssetDirEnv {
 public:
  explicit AssetDirEnv(const char* value) {
    if (const char* old = getenv("GIMBAL_ASSET_DIR")) old_ = old, had_ = true;
    if (value) setenv("GIMBAL_ASSET_DIR", value, 1);
    else unsetenv("GIMBAL_ASSET_DIR");
  }
  ~AssetDirEnv() {
    if (had_) setenv("GIMBAL_ASSET_DIR", old_.c_str(), 1);
    else unsetenv("GIMBAL_ASSET_DIR");
  }

 private:
  std::string old_;
  bool had_ = false;
};

TEST(DataPaths, BesideTheExecutableWithoutTheVariable) {
  const AssetDirEnv env(nullptr);
  const fs::path exe = fs::read_symlink("/proc/self/exe");
  const fs::path want = (exe.parent_path() / GIMBAL_DATA_FROM_BIN).lexically_normal();
  EXPECT_EQ(asset_dir(), want.string());
  EXPECT_EQ(model_path(Options{}), want.string() + "/aircraft.glb");
  EXPECT_EQ(scenes_path(), want.string() + "/scenes");
  const AssetDirEnv empty("");  // an empty value counts as unset
  EXPECT_EQ(asset_dir(), want.string());
}

TEST(DataPaths, VariableReplacesTheFolderAndModelWins) {
  const AssetDirEnv env("/opt/lecture");
  EXPECT_EQ(asset_dir(), "/opt/lecture");
  EXPECT_EQ(model_path(Options{}), "/opt/lecture/aircraft.glb");
  Options o;
  o.model = "plane.glb";
  EXPECT_EQ(model_path(o), "plane.glb");
}

TEST(DataPaths, SceneByNumber) {
  char name[] = "/tmp/gimbal-data-paths-XXXXXX";
  ASSERT_NE(mkdtemp(name), nullptr);
  const fs::path dir = name;
  fs::create_directory(dir / "scenes");
  std::ofstream(dir / "scenes" / "02-second.txt") << "# Second\nreset\n";
  std::ofstream(dir / "scenes" / "01-first.txt") << "# First\nreset\n";
  std::ofstream(dir / "scenes" / "notes.md") << "not a scene\n";
  {
    const AssetDirEnv env(name);
    EXPECT_EQ(scene_titles(), (std::vector<std::string>{"First", "Second"}));
    EXPECT_EQ(scene_script(1), (dir / "scenes" / "01-first.txt").string());
    EXPECT_EQ(scene_script(2), (dir / "scenes" / "02-second.txt").string());
    try {
      scene_script(3);
      ADD_FAILURE() << "no error for scene 3";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()),
                "--scene 3: " + (dir / "scenes").string() + " has 2 lecture scenes");
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gd
