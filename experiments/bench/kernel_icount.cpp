// Instruction counts of the kernels' entry points, for before / after
// comparisons of a code change that must not slow them down: timings on the
// shared VM drift by tens of percent, instruction counts under callgrind do
// not. A fixed number of calls per phase, each phase its own function (noipa:
// not inlined, not merged with an identical one), so
//   valgrind --tool=callgrind --callgrind-out-file=cg.out ./wavetank_kernel_icount
//   callgrind_annotate --inclusive=yes cg.out | grep phase_
// gives the instructions of exactly those calls. Only the public API is used,
// so this one file also builds against an older tree (see README.md, "Each
// formula once"). valgrind cannot run AVX-512: count in a -march=x86-64-v3
// build (as the ctest kernels.avx2_build does), e.g. configure build/v3 with
//   cmake -S . -B build/v3 -G Ninja -DCMAKE_BUILD_TYPE=Release -DWAVETANK_NATIVE=OFF -DCMAKE_CXX_FLAGS=-march=x86-64-v3
// and build it with ninja -C build/v3 wavetank_kernel_icount.
// Each fused phase is preceded by one uncounted step: the single pass picks
// its buffer placement (ApproxWork::place, a search whose length depends on
// heap addresses) on its first step. The printed checksum of the end states
// must agree between the two builds compared.
#include <cstdio>
#include <string>
#include <vector>

#include "integrators/fused/fused_euler.hpp"
#include "io/scene_io.hpp"
#include "models/aligned.hpp"
#include "models/kernels/fast_forces.hpp"
#include "models/spring_mass.hpp"

namespace {

using namespace wavetank;

// N x NY (NY = N unless given), fixed edges, the paper's parameters, a central kick
Scene scene(int N, bool fast_inv, bool paper_stretch, int NY = 0) {
  const std::string toml = "[grid]\nnx = " + std::to_string(N) + "\nny = " + std::to_string(NY ? NY : N) +
                           "\n[[disturbance]]\nkind = \"velocity\"\nt = 0.0\ncenter = [24.5, 24.5]\n"
                           "radius = 2.0\namplitude = 1.0\n";
  std::vector<std::string> ov = {std::string("model.inv_sqrt=\"") + (fast_inv ? "fast" : "exact") + "\""};
  if (paper_stretch) ov.push_back("model.stretch=\"paper\"");
  return parse_scene(toml, "icount.toml", ov);
}

template <class T>
struct State {
  SpringMassModel<T> m;
  AlignedVector<T> y;
  explicit State(const Scene& sc) : m(sc), y(2 * m.ndof(), T(0)) { m.apply_impulse(0, y.data(), y.data() + m.ndof()); }
  T* x() { return y.data(); }
  T* v() { return y.data() + m.ndof(); }
};

constexpr int kCalls = 200;  // per 50 x 50 phase

template <class T>
void steps(State<T>& s, kernels::FusedSymplecticEuler<T>& f, int n) {
  for (int i = 0; i < n; ++i) f.step(s.x(), s.v(), 0.4, 1);
}

[[gnu::noipa]] void phase_fused_float(State<float>& s, kernels::FusedSymplecticEuler<float>& f) { steps(s, f, kCalls); }
[[gnu::noipa]] void phase_fused_float_fast(State<float>& s, kernels::FusedSymplecticEuler<float>& f) { steps(s, f, kCalls); }
[[gnu::noipa]] void phase_fused_double(State<double>& s, kernels::FusedSymplecticEuler<double>& f) { steps(s, f, kCalls); }
[[gnu::noipa]] void phase_single_pass_paper(State<float>& s, kernels::FusedSymplecticEuler<float>& f) { steps(s, f, kCalls); }
[[gnu::noipa]] void phase_single_pass_stable(State<float>& s, kernels::FusedSymplecticEuler<float>& f) { steps(s, f, kCalls); }
[[gnu::noipa]] void phase_wide_fused_float(State<float>& s, kernels::FusedSymplecticEuler<float>& f) { steps(s, f, 10); }
template <class T>
[[gnu::noipa]] void force_calls(State<T>& s, AlignedVector<T>& f, int n) {
  for (int i = 0; i < n; ++i) kernels::fast_spring_forces(s.m.params(), s.x(), f.data(), 1);
}
[[gnu::noipa]] void phase_force_float(State<float>& s, AlignedVector<float>& f) { force_calls(s, f, kCalls); }
[[gnu::noipa]] void phase_force_double(State<double>& s, AlignedVector<double>& f) { force_calls(s, f, kCalls); }
[[gnu::noipa]] void phase_wide_force_float(State<float>& s, AlignedVector<float>& f) { force_calls(s, f, 10); }
[[gnu::noipa]] void phase_height_float(const ModelParams& p, AlignedVector<float>& z, AlignedVector<float>& f) {
  for (int i = 0; i < kCalls; ++i) kernels::fast_height_forces(p, z.data(), f.data(), 1);
}
[[gnu::noipa]] void phase_reference_float(State<float>& s, AlignedVector<float>& f) {
  for (int i = 0; i < kCalls / 10; ++i) s.m.reference_spring_forces(s.x(), f.data());
}
[[gnu::noipa]] void phase_node_centric_float(State<float>& s, AlignedVector<float>& f) {
  for (int i = 0; i < kCalls / 10; ++i) kernels::node_centric_spring_forces(s.m.params(), s.x(), f.data());
}

}  // namespace

int main() {
  double sum = 0;
  auto add = [&](const auto& v) {
    for (const auto e : v) sum += double(e);
  };
  {  // rows of 1024 nodes: the row sweep (rows wider than half a flat block)
    State<float> w(scene(1024, false, false, 40));
    kernels::FusedSymplecticEuler<float> f;
    f.init(w.m, 1);
    steps(w, f, 1);
    phase_wide_fused_float(w, f);
    AlignedVector<float> fw(w.m.ndof());
    phase_wide_force_float(w, fw);
    add(w.y), add(fw);
  }
  State<float> a(scene(50, false, false)), b(scene(50, true, false)), c(scene(50, false, true)), e(scene(50, false, false));
  State<double> d(scene(50, false, false));
  kernels::FusedSymplecticEuler<float> fa, fb, fc, fe;
  kernels::FusedSymplecticEuler<double> fd;
  fa.init(a.m, 1), fb.init(b.m, 1), fd.init(d.m, 1);
  fc.init(c.m, 1, kernels::Arithmetic::approximate), fe.init(e.m, 1, kernels::Arithmetic::approximate);
  steps(a, fa, 1), steps(b, fb, 1), steps(c, fc, 1), steps(e, fe, 1), steps(d, fd, 1);
  phase_fused_float(a, fa);
  phase_fused_float_fast(b, fb);
  phase_fused_double(d, fd);
  phase_single_pass_paper(c, fc);
  phase_single_pass_stable(e, fe);
  AlignedVector<float> ff(a.m.ndof());
  AlignedVector<double> fdd(d.m.ndof());
  phase_force_float(a, ff);
  phase_force_double(d, fdd);
  AlignedVector<float> z(a.m.nodes(), 0.01f), fz(a.m.nodes());
  for (std::size_t k = 0; k < z.size(); k += 7) z[k] = -0.02f;
  phase_height_float(a.m.params(), z, fz);
  phase_reference_float(a, ff);
  phase_node_centric_float(a, ff);
  add(a.y), add(b.y), add(c.y), add(d.y), add(e.y), add(ff), add(fdd), add(fz);
  std::printf("checksum %.17g\n", sum);
  return 0;
}
