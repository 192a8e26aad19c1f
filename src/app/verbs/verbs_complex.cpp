// Verbs of the complex plane (complex mode, the lecture's section 5): z turned by unit numbers,
// multiplied by any number (magnitudes multiply, angles add), or set.
#include "app/state/motion.h"
#include "app/verbs/verb_args.h"
#include "app/verbs/verbs.h"

namespace gd::verbs {

namespace {

constexpr ModeSet kComplexMode = mode_bit(Mode::Complex);
constexpr const char* kComplexWhy = "multiplies z, which exists in complex mode";
// Bounds that keep the figure on the screen: |z| from 1/100 to 100.
constexpr double kMaxPart = 100.0, kMinLength = 0.01, kMaxLength = 100.0;

std::string parse_cturn(const Verb::Words& a, std::string_view, Command& c) {
  if (auto e = expect_args("cturn", 1, a, "cturn DEGREES"); !e.empty()) return e;
  return parse_degrees(a[0], c.degrees);
}

void apply_cturn(DemoState& s, const Command& c) { multiply_z(s, unit_complex(c.degrees)); }

// A B, the number A + Bi.
std::string parse_number_pair(const char* name, const Verb::Words& a, Command& c) {
  if (auto e = expect_args(name, 2, a, std::string(name) + " A B (the number A + Bi)"); !e.empty())
    return e;
  for (int k = 0; k < 2; ++k) {
    const auto v = parse_number(a[static_cast<size_t>(k)], kMaxPart);
    if (!v) return "bad number " + quoted(a[static_cast<size_t>(k)]) + ": expected -100 to 100";
    c.vec[k] = *v;
  }
  if (std::hypot(c.vec.x, c.vec.y) < kMinLength)
    return std::string("'") + name + "' needs a number at least 0.01 from 0 (it would take z to 0)";
  return {};
}

std::string parse_cmul(const Verb::Words& a, std::string_view, Command& c) {
  return parse_number_pair("cmul", a, c);
}

std::string length_in_range(const DemoState& s, const Command& c) {
  const Complex w(c.vec.x, c.vec.y);
  const double after = std::abs(c.name() == std::string("cmul") ? s.z * w : w);
  if (after >= kMinLength && after <= kMaxLength) return {};
  return std::string("'") + c.name() + "' would make |z| " + std::to_string(after) +
         ": keep it from 0.01 to 100 (the figure must stay on the screen)";
}

void apply_cmul(DemoState& s, const Command& c) { multiply_z(s, {c.vec.x, c.vec.y}); }

std::string parse_cset(const Verb::Words& a, std::string_view, Command& c) {
  return parse_number_pair("cset", a, c);
}

void apply_cset(DemoState& s, const Command& c) {
  s.z = {c.vec.x, c.vec.y};
  s.z_factor.reset();
}

}  // namespace

const std::vector<Verb>& complex_plane() {
  static const std::vector<Verb> rows = {
      state_verb("cturn", "DEGREES", "complex mode: z times the unit number cos D + i sin D",
                 parse_cturn, apply_cturn)
          .only_in(kComplexMode, kComplexWhy),
      state_verb("cmul", "A B",
                 "complex mode: z times A + Bi (the figure scales by |A + Bi|, the angles add)",
                 parse_cmul, apply_cmul)
          .only_in(kComplexMode, kComplexWhy)
          .checked(length_in_range),
      state_verb("cset", "A B", "complex mode: z = A + Bi", parse_cset, apply_cset)
          .only_in(kComplexMode, kComplexWhy)
          .checked(length_in_range),
  };
  return rows;
}

}  // namespace gd::verbs
