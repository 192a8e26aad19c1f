#include "viewer/model_watch.h"

#include <stdexcept>

#include "asset/gltf_loader.h"

namespace gd {

namespace {
constexpr const char* kKept = "; the model on screen stays";
}  // namespace

ModelWatch::ModelWatch(std::string path, FrameTarget& target, std::function<void()> wake)
    : path_(std::move(path)), target_(target), watch_(path_, std::move(wake)) {}

ModelWatch::Result ModelWatch::poll() {
  Result r;
  switch (watch_.take()) {
    case FileWatch::Change::None: return r;
    case FileWatch::Change::Gone:
      r.message = path_ + ": the model file was removed or renamed" + kKept;
      r.error = true;
      return r;
    case FileWatch::Change::Changed: break;
  }
  try {
    target_.replace_model(load_model(path_));
    r.message = path_ + ": the model file changed on disk: reloaded";
  } catch (const std::exception& e) {  // LoadError, or RenderError for the new model's GL data
    r.message = std::string(e.what()) + kKept;
    r.error = true;
  }
  return r;
}

}  // namespace gd
