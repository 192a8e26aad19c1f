#include "record/png_folder_sink.h"

#include <dirent.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "platform/png_writer.h"

namespace gd {

namespace {

bool is_empty_folder(const std::string& dir) {
  DIR* d = ::opendir(dir.c_str());
  if (!d) return false;
  bool empty = true;
  while (const dirent* e = ::readdir(d)) {
    if (std::strcmp(e->d_name, ".") != 0 && std::strcmp(e->d_name, "..") != 0) {
      empty = false;
      break;
    }
  }
  ::closedir(d);
  return empty;
}

std::string cannot_write(const std::string& path, int err) {
  return path + ": cannot write (" + std::strerror(err) + ")";
}

}  // namespace

PngFolderSink::PngFolderSink(const SinkSpec& spec) : FrameSink(spec), dir_(spec.path) {
  while (dir_.size() > 1 && dir_.back() == '/') dir_.pop_back();
  if (dir_ == "/") throw RecordError(spec.path + ": cannot record into the root folder");
  struct stat st {};
  if (::stat(dir_.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) throw RecordError(spec.path + ": exists and is not a folder");
    if (!is_empty_folder(dir_))
      throw RecordError(spec.path +
                        ": the folder is not empty (the frames would mix with what is there)");
  }
  const std::string temp = temporary_name(dir_);
  if (::mkdir(temp.c_str(), 0777) != 0) throw RecordError(cannot_write(spec.path, errno));
  temp_ = temp;
}

std::string PngFolderSink::frame_name(long long n) {
  char name[40];
  std::snprintf(name, sizeof name, "frame-%06lld.png", n);
  return name;
}

void PngFolderSink::encode(const std::vector<std::uint8_t>& rgba) {
  const std::string path = temp_ + "/" + frame_name(frames() + 1);
  try {
    write_png(path, spec().width, spec().height, rgba);
  } catch (const OutputError& e) {
    // write_png names the frame in the temporary folder; the user asked for DIR/.
    const std::string what = e.what();
    throw RecordError(spec().path +
                      (what.rfind(path, 0) == 0 ? what.substr(path.size()) : ": " + what));
  }
}

void PngFolderSink::close_and_rename() {
  // rename() replaces an empty folder in one step, and fails on one that is not empty.
  if (::rename(temp_.c_str(), dir_.c_str()) != 0) {
    const int err = errno;
    if (err == ENOTEMPTY || err == EEXIST)
      throw RecordError(spec().path + ": the folder is not empty (something else wrote there)");
    throw RecordError(cannot_write(spec().path, err));
  }
  temp_.clear();
}

void PngFolderSink::discard() noexcept {
  if (temp_.empty()) return;
  std::error_code ec;
  std::filesystem::remove_all(temp_, ec);
  temp_.clear();
}

}  // namespace gd
