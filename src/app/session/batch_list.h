// What `--headless --batch LIST` renders: the entries of a folder of scripts, a list file or
// standard input, read and checked before any GL context exists. No GL here.
//
//   folder     every *.txt in it, in name order (byte order), to OUT_DIR/NAME.png
//   list file  lines `SCRIPT OUT.png [WxH] [--model FILE]`; '#' starts a comment line; paths
//              without spaces; SCRIPT and FILE relative to the list's folder, OUT to --out-dir
//              when given, else to the list's folder
//   -          the same list on standard input (relative paths from the current folder)
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace gd {

// The list as a whole cannot be used (unreadable, too long, a folder without --out-dir):
// what() is one line naming it.
class BatchListError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct BatchEntry {
  std::string where;    // "LIST:LINE" for a list line, the script's path for a folder's script
  std::string problem;  // non-empty: the line is bad (one line, without `where`) and not rendered
  std::string script;
  std::string out;    // NAME.png; NAME.json goes beside it
  std::string model;  // empty: the batch's model
  int width = 0, height = 0;
};

struct BatchDefaults {
  std::string out_dir;  // empty: none given
  int width = 1280, height = 720;
};

// A list (or standard input) bigger than this, or with more entries, is refused whole: a batch
// is a course's scenes or a test suite, and a runaway generator should not render for hours.
constexpr long long kMaxBatchListBytes = 16 << 20;
constexpr size_t kMaxBatchEntries = 10000;

// Throws BatchListError. Bad lines are entries with a problem, in their place.
std::vector<BatchEntry> read_batch_list(const std::string& list, const BatchDefaults& d);

// "DIR/NAME.png" -> "DIR/NAME.json".
std::string json_path_for(const std::string& png);

}  // namespace gd
