// The verb table and what is derived from it: parsing a line, the mode rule, running a command,
// the "known" list of an unknown command's message, and `--commands`.
#include <cmath>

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

Verb Verb::only_in(ModeSet m, const char* why, const char* hint) const {
  Verb v = with(*this, &Verb::modes, m);
  v.mode_why = why;
  v.mode_hint = hint;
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

std::string unknown(std::string_view name) {
  std::string known;
  for (const Verb* v : verb_table()) known += std::string(known.empty() ? "" : " ") + v->name;
  return "unknown command " + quoted(name) + " (known: " + known + ")";
}

}  // namespace

ParsedLine parse_line(std::string_view line) {
  const std::string_view whole = line;
  if (const size_t hash = line.find('#'); hash != std::string_view::npos)
    line = line.substr(0, hash);
  const std::vector<std::string_view> words = split_words(line);
  ParsedLine r;
  if (words.empty()) return r;
  const Verb* verb = find_verb(words[0]);
  if (!verb) {
    r.error = unknown(words[0]);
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
  return "'" + std::string(v.name) + "' " + v.mode_why + "; the mode here is " + mode_name(mode) +
         " (" + v.mode_hint + ")";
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
  note_jump(s);  // the plots break where a command set the state at once
  return {};
}

std::string feedback(const DemoState& s, const Command& c) {
  return c.verb->says ? c.verb->says(s) : std::string();
}

}  // namespace gd
