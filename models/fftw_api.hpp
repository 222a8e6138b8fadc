// The FFTW C API by precision, for the two places that plan transforms: iWave's
// spectral operator (models/iwave_spectral.cpp) and the references' spectral
// grids (reference/fftw_plan.cpp, which sits above models). FFTW names every
// call once per precision (fftw_..., fftwf_...); one macro body maps both, so
// the float and double paths cannot drift apart. Includes <fftw3.h>: for
// sources that link FFTW themselves, not for public headers.
#pragma once
#include <fftw3.h>

#include <cstddef>
#include <mutex>

namespace wavetank::fftw {

// FFTW's planner (plan creation and destruction) is not thread-safe and is
// one global state for both precisions: every planning call in the program
// holds this one lock.
std::mutex& planner_mutex();

template <class T>
struct Api;

// P: the FFTW prefix of precision T (fftw, fftwf).
#define WAVETANK_FFTW_API(T, P)                                                                          \
  template <>                                                                                            \
  struct Api<T> {                                                                                        \
    using plan = P##_plan;                                                                               \
    using complex = P##_complex;                                                                         \
    using iodim = P##_iodim;                                                                             \
    static void* alloc(std::size_t bytes) { return P##_malloc(bytes); }                                  \
    static void free(void* p) { P##_free(p); }                                                           \
    static void destroy(plan p) { P##_destroy_plan(p); }                                                 \
    static void execute(plan p) { P##_execute(p); }                                                      \
    /* 2-D plans of a row-major n0 x n1 array (FFTW_ESTIMATE: the same plan on every run) */            \
    static plan r2c_2d(int n0, int n1, T* in, complex* out) {                                            \
      return P##_plan_dft_r2c_2d(n0, n1, in, out, FFTW_ESTIMATE);                                        \
    }                                                                                                    \
    static plan c2r_2d(int n0, int n1, complex* in, T* out) {                                            \
      return P##_plan_dft_c2r_2d(n0, n1, in, out, FFTW_ESTIMATE);                                        \
    }                                                                                                    \
    static plan r2r_2d(int n0, int n1, T* io, fftw_r2r_kind k0, fftw_r2r_kind k1) {                     \
      return P##_plan_r2r_2d(n0, n1, io, io, k0, k1, FFTW_ESTIMATE);                                     \
    }                                                                                                    \
    /* 1-D in-place guru plans over a strided buffer, run on any buffer of that layout (new-array      \
       execute) */                                                                                       \
    static plan guru_dft(const iodim* d, const iodim* loops, int n_loops, void* buf, int sign) {         \
      auto* c = static_cast<complex*>(buf);                                                              \
      return P##_plan_guru_dft(1, d, n_loops, loops, c, c, sign, FFTW_ESTIMATE);                         \
    }                                                                                                    \
    static plan guru_r2r(const iodim* d, const iodim* loops, int n_loops, void* buf, fftw_r2r_kind k) {  \
      auto* r = static_cast<T*>(buf);                                                                    \
      return P##_plan_guru_r2r(1, d, n_loops, loops, r, r, &k, FFTW_ESTIMATE);                           \
    }                                                                                                    \
    static void execute_dft(plan p, void* buf) {                                                         \
      auto* c = static_cast<complex*>(buf);                                                              \
      P##_execute_dft(p, c, c);                                                                          \
    }                                                                                                    \
    static void execute_r2r(plan p, void* buf) {                                                         \
      auto* r = static_cast<T*>(buf);                                                                    \
      P##_execute_r2r(p, r, r);                                                                          \
    }                                                                                                    \
  };
WAVETANK_FFTW_API(double, fftw)
WAVETANK_FFTW_API(float, fftwf)
#undef WAVETANK_FFTW_API

}  // namespace wavetank::fftw
