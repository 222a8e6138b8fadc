// Fast spring forces f(x) of the paper's grid for the generic right-hand
// side (Model::spring_forces, hence accel/rhs for SUNDIALS, GSL, RK4, ...):
// the edge-centric row sweep of sweep.hpp, SIMD over each row, OpenMP over
// row chunks for large grids. Results equal the clear implementation
// (models/spring_mass.cpp, reference_spring_forces) as values: same
// operations in the same order per node.
// Covered: every edge kind (fixed, vertical, periodic, half_cell), s, with or
// without diagonals, both stretch forms, exact 1/l and the fast 1/l with 1 or
// 2 Newton steps, grids of at least 3 x 3. Anything else (0, 3 or 4 Newton
// steps, tiny grids) is left to the clear implementation: see fast_supported.
#pragma once
#include <cstddef>

#include "models/params.hpp"

namespace wavetank::kernels {

bool fast_supported(const ModelParams& p);

// threads <= 0: OpenMP's maximum for grids of 2^16 nodes or more, else 1.
int default_threads(const ModelParams& p, int threads);

// Full model: x = [ux(n) uy(n) uz(n)], f likewise. Requires fast_supported.
template <class T>
void fast_spring_forces(const ModelParams& p, const T* x, T* f, int threads = 0);

// Height model: x = [uz(n)], f = [fz(n)]. Requires fast_supported.
template <class T>
void fast_height_forces(const ModelParams& p, const T* x, T* f, int threads = 0);

// The grid's spring families (spring_formula.hpp's Bonds): E and N with
// stiffness factor 1 or 1/2 (h: on a half-cell edge), the diagonals NE, NW.
enum class Family { E, Eh, N, Nh, NE, NW };

// n springs of family fam from a[c][i] to b[c][i], through the force passes'
// own SIMD loop (sweep.hpp's Sweep::run, compiled as for them) with p's
// spring formula: g[c][i] = coef r_c (full model, nc = 3), or coef dz
// (height model, nc = 1: z only). The per-spring values the passes sum, for
// the bitwise tests (tests/kernels/kernels_test.cpp). Requires fast_supported(p).
template <class T>
void family_springs(const ModelParams& p, Family fam, int nc, int n, const T* const* a, const T* const* b,
                    T* const* g);

// Benchmark variant: node-centric (each node evaluates its own eight springs,
// so every spring is computed twice, no buffers), full model, one thread.
// Non-periodic edges only (returns false and does nothing otherwise).
template <class T>
bool node_centric_spring_forces(const ModelParams& p, const T* x, T* f);

}  // namespace wavetank::kernels
