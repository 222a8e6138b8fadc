// The SUNDIALS plumbing of sundials_adapters.cpp that holds no integrator
// state: the RAII owners, the per-family calls that read counters and free
// a solver's memory (CVODE, ERKStep and ARKStep each name them differently),
// the one mapping of return flags to outcomes, and the copy of a CSR matrix
// into a SUNMatrix. Not an interface: only the SUNDIALS adapter's files
// include it (it pulls in the SUNDIALS headers).
#pragma once
#include <memory>
#include <string>
#include <type_traits>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "integrators/integrator.hpp"
#include "integrators/sundials_adapters.hpp"

namespace wavetank::sundials_detail {

struct CtxDel { void operator()(SUNContext c) const { SUNContext_Free(&c); } };
struct VecDel { void operator()(N_Vector v) const { N_VDestroy(v); } };
struct LsDel { void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); } };
struct MatDel { void operator()(SUNMatrix m) const { SUNMatDestroy(m); } };
using CtxPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, CtxDel>;
using VecPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VecDel>;
using LsPtr = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LsDel>;
using MatPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatDel>;

// The solver's counters since its last (Re)Init (restarts are not its own).
IntegratorStats read_counters(SundialsKind kind, void* mem);
// Frees the solver memory of its family; mem becomes null.
void free_memory(SundialsKind kind, void*& mem);
// The one place where SUNDIALS flags become outcomes (CV_* and ARK_* share
// values); `last_msg` is the error handler's text, if any.
Outcome to_outcome(int flag, const std::string& last_msg);

// Writes a CSR matrix (n_ptr row pointers, nnz column indices and values)
// into J with its pattern, growing J first when it holds fewer entries:
// ARKODE may pass a clone without the pattern, and KLU refactors
// symbolically only when the pattern changes. -1 when J cannot grow.
template <class Ptr, class Idx, class Val>
int write_csr(SUNMatrix J, std::size_t n_ptr, std::size_t nnz, const Ptr* ptr, const Idx* idx, const Val* val) {
  if (SM_NNZ_S(J) < static_cast<sunindextype>(nnz) && SUNSparseMatrix_Reallocate(J, static_cast<sunindextype>(nnz)) != 0)
    return -1;
  for (std::size_t i = 0; i < n_ptr; ++i) SM_INDEXPTRS_S(J)[i] = ptr[i];
  for (std::size_t q = 0; q < nnz; ++q) {
    SM_INDEXVALS_S(J)[q] = idx[q];
    SM_DATA_S(J)[q] = val[q];
  }
  return 0;
}

}  // namespace wavetank::sundials_detail
