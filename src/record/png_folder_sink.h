// --record DIR/: every frame as DIR/frame-000001.png, -000002, ... (no FFmpeg needed). The frames
// are written into a temporary folder beside DIR and the folder is renamed onto DIR at the end,
// so DIR is complete or absent; DIR may exist beforehand only as an empty folder.
#pragma once

#include <string>

#include "record/frame_sink.h"

namespace gd {

class PngFolderSink : public FrameSink {
 public:
  explicit PngFolderSink(const SinkSpec& spec);
  ~PngFolderSink() override { abort(); }

  // frame-000001.png for n = 1 (six digits, more when needed).
  static std::string frame_name(long long n);

 protected:
  void encode(const std::vector<std::uint8_t>& rgba_bottom_up) override;
  void close_and_rename() override;
  void discard() noexcept override;

 private:
  std::string dir_;   // the path without its trailing slashes
  std::string temp_;  // the folder being filled
};

}  // namespace gd
