#include "core/frame.h"

namespace gd {

const char* frame_name(Frame f) { return f == Frame::Global ? "global" : "local"; }

std::optional<Frame> parse_frame(std::string_view name) {
  // "world" and "body" as the README and the lecture also call them.
  if (name == "global" || name == "world") return Frame::Global;
  if (name == "local" || name == "body") return Frame::Local;
  return std::nullopt;
}

}  // namespace gd
