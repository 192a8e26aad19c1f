// Per-tick cost of the motion plots' history and per-frame cost of the plot panel (Google
// Benchmark), each against the tick it rides on, measured in the same run:
//   - SpinTick: one tick of a spin (the models turn, the stack is re-solved, the history records);
//   - HistoryTick: the history's share of that (tick_history alone, on a state that moves);
//   - PlotPanel: the strip chart built from a full 10 s history at 1280x720 (once a frame).
// Argument 0: euler mode (the stack's angles), 1: quaternion mode (the angles read back).
#include <benchmark/benchmark.h>

#include "app/scenes/animation.h"
#include "app/scenes/script.h"
#include "app/screen/plot_panel.h"
#include "app/state/plot_history.h"

namespace {

gd::DemoState spinning(const benchmark::State& state, double seconds) {
  gd::DemoState s;
  const std::string mode = state.range(0) == 0 ? "euler" : "quaternion";
  const std::string text =
      "mode " + mode + "\nplot rates\nspin axis 1 0 0.08 30 " + std::to_string(seconds) + "\n";
  const gd::Script script = gd::parse_script(text, "bench", gd::Mode::Euler);
  for (const gd::ScriptLine& l : script.lines) gd::apply(s, *l.command());
  return s;
}

void BM_SpinTick(benchmark::State& state) {
  gd::DemoState s = spinning(state, 600.0);
  for (auto _ : state) {
    if (!s.animation) gd::start_spin(s, glm::normalize(glm::dvec3(1.0, 0.0, 0.08)), 18000.0, 600.0);
    gd::advance_animation(s);
    benchmark::DoNotOptimize(s.history.samples.back());
  }
  state.SetLabel(state.range(0) == 0 ? "euler" : "quaternion");
}

void BM_HistoryTick(benchmark::State& state) {
  gd::DemoState s = spinning(state, 600.0);
  gd::advance_animation(s);
  double degrees = 0.0;
  for (auto _ : state) {
    // The state moves a little each time, as in a tick (the move itself is not timed apart).
    degrees += 0.5;
    s.angles[0] = degrees;
    gd::tick_history(s);
    benchmark::DoNotOptimize(s.history.samples.back());
  }
  state.SetLabel(state.range(0) == 0 ? "euler" : "quaternion");
}

void BM_PlotPanel(benchmark::State& state) {
  gd::DemoState s = spinning(state, 10.0);
  gd::finish_animation(s);
  for (auto _ : state) {
    const gd::PlotPanel p =
        gd::plot_panel(s, *gd::hud_font(), 20.0f, 20.0f, 1280, 720, 10.0f, 680.0f);
    benchmark::DoNotOptimize(p.strokes.data());
  }
  state.counters["samples"] = static_cast<double>(s.history.samples.size());
  state.SetLabel(state.range(0) == 0 ? "euler" : "quaternion");
}

BENCHMARK(BM_SpinTick)->Arg(0)->Arg(1);
BENCHMARK(BM_HistoryTick)->Arg(0)->Arg(1);
BENCHMARK(BM_PlotPanel)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
