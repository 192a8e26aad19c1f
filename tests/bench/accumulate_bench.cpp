// Per-step cost of accumulating small rotations (Google Benchmark): QuaternionModel::rotate in the
// global and local frame, with renormalisation on and off, and MatrixModel::rotate with and
// without Gram-Schmidt re-orthonormalisation. Two entry points each:
//   - rotate(dq, frame): the accumulation alone (the step rotation made once, outside the loop);
//   - rotate(axis, degrees, frame): what one script or key step costs (it builds the step rotation
//     from the angle each time: a sin and a cos).
// The step is 0.37 degrees about Y, as in tests/golden/scenes/matrix_drift.txt.
#include <benchmark/benchmark.h>

#include <string>

#include "core/axis.h"
#include "core/frame.h"
#include "core/matrix_model.h"
#include "core/quaternion_model.h"

namespace {

constexpr double kStepDegrees = 0.37;

gd::Frame frame_arg(const benchmark::State& state) {
  return state.range(0) == 0 ? gd::Frame::Global : gd::Frame::Local;
}

void set_label(benchmark::State& state, const char* flag_name) {
  state.SetLabel(std::string(state.range(0) == 0 ? "global" : "local") + ", " + flag_name +
                 (state.range(1) ? " on" : " off"));
}

void BM_QuaternionRotateStep(benchmark::State& state) {
  gd::QuaternionModel m;
  m.set_renormalise(state.range(1) != 0);
  const gd::Frame frame = frame_arg(state);
  const glm::quat dq = gd::axis_quat(gd::Axis::Y, kStepDegrees);
  for (auto _ : state) {
    m.rotate(dq, frame);
    benchmark::DoNotOptimize(m.q());
  }
  state.counters["renormalisations"] = static_cast<double>(m.renormalisations());
  set_label(state, "renormalise");
}

void BM_QuaternionRotateAxis(benchmark::State& state) {
  gd::QuaternionModel m;
  m.set_renormalise(state.range(1) != 0);
  const gd::Frame frame = frame_arg(state);
  double degrees = kStepDegrees;
  benchmark::DoNotOptimize(degrees);
  for (auto _ : state) {
    m.rotate(gd::Axis::Y, degrees, frame);
    benchmark::DoNotOptimize(m.q());
  }
  set_label(state, "renormalise");
}

void BM_MatrixRotateStep(benchmark::State& state) {
  gd::MatrixModel m;
  m.set_orthonormalise(state.range(1) != 0);
  const gd::Frame frame = frame_arg(state);
  const glm::mat3 dr = gd::axis_rotation(gd::Axis::Y, kStepDegrees);
  for (auto _ : state) {
    m.rotate(dr, frame);
    benchmark::DoNotOptimize(m.r());
  }
  set_label(state, "orthonormalise");
}

void BM_MatrixRotateAxis(benchmark::State& state) {
  gd::MatrixModel m;
  m.set_orthonormalise(state.range(1) != 0);
  const gd::Frame frame = frame_arg(state);
  double degrees = kStepDegrees;
  benchmark::DoNotOptimize(degrees);
  for (auto _ : state) {
    m.rotate(gd::Axis::Y, degrees, frame);
    benchmark::DoNotOptimize(m.r());
  }
  set_label(state, "orthonormalise");
}

// Args: {frame (0 global, 1 local), flag (0 off, 1 on)}.
void frame_and_flag(benchmark::internal::Benchmark* b) {
  b->ArgNames({"local", "on"});
  for (int frame : {0, 1})
    for (int flag : {1, 0}) b->Args({frame, flag});
}

BENCHMARK(BM_QuaternionRotateStep)->Apply(frame_and_flag);
BENCHMARK(BM_QuaternionRotateAxis)->Apply(frame_and_flag);
BENCHMARK(BM_MatrixRotateStep)->Apply(frame_and_flag);
BENCHMARK(BM_MatrixRotateAxis)->Apply(frame_and_flag);

}  // namespace

BENCHMARK_MAIN();
