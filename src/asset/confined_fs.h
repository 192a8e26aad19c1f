// tinygltf filesystem callbacks that can only read regular files inside one folder.
//
// tinygltf's own callbacks open whatever path a URI names, and its file lookup also tries the
// current working directory ("." after the base folder). Installing these replaces all of that:
// every path tinygltf asks for must be "<base_dir>/<confined relative path>" (uri_policy.h), must
// still be inside the folder after symlinks are resolved, and must be a regular file within the
// size cap. Writing is always refused. json_prescan.cpp refuses bad URIs earlier with better
// messages; this is the lock behind that door.
#pragma once

#include <string>

#include <tiny_gltf.h>

namespace gd::asset {

struct ConfinedFs {
  // Folder external files are read from, as passed to tinygltf as base_dir. Empty: no external
  // files.
  std::string base_dir;
  // Why the last refused request was refused, when it was refused for a reason other than "not
  // there".
  std::string last_refusal;
};

// The callbacks, with user_data pointing at *fs (which must outlive the tinygltf call).
tinygltf::FsCallbacks confined_fs_callbacks(ConfinedFs* fs);

// Exposed for the tests: the check every callback makes. Returns the resolved path when `path` may
// be read, or "" with *why set.
std::string confined_path(const ConfinedFs& fs, const std::string& path, std::string* why);

}  // namespace gd::asset
