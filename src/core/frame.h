// Frame of reference for an accumulated rotation (docs/lecture.md section 3).
//   global (world axes):  R <- dR * R,  q <- dq * q
//   local  (model axes):  R <- R * dR,  q <- q * dq
#pragma once

#include <optional>
#include <string_view>

namespace gd {

enum class Frame { Global, Local };

const char* frame_name(Frame f);  // "global", "local"
std::optional<Frame> parse_frame(std::string_view name);

}  // namespace gd
