#include "app/session/batch_list.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/scenes/script_source.h"
#include "app/session/cli.h"

namespace gd {

namespace fs = std::filesystem;

namespace {

std::string join(const std::string& dir, const std::string& path) {
  if (dir.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(dir) / path).string();
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::vector<BatchEntry> from_folder(const std::string& dir, const BatchDefaults& d) {
  if (d.out_dir.empty())
    throw BatchListError(dir + ": a folder of scripts needs --out-dir DIR for its images");
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (ends_with(name, ".txt") && name.size() > 4) names.push_back(name);
    if (names.size() > kMaxBatchEntries)
      throw BatchListError(dir + ": more than " + std::to_string(kMaxBatchEntries) +
                           " scripts; a batch takes at most that many");
  }
  if (ec) throw BatchListError(dir + ": cannot list the folder (" + ec.message() + ")");
  std::sort(names.begin(), names.end());
  std::vector<BatchEntry> entries;
  for (const std::string& name : names) {
    BatchEntry e;
    e.script = join(dir, name);
    e.where = e.script;
    e.out = join(d.out_dir, name.substr(0, name.size() - 4) + ".png");
    e.width = d.width;
    e.height = d.height;
    entries.push_back(e);
  }
  return entries;
}

// The whole list, read with a cap so that `--batch /dev/zero` stops at once.
std::string read_list_text(const std::string& list, const std::string& name) {
  std::ifstream file;
  std::istream* in = &std::cin;
  if (list != "-") {
    file.open(list, std::ios::binary);
    if (!file) throw BatchListError(name + ": cannot open the list");
    in = &file;
  }
  std::string text;
  char buf[65536];
  while (*in) {
    in->read(buf, sizeof buf);
    text.append(buf, static_cast<size_t>(in->gcount()));
    if (static_cast<long long>(text.size()) > kMaxBatchListBytes)
      throw BatchListError(
          name + ": the list is larger than " + std::to_string(kMaxBatchListBytes >> 20) +
          " MiB; a batch takes at most " + std::to_string(kMaxBatchEntries) + " entries");
  }
  if (in->bad()) throw BatchListError(name + ": cannot read the list");
  return text;
}

BatchEntry parse_line(const std::string& line, const std::string& base, const BatchDefaults& d) {
  std::istringstream words(line);
  std::vector<std::string> w;
  for (std::string word; words >> word;) w.push_back(word);
  BatchEntry e;
  e.width = d.width;
  e.height = d.height;
  if (line.find('\0') != std::string::npos) {
    e.problem = "a NUL byte: a list is text, one `SCRIPT OUT.png [WxH]` a line";
    return e;
  }
  if (w.size() < 2) {
    e.problem = "expected `SCRIPT OUT.png [WxH] [--model FILE]`, got '" + line + "'";
    return e;
  }
  e.script = join(base, w[0]);
  if (!ends_with(w[1], ".png") || w[1].size() < 5) {
    e.problem = "image '" + w[1] + "': the file name must end in .png";
    return e;
  }
  e.out = join(d.out_dir.empty() ? base : d.out_dir, w[1]);
  size_t i = 2;
  if (i < w.size() && w[i] != "--model") {
    if (std::string p = parse_size(w[i], e.width, e.height); !p.empty()) {
      e.problem = "size " + p;
      return e;
    }
    ++i;
  }
  if (i < w.size() && w[i] == "--model") {
    if (i + 1 >= w.size()) {
      e.problem = "--model needs a file name";
      return e;
    }
    e.model = join(base, w[i + 1]);
    i += 2;
  }
  if (i < w.size())
    e.problem = "unexpected '" + w[i] + "' (a line is `SCRIPT OUT.png [WxH] [--model FILE]`)";
  return e;
}

}  // namespace

std::vector<BatchEntry> read_batch_list(const std::string& list, const BatchDefaults& d) {
  std::error_code ec;
  if (list != "-" && fs::is_directory(list, ec)) return from_folder(list, d);
  const std::string name = list == "-" ? kStdinName : list;
  const std::string text = read_list_text(list, name);
  const std::string base = list == "-" ? "" : fs::path(list).parent_path().string();

  std::vector<BatchEntry> entries;
  size_t start = 0;
  int number = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    start = end + 1;
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    if (entries.size() == kMaxBatchEntries)
      throw BatchListError(name + ":" + std::to_string(number) + ": more than " +
                           std::to_string(kMaxBatchEntries) +
                           " entries; a batch takes at most that many (split the list)");
    BatchEntry e = parse_line(line, base, d);
    e.where = name + ":" + std::to_string(number);
    entries.push_back(std::move(e));
  }
  return entries;
}

std::string json_path_for(const std::string& png) {
  return png.substr(0, png.size() - 4) + ".json";
}

}  // namespace gd
