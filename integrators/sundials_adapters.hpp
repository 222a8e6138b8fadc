// SUNDIALS 6.4 adapters (double only: sunrealtype is double): CVODE (Adams,
// BDF; Newton with matrix-free SPGMR on the model's exact Jacobian-vector
// product, or a dense direct solver on the model's assembled Jacobian),
// ARKODE ERKStep with a named Butcher table (adaptive or fixed step),
// ARKStep with an implicit DIRK table (Newton + SPGMR), and ARKStep IMEX
// (additive ARK 4(3)6L: the springs implicit, damping and external forces
// explicit; Newton with the sparse CSR Jacobian and SUNDIALS' KLU). The
// SUNDIALS headers stay in sundials_adapters.cpp and sundials_support.*;
// the registry sees only this spec.
#pragma once
#include <memory>
#include <string>

#include "integrators/integrator.hpp"

namespace wavetank {

enum class SundialsKind { cvode_adams, cvode_bdf, arkode_erk, arkode_dirk, arkode_imex };
// schur: CVODE only, second-order models: the velocity Schur complement and
// a sparse LDLT (integrators/sundials_schur.hpp)
enum class SundialsLinSol { spgmr, dense, klu, schur };

struct SundialsSpec {
  std::string name;
  SundialsKind kind = SundialsKind::cvode_bdf;
  SundialsLinSol linsol = SundialsLinSol::spgmr;
  int table = -1;      // ARKODE_ERKTableID / ARKODE_DIRKTableID (IMEX: the DIRK half)
  bool fixed = false;  // ERKStep/ARKStep with fixed step cfg.dt instead of error control
  int etable = -1;     // IMEX: the ERK half
};

std::unique_ptr<Integrator<double>> make_sundials(const SundialsSpec& spec);

// Table ids by name, so that registry.cpp needs no SUNDIALS header.
int arkode_erk_table(const std::string& id);   // "ARKODE_HEUN_EULER_2_1_2", ...
int arkode_dirk_table(const std::string& id);  // "ARKODE_SDIRK_5_3_4", "ARKODE_ARK436L2SA_DIRK_6_3_4", ...

}  // namespace wavetank
