#include "core/frame.h"

namespace gd {

const char* frame_name(Frame f) { return f == Frame::Global ? "global" : "local"; }

std::optional<Frame> parse_frame(std::string_view name) {
  if (name == "global") return Frame::Global;
  if (name == "local") return Frame::Local;
  return std::nullopt;
}

}  // namespace gd
