// The SUNDIALS plumbing that holds no integrator state (sundials_support.hpp)
// and the Butcher table ids by name (sundials_adapters.hpp).
#include "integrators/sundials_support.hpp"

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>

#include <stdexcept>

namespace wavetank {

namespace sundials_detail {

IntegratorStats read_counters(SundialsKind kind, void* mem) {
  IntegratorStats s;
  long nfi = 0;
  switch (kind) {
    case SundialsKind::cvode_adams:
    case SundialsKind::cvode_bdf: {
      long lin_rhs = 0;
      CVodeGetNumSteps(mem, &s.steps);
      CVodeGetNumRhsEvals(mem, &s.rhs_evals);
      CVodeGetNumLinRhsEvals(mem, &lin_rhs);
      s.rhs_evals += lin_rhs;
      CVodeGetNumJacEvals(mem, &s.jac_evals);
      CVodeGetNumJtimesEvals(mem, &s.jv_evals);
      CVodeGetNumLinIters(mem, &s.lin_iters);
      CVodeGetNumNonlinSolvIters(mem, &s.nonlin_iters);
      CVodeGetNumErrTestFails(mem, &s.rejected);
      CVodeGetNumNonlinSolvConvFails(mem, &s.failures);
      break;
    }
    case SundialsKind::arkode_erk:
      ERKStepGetNumSteps(mem, &s.steps);
      ERKStepGetNumRhsEvals(mem, &s.rhs_evals);
      ERKStepGetNumErrTestFails(mem, &s.rejected);
      break;
    case SundialsKind::arkode_dirk:
    case SundialsKind::arkode_imex: {
      long fe = 0, lin_rhs = 0;
      ARKStepGetNumSteps(mem, &s.steps);
      ARKStepGetNumRhsEvals(mem, &fe, &nfi);
      ARKStepGetNumLinRhsEvals(mem, &lin_rhs);
      s.rhs_evals = fe + nfi + lin_rhs;
      ARKStepGetNumJacEvals(mem, &s.jac_evals);
      ARKStepGetNumJtimesEvals(mem, &s.jv_evals);
      ARKStepGetNumLinIters(mem, &s.lin_iters);
      ARKStepGetNumNonlinSolvIters(mem, &s.nonlin_iters);
      ARKStepGetNumErrTestFails(mem, &s.rejected);
      ARKStepGetNumNonlinSolvConvFails(mem, &s.failures);
      break;
    }
  }
  return s;
}

void free_memory(SundialsKind kind, void*& mem) {
  switch (kind) {
    case SundialsKind::cvode_adams:
    case SundialsKind::cvode_bdf: CVodeFree(&mem); break;
    case SundialsKind::arkode_erk: ERKStepFree(&mem); break;
    case SundialsKind::arkode_dirk:
    case SundialsKind::arkode_imex: ARKStepFree(&mem); break;
  }
  mem = nullptr;
}

Outcome to_outcome(int flag, const std::string& last_msg) {
  static_assert(CV_TOO_MUCH_WORK == ARK_TOO_MUCH_WORK && CV_ERR_FAILURE == ARK_ERR_FAILURE &&
                CV_CONV_FAILURE == ARK_CONV_FAILURE);
  const std::string msg = last_msg.empty() ? "flag " + std::to_string(flag) : last_msg;
  switch (flag) {
    case CV_TOO_MUCH_WORK: return {OutcomeStatus::step_limit, msg};
    case CV_ERR_FAILURE:
    case CV_CONV_FAILURE:
    case CV_LSETUP_FAIL:
    case CV_LSOLVE_FAIL: return {OutcomeStatus::convergence_failure, msg};
    default: return {OutcomeStatus::library_error, msg};
  }
}

}  // namespace sundials_detail

int arkode_erk_table(const std::string& id) {
  if (id == "ARKODE_HEUN_EULER_2_1_2") return ARKODE_HEUN_EULER_2_1_2;
  if (id == "ARKODE_BOGACKI_SHAMPINE_4_2_3") return ARKODE_BOGACKI_SHAMPINE_4_2_3;
  if (id == "ARKODE_ZONNEVELD_5_3_4") return ARKODE_ZONNEVELD_5_3_4;
  if (id == "ARKODE_DORMAND_PRINCE_7_4_5") return ARKODE_DORMAND_PRINCE_7_4_5;
  if (id == "ARKODE_VERNER_8_5_6") return ARKODE_VERNER_8_5_6;
  if (id == "ARKODE_FEHLBERG_13_7_8") return ARKODE_FEHLBERG_13_7_8;
  if (id == "ARKODE_ARK436L2SA_ERK_6_3_4") return ARKODE_ARK436L2SA_ERK_6_3_4;
  throw std::invalid_argument("unknown ERK table " + id);
}

int arkode_dirk_table(const std::string& id) {
  if (id == "ARKODE_SDIRK_5_3_4") return ARKODE_SDIRK_5_3_4;
  if (id == "ARKODE_SDIRK_2_1_2") return ARKODE_SDIRK_2_1_2;
  if (id == "ARKODE_ARK436L2SA_DIRK_6_3_4") return ARKODE_ARK436L2SA_DIRK_6_3_4;
  throw std::invalid_argument("unknown DIRK table " + id);
}

}  // namespace wavetank
