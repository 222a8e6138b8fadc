// FlushSubnormals: float subnormals flushed to zero while a fast-arithmetic
// kernel runs (fused_euler.cpp's approximate / estimate step, shade.cpp).
#pragma once
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace wavetank::kernels {

// Float subnormals (|u| < 2^-126) flushed to zero, inputs and results
// (MXCSR FTZ and DAZ), for the lifetime of the guard on the calling thread;
// the caller's mode is restored after. Ahead of a wave front the spring-mass
// state is exactly tiny rather than zero (each step reaches one node further,
// with factorially small weights), so dz^2 and the forces there are float
// subnormals from the first steps on, and every operation on one takes a
// microcode assist (measured: 12-17 % of the single-pass 50 x 50 step; the
// normals pass of a rippled 50 x 50 state ran 2.5x slower without it). Used
// by the approximate / estimate arithmetic and by the float shading pass:
// the exact arithmetic keeps the reference's results bit for bit,
// subnormals included.
struct FlushSubnormals {
#if defined(__SSE__)
  unsigned saved = 0;
  bool on = false;
  explicit FlushSubnormals(bool enable) : on(enable) {
    if (!on) return;
    saved = _mm_getcsr();
    _mm_setcsr(saved | 0x8040u);  // FTZ (bit 15) | DAZ (bit 6)
  }
  ~FlushSubnormals() {  // the two modes back; exception flags raised meanwhile stay raised
    if (on) _mm_setcsr((_mm_getcsr() & ~0x8040u) | (saved & 0x8040u));
  }
#else
  explicit FlushSubnormals(bool) {}
#endif
  FlushSubnormals(const FlushSubnormals&) = delete;
  FlushSubnormals& operator=(const FlushSubnormals&) = delete;
};

}  // namespace wavetank::kernels
