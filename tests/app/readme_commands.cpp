// README's command table and key table are written from the verb table and the key table:
// `--update README.md` rewrites the parts between their markers, `--check README.md` fails while
// either differs (the test app.readme_commands_up_to_date).
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "app/verbs/command.h"
#include "app/verbs/keymap.h"

namespace {

struct Section {
  const char* begin;
  const char* end;
  std::string (*table)();
};

std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string verbs() {
  std::string t = "| command | effect |\n|---|---|\n";
  for (const gd::Verb* v : gd::verb_table()) {
    const std::string usage = std::string(v->name) + (*v->usage ? " " : "") + v->usage;
    t += "| `" + cell(usage) + "` | " + cell(v->help) + " |\n";
  }
  return t;
}

std::string keys() {
  std::string t = "| key | script command or viewer action | what for |\n|---|---|---|\n";
  for (const gd::KeyHelp& k : gd::key_help())
    t += "| " + cell(k.keys) + " | `" + cell(k.does) + "` | " + cell(k.what) + " |\n";
  return t;
}

const Section kSections[] = {
    {"<!-- commands: written by `cmake --build build --target update-readme-commands` from the "
     "verb table; do not edit -->\n",
     "<!-- end of commands -->\n", verbs},
    {"<!-- keys: written by `cmake --build build --target update-readme-commands` from the key "
     "table; do not edit -->\n",
     "<!-- end of keys -->\n", keys},
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 || (std::string(argv[1]) != "--check" && std::string(argv[1]) != "--update")) {
    std::fprintf(stderr, "usage: readme_commands --check|--update README.md\n");
    return 2;
  }
  const std::string path = argv[2];
  std::ifstream in(path);
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  const bool check = std::string(argv[1]) == "--check";
  std::string out = text;
  for (const Section& sec : kSections) {
    const size_t a = out.find(sec.begin), b = out.find(sec.end);
    if (!in || a == std::string::npos || b == std::string::npos || b < a) {
      std::fprintf(stderr, "%s: no table markers %s", path.c_str(), sec.begin);
      return 1;
    }
    const size_t from = a + std::string(sec.begin).size();
    out = out.substr(0, from) + sec.table() + out.substr(b);
  }
  if (!check) {
    std::ofstream(path) << out;
    return 0;
  }
  if (out == text) {
    std::printf("%s: the command and key tables match the verb and key tables\n", path.c_str());
    return 0;
  }
  std::printf(
      "%s: a table differs from the verb or key table; rewrite it with\n"
      "  cmake --build build --target update-readme-commands\n",
      path.c_str());
  return 1;
}
