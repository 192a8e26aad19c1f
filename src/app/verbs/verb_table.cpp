// The verb table and what is derived from it: parsing a line, the mode rule, running a command,
// the "known" list of an unknown command's message, and `--commands`.
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "app/scenes/animation.h"
#include "app/state/motion.h"
#include "app/state/plot_history.h"
#include "app/verbs/verb_args.h"
#include "app/verbs/verbs.h"

namespace gd {

Verb state_verb(const char* name, const char* usage, const char* help, Verb::ParseFn parse,
                Verb::ApplyFn apply) {
  Verb v;
  v.name = name;
  v.usage = usage;
  v.help = help;
  v.parse = parse;
  v.apply = apply;
  return v;
}

Verb driver_verb(const char* name, const char* usage, const char* help, Verb::DriverParseFn parse) {
  Verb v = state_verb(name, usage, help, nullptr, nullptr);
  v.driver = parse;
  return v;
}

namespace {
// A copy of the row with one field set: the modifiers below, each one row of a row's sentence.
template <typename T, typename V>
Verb with(const Verb& row, T Verb::*field, V value) {
  Verb v = row;
  v.*field = value;
  return v;
}
}  // namespace

Verb Verb::moving() const { return with(*this, &Verb::moves, true); }
Verb Verb::checked(CheckFn f) const { return with(*this, &Verb::check, f); }
Verb Verb::saying(SaysFn f) const { return with(*this, &Verb::says, f); }
Verb Verb::changes_mode(NextModeFn f) const { return with(*this, &Verb::next_mode, f); }

Verb Verb::only_in(ModeSet m, const char* why, const char* instead) const {
  Verb v = with(*this, &Verb::modes, m);
  v.mode_why = why;
  v.mode_instead = instead;
  return v;
}

const std::vector<const Verb*>& verb_table() {
  static const std::vector<const Verb*> table = [] {
    std::vector<const Verb*> t;
    for (const auto* group :
         {&verbs::orientation(), &verbs::forms(), &verbs::complex_plane(), &verbs::camera(),
          &verbs::display(), &verbs::timeline(), &verbs::motion()})
      for (const Verb& v : *group) t.push_back(&v);
    return t;
  }();
  return table;
}

const Verb* find_verb(std::string_view name) {
  for (const Verb* v : verb_table())
    if (name == v->name) return v;
  return nullptr;
}

std::string verb_listing() {
  std::string out;
  for (const Verb* v : verb_table())
    out += std::string(v->name) + (*v->usage ? " " : "") + v->usage + "  " + v->help + "\n";
  return out;
}

const char* Command::name() const { return verb ? verb->name : ""; }

std::string describe(const DriverAction& a) {
  switch (a.kind) {
    case DriverAction::Kind::Screenshot:
      return "screenshot " + (a.path.empty() ? std::string("(numbered)") : a.path);
    case DriverAction::Kind::Wait: return "wait";
    case DriverAction::Kind::Step: return a.step < 0 ? "step back" : "step";
    case DriverAction::Kind::Scene:
      if (a.step != 0) return a.step > 0 ? "next scene" : "previous scene";
      return a.scene == 0 ? "leave the scene" : "scene " + std::to_string(a.scene);
    case DriverAction::Kind::Quit: return "quit";
    case DriverAction::Kind::Record:
      if (a.stop) return "record stop";
      return a.path.empty() ? "record / stop" : "record start " + a.path;
  }
  return "";
}

namespace {

bool works_in(const Verb& v, std::optional<Mode> mode) {
  return !mode || (v.modes & mode_bit(*mode));
}

// Edits (insert, delete, replace, swap two neighbours) from a to b: "rotat" is 1 from "rotate".
size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// "'a'", "'a' or 'b'", "'a', 'b' or 'c'"
std::string one_of(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + ("'" + names[i] + "'");
  return out;
}

// A name a typing slip away from a verb gets "did you mean" with the nearest verbs that work in
// the mode at hand (at most 2 edits, and fewer than half the name's letters); any other name,
// the whole table.
std::string unknown(std::string_view name, std::optional<Mode> mode) {
  const size_t most = std::min<size_t>(2, (name.size() - 1) / 2);
  size_t best = most + 1;
  std::vector<std::string> near;
  for (const Verb* v : verb_table()) {
    if (!works_in(*v, mode)) continue;
    const size_t d = edit_distance(name, v->name);
    if (d > most || d > best) continue;
    if (d < best) near.clear();
    best = d;
    if (near.size() < 3) near.push_back(v->name);
  }
  if (!near.empty())
    return "unknown command " + quoted(name) + " (did you mean " + one_of(near) + "?)";
  std::string known;
  for (const Verb* v : verb_table()) known += std::string(known.empty() ? "" : " ") + v->name;
  return "unknown command " + quoted(name) + " (known: " + known + ")";
}

}  // namespace

ParsedLine parse_line(std::string_view line, std::optional<Mode> mode) {
  const std::string_view whole = line;
  if (const size_t hash = line.find('#'); hash != std::string_view::npos)
    line = line.substr(0, hash);
  const std::vector<std::string_view> words = split_words(line);
  ParsedLine r;
  if (words.empty()) return r;
  const Verb* verb = find_verb(words[0]);
  if (!verb) {
    r.error = unknown(words[0], mode);
    return r;
  }
  const Verb::Words args(words.begin() + 1, words.end());
  // Everything after the verb's name, comment included (captions take it verbatim).
  const std::string_view rest =
      whole.substr(static_cast<size_t>(words[0].data() + words[0].size() - whole.data()));
  if (verb->driver) {
    DriverAction a;
    r.error = verb->driver(args, rest, a);
    if (r.error.empty()) r.what = std::move(a);
    return r;
  }
  Command c;
  c.verb = verb;
  r.error = verb->parse(args, rest, c);
  if (r.error.empty()) r.what = std::move(c);
  return r;
}

std::string mode_problem(const Command& c, Mode mode) {
  // A timed command may run wherever the command it spreads may.
  const Verb& v = *(c.inner ? c.inner->verb : c.verb);
  if (v.modes & mode_bit(mode)) return {};
  // The hint, from the rows: those of the verbs named instead that work here, then the first
  // mode this verb works in.
  std::vector<std::string> instead;
  for (std::string_view w : split_words(v.mode_instead))
    if (const Verb* alt = find_verb(w); alt && works_in(*alt, mode)) instead.emplace_back(w);
  std::string first;
  for (Mode m : {Mode::Euler, Mode::Quaternion, Mode::Matrix, Mode::Complex, Mode::Split})
    if (first.empty() && (v.modes & mode_bit(m))) first = std::string("mode ") + mode_name(m);
  const std::string hint =
      "use " + (instead.empty() ? "" : one_of(instead) + ", or ") + one_of({first}) + " first";
  return "'" + std::string(v.name) + "' " + v.mode_why + "; the mode here is " + mode_name(mode) +
         " (" + hint + ")";
}

Mode mode_after(const Command& c, Mode current) {
  return c.verb->next_mode ? c.verb->next_mode(c, current) : current;
}

std::string apply(DemoState& s, const Command& c) {
  if (std::string p = mode_problem(c, s.mode); !p.empty()) return p;
  if (c.verb->check) {
    if (std::string p = c.verb->check(s, c); !p.empty()) return p;
  }
  const bool moves = c.verb->moves;
  if (moves) {
    finish_animation(s);
    s.note.clear();
  }
  c.verb->apply(s, c);
  if (moves) {
    follow_quaternion(s);
    record_trail(s);
  }
  note_jump(s);             // the plots break where a command set the state at once
  s.caption_mode = s.mode;  // a script's caption goes with its mode (a key's: Session::handle)
  return {};
}

std::string feedback(const DemoState& s, const Command& c) {
  return c.verb->says ? c.verb->says(s) : std::string();
}

}  // namespace gd
