// SUNDIALS adapters: CVODE and ARKODE share one wrapper class, its callbacks
// and its linear-solver set-up, so that each flag, counter and restart is
// handled in one place; what holds no integrator state (the RAII owners, the
// per-family counter and free calls, flags to outcomes, the CSR copy, the
// table names) is in sundials_support.cpp. The state is the caller's buffer wrapped by
// N_VMake_Serial (no copy); y' = F(t, y) is the model's rhs and its Jacobian
// (for a second-order model [[0, I], [d a/d x, -C]], C = diag(gamma / m) on
// free dofs) goes to SPGMR as the model's exact product rhs_jac_vec and to the
// dense solver assembled from its triplets (small grids only: 8 N^2 bytes), or
// to KLU as the same triplets in CSR (any grid: the sparse direct solver).
// The fixed-step ERK variants are driver-stepped: one ARK_ONE_STEP call per
// step of the size the driver gives. Every SUNDIALS object has one RAII
// owner; every return flag goes through check(); library messages are
// captured by an error handler. The IMEX variant hands ARKStep the split of
// integrators/imex_split.hpp and KLU the CSR Jacobian of its implicit part.
#include "integrators/sundials_adapters.hpp"

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunlinsol/sunlinsol_spgmr.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "integrators/imex_split.hpp"
#include "integrators/sundials_schur.hpp"
#include "integrators/sundials_support.hpp"

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wavetank {

namespace {

using namespace sundials_detail;

class SundialsIntegrator final : public Integrator<double> {
 public:
  explicit SundialsIntegrator(SundialsSpec spec) : spec_(std::move(spec)) {}
  ~SundialsIntegrator() override { free_mem(); }
  std::string name() const override { return spec_.name; }
  bool adaptive() const override { return !spec_.fixed; }

  void init(const Model<double>& model, double* y, double t0, const IntegratorConfig& cfg) override {
    free_mem();
    model_ = &model;
    y_ = y;
    t_ = t0;
    cfg_ = cfg;
    n_ = model.state_size();
    stats_ = {};
    base_ = {};
    setup_error_.clear();
    h_fixed_ = cfg.dt;
    SUNContext c = nullptr;
    if (SUNContext_Create(nullptr, &c) != 0) throw std::runtime_error("SUNContext_Create failed");
    ctx_.reset(c);
    yv_.reset(N_VMake_Serial(static_cast<sunindextype>(n_), y, ctx_.get()));
    if (spec_.linsol == SundialsLinSol::dense && n_ > kDenseMaxUnknowns) {
      setup_error_ = spec_.name + " needs a dense " + std::to_string(n_) + "^2 matrix (" +
                     std::to_string(n_ * n_ * 8 / (1 << 20)) + " MiB): small grids only (<= " +
                     std::to_string(kDenseMaxUnknowns) + " unknowns)";
      return;
    }
    if (spec_.linsol == SundialsLinSol::dense) model.rhs_jacobian_triplets(t0, y, jx_);  // sized here, not while stepping
    if (spec_.linsol == SundialsLinSol::klu && spec_.kind != SundialsKind::arkode_imex) {
      model.rhs_jacobian_triplets(t0, y, jx_);  // the full Jacobian's pattern sizes the sparse matrix
      for (std::size_t i = 0; i < n_; ++i) jx_.emplace_back(static_cast<int>(i), static_cast<int>(i), 0.0);
      jcsr_.resize(static_cast<Eigen::Index>(n_), static_cast<Eigen::Index>(n_));
      jcsr_.setFromTriplets(jx_.begin(), jx_.end());
    }
    if (spec_.kind == SundialsKind::arkode_imex || spec_.linsol == SundialsLinSol::schur) {
      if (!model.second_order()) {
        setup_error_ = spec_.name + " splits the state into (x, v): it needs a second-order model";
        return;
      }
      if (spec_.kind == SundialsKind::arkode_imex) split_.init(*model.second_order());
    }
    create();
  }

  // Fixed-step ERK: one library step per driver step.
  Outcome steps(double t, double h, long k) override {
    if (!setup_error_.empty()) return {OutcomeStatus::library_error, setup_error_};
    if (!spec_.fixed) return {OutcomeStatus::library_error, spec_.name + " is adaptive: the driver calls advance_to"};
    for (long q = 0; q < k; ++q) {
      if (h != h_fixed_) {
        h_fixed_ = h;
        set_fixed();
      }
      last_msg_.clear();
      double tret = t;
      const int flag = spec_.kind == SundialsKind::arkode_erk ? ERKStepEvolve(mem_, t + h, yv_.get(), &tret, ARK_ONE_STEP)
                                                               : ARKStepEvolve(mem_, t + h, yv_.get(), &tret, ARK_ONE_STEP);
      collect();
      if (flag < 0) return to_outcome(flag);
      t += h;
      t_ = t;
      if (Outcome o = finite_state(y_, n_, t); !o.ok()) return o;
    }
    return {};
  }

  Outcome advance_to(double t_out) override {
    if (!setup_error_.empty()) return {OutcomeStatus::library_error, setup_error_};
    const long left = cfg_.max_steps - stats_.steps;
    if (left <= 0) return step_limit_outcome(cfg_.max_steps);
    last_msg_.clear();
    double tret = t_;
    int flag = 0;
    // stop exactly at t_out: never step across an event (object, force window)
    switch (spec_.kind) {
      case SundialsKind::cvode_adams:
      case SundialsKind::cvode_bdf:
        CVodeSetMaxNumSteps(mem_, left);
        CVodeSetStopTime(mem_, t_out);
        flag = CVode(mem_, t_out, yv_.get(), &tret, CV_NORMAL);
        break;
      case SundialsKind::arkode_erk:
        ERKStepSetMaxNumSteps(mem_, left);
        ERKStepSetStopTime(mem_, t_out);
        flag = ERKStepEvolve(mem_, t_out, yv_.get(), &tret, ARK_NORMAL);
        break;
      case SundialsKind::arkode_dirk:
      case SundialsKind::arkode_imex:
        ARKStepSetMaxNumSteps(mem_, left);
        ARKStepSetStopTime(mem_, t_out);
        flag = ARKStepEvolve(mem_, t_out, yv_.get(), &tret, ARK_NORMAL);
        break;
    }
    t_ = tret;
    collect();
    if (flag < 0) return to_outcome(flag);
    if (Outcome o = finite_state(y_, n_); !o.ok()) return o;
    t_ = t_out;
    return {};
  }

  // The caller changed y at t: restart the method from it (history and
  // counters are reset by ReInit; the counters are accumulated first).
  void reset(double t) override {
    if (!mem_) return;
    t_ = t;
    collect();
    ++stats_.restarts;
    base_ = stats_;
    int flag = 0;
    switch (spec_.kind) {
      case SundialsKind::cvode_adams:
      case SundialsKind::cvode_bdf: flag = CVodeReInit(mem_, t_, yv_.get()); break;
      case SundialsKind::arkode_erk: flag = ERKStepReInit(mem_, rhs, t_, yv_.get()); break;
      case SundialsKind::arkode_dirk: flag = ARKStepReInit(mem_, nullptr, rhs, t_, yv_.get()); break;
      case SundialsKind::arkode_imex: flag = ARKStepReInit(mem_, rhs_e, rhs_i, t_, yv_.get()); break;
    }
    if (flag < 0) setup_error_ = "ReInit failed (flag " + std::to_string(flag) + "): " + last_msg_;
    if (spec_.fixed) set_fixed();
    if (spec_.kind == SundialsKind::arkode_imex) newton_tolerances();
  }
  double time() const override { return t_; }

 private:
  static int rhs(double t, N_Vector y, N_Vector ydot, void* ud) {
    auto* self = static_cast<SundialsIntegrator*>(ud);
    self->model_->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    return 0;
  }
  static int rhs_i(double, N_Vector y, N_Vector ydot, void* ud) {
    static_cast<SundialsIntegrator*>(ud)->split_.implicit_rhs(N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    return 0;
  }
  static int rhs_e(double t, N_Vector y, N_Vector ydot, void* ud) {
    static_cast<SundialsIntegrator*>(ud)->split_.explicit_rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    return 0;
  }
  // f_I's Jacobian into J (CSR; ARKODE may pass a clone without the pattern,
  // so the pattern is written every time)
  static int sparse_jac(double, N_Vector y, N_Vector, SUNMatrix J, void* ud, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<SundialsIntegrator*>(ud);
    auto& sp = self->split_;
    sp.jacobian(N_VGetArrayPointer(y), self->jval_);
    return write_csr(J, sp.row_ptr().size(), sp.nnz(), sp.row_ptr().data(), sp.col_idx().data(), self->jval_.data());
  }
  // CVODE with KLU: the model's exact Jacobian, duplicates summed into CSR by
  // Eigen (row-major), written with its pattern every call (KLU refactors
  // symbolically only when the pattern changes)
  static int full_sparse_jac(double t, N_Vector y, N_Vector, SUNMatrix J, void* ud, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<SundialsIntegrator*>(ud);
    self->model_->rhs_jacobian_triplets(t, N_VGetArrayPointer(y), self->jx_);
    // the diagonal in the pattern (a second-order model's dx'/dx block has none): CVODE forms
    // I - gamma J in place, and the pattern, hence KLU's symbolic analysis, stays the same
    for (std::size_t i = 0; i < self->n_; ++i)
      self->jx_.emplace_back(static_cast<int>(i), static_cast<int>(i), 0.0);
    auto& A = self->jcsr_;
    A.setFromTriplets(self->jx_.begin(), self->jx_.end());
    A.makeCompressed();
    return write_csr(J, static_cast<std::size_t>(A.rows()) + 1, static_cast<std::size_t>(A.nonZeros()),
                     A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr());
  }
  static int jtimes(N_Vector w, N_Vector Jw, double t, N_Vector y, N_Vector, void* ud, N_Vector) {
    auto* self = static_cast<SundialsIntegrator*>(ud);
    self->model_->rhs_jac_vec(t, N_VGetArrayPointer(y), N_VGetArrayPointer(w), N_VGetArrayPointer(Jw));
    return 0;
  }
  static int dense_jac(double t, N_Vector y, N_Vector, SUNMatrix J, void* ud, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<SundialsIntegrator*>(ud);
    SUNMatZero(J);
    self->model_->rhs_jacobian_triplets(t, N_VGetArrayPointer(y), self->jx_);  // capacity kept: no allocation
    for (const auto& e : self->jx_) SM_ELEMENT_D(J, e.row(), e.col()) += e.value();
    return 0;
  }
  static void on_error(int code, const char* module, const char* function, char* msg, void* ud) {
    auto* self = static_cast<SundialsIntegrator*>(ud);
    if (code < 0)  // warnings (code > 0) are not failures
      self->last_msg_ = std::string(module ? module : "") + "::" + (function ? function : "") + ": " + (msg ? msg : "");
  }

  void check(int flag, const char* what) {
    if (flag < 0 && setup_error_.empty())
      setup_error_ = std::string(what) + " failed (flag " + std::to_string(flag) + "): " + last_msg_;
  }

  void create() {
    const auto N = static_cast<sunindextype>(n_);
    switch (spec_.kind) {
      case SundialsKind::cvode_adams:
      case SundialsKind::cvode_bdf: {
        mem_ = CVodeCreate(spec_.kind == SundialsKind::cvode_adams ? CV_ADAMS : CV_BDF, ctx_.get());
        if (!mem_) throw std::runtime_error("CVodeCreate failed");
        CVodeSetErrHandlerFn(mem_, on_error, this);
        check(CVodeInit(mem_, rhs, t_, yv_.get()), "CVodeInit");
        check(CVodeSStolerances(mem_, cfg_.rtol, cfg_.atol), "CVodeSStolerances");
        check(CVodeSetUserData(mem_, this), "CVodeSetUserData");
        make_linsol(N);
        check(CVodeSetLinearSolver(mem_, ls_.get(), A_.get()), "CVodeSetLinearSolver");
        if (spec_.linsol == SundialsLinSol::dense) check(CVodeSetJacFn(mem_, dense_jac), "CVodeSetJacFn");
        else if (spec_.linsol == SundialsLinSol::klu) check(CVodeSetJacFn(mem_, full_sparse_jac), "CVodeSetJacFn");
        else if (spec_.linsol == SundialsLinSol::spgmr) check(CVodeSetJacTimes(mem_, nullptr, jtimes), "CVodeSetJacTimes");
        break;
      }
      case SundialsKind::arkode_erk: {
        mem_ = ERKStepCreate(rhs, t_, yv_.get(), ctx_.get());
        if (!mem_) throw std::runtime_error("ERKStepCreate failed");
        ERKStepSetErrHandlerFn(mem_, on_error, this);
        check(ERKStepSetUserData(mem_, this), "ERKStepSetUserData");
        check(ERKStepSetTableNum(mem_, static_cast<ARKODE_ERKTableID>(spec_.table)), "ERKStepSetTableNum");
        check(ERKStepSStolerances(mem_, cfg_.rtol, cfg_.atol), "ERKStepSStolerances");
        break;
      }
      case SundialsKind::arkode_dirk: {
        mem_ = ARKStepCreate(nullptr, rhs, t_, yv_.get(), ctx_.get());
        if (!mem_) throw std::runtime_error("ARKStepCreate failed");
        ARKStepSetErrHandlerFn(mem_, on_error, this);
        check(ARKStepSetUserData(mem_, this), "ARKStepSetUserData");
        check(ARKStepSetTableNum(mem_, static_cast<ARKODE_DIRKTableID>(spec_.table), ARKODE_ERK_NONE),
              "ARKStepSetTableNum");
        check(ARKStepSStolerances(mem_, cfg_.rtol, cfg_.atol), "ARKStepSStolerances");
        make_linsol(N);
        check(ARKStepSetLinearSolver(mem_, ls_.get(), A_.get()), "ARKStepSetLinearSolver");
        check(ARKStepSetJacTimes(mem_, nullptr, jtimes), "ARKStepSetJacTimes");
        break;
      }
      case SundialsKind::arkode_imex: {
        mem_ = ARKStepCreate(rhs_e, rhs_i, t_, yv_.get(), ctx_.get());
        if (!mem_) throw std::runtime_error("ARKStepCreate failed");
        ARKStepSetErrHandlerFn(mem_, on_error, this);
        check(ARKStepSetUserData(mem_, this), "ARKStepSetUserData");
        check(ARKStepSetTableNum(mem_, static_cast<ARKODE_DIRKTableID>(spec_.table),
                                 static_cast<ARKODE_ERKTableID>(spec_.etable)),
              "ARKStepSetTableNum");
        newton_tolerances();
        make_linsol(N);
        check(ARKStepSetLinearSolver(mem_, ls_.get(), A_.get()), "ARKStepSetLinearSolver");
        check(ARKStepSetJacFn(mem_, sparse_jac), "ARKStepSetJacFn");
        // Newton is stopped at 0.01 of the error test's tolerance, not the
        // default 0.1: with the default, modified Newton on a matrix kept
        // from an older step size stopped early enough that the error on the
        // linear lattice was not monotone in rtol; fixed steps allow up to 10
        // iterations (a failure there cannot shrink the step)
        check(ARKStepSetNonlinConvCoef(mem_, 0.01), "ARKStepSetNonlinConvCoef");
        if (spec_.fixed) check(ARKStepSetMaxNonlinIters(mem_, 10), "ARKStepSetMaxNonlinIters");
        break;
      }
    }
    if (spec_.fixed) set_fixed();
  }
  // The error weights ARKStep's Newton test uses. Error-controlled: the
  // scene's tolerances. Fixed step (no error control; the driver's cfg may
  // carry none): the Newton correction is made small against the state,
  // rtol 1e-9 and atol 1e-9 of its current largest component, renewed at
  // every restart (a disturbance sets the scale).
  void newton_tolerances() {
    double rtol = cfg_.rtol, atol = cfg_.atol;
    if (spec_.fixed) {
      double ymax = 0;
      for (std::size_t d = 0; d < n_; ++d) ymax = std::max(ymax, std::abs(y_[d]));
      rtol = rtol > 0 ? rtol : 1e-9;
      atol = atol > 0 ? atol : std::max(1e-9 * ymax, 1e-300);
    }
    check(ARKStepSStolerances(mem_, rtol, atol), "ARKStepSStolerances");
  }
  void set_fixed() {
    if (spec_.kind == SundialsKind::arkode_erk) check(ERKStepSetFixedStep(mem_, h_fixed_), "ERKStepSetFixedStep");
    else check(ARKStepSetFixedStep(mem_, h_fixed_), "ARKStepSetFixedStep");
  }
  void make_linsol(sunindextype N) {
    if (spec_.linsol == SundialsLinSol::schur) {  // matrix-embedded: no SUNMatrix, no Jacobian function
      schur_ = std::make_unique<SchurSolver>(*model_->second_order(), mem_);
      ls_.reset(schur_->make(ctx_.get()));
    } else if (spec_.linsol == SundialsLinSol::klu) {
      const auto nnz = spec_.kind == SundialsKind::arkode_imex ? split_.nnz() : static_cast<std::size_t>(jcsr_.nonZeros());
      A_.reset(SUNSparseMatrix(N, N, static_cast<sunindextype>(nnz), CSR_MAT, ctx_.get()));
      ls_.reset(SUNLinSol_KLU(yv_.get(), A_.get(), ctx_.get()));
      // AMD on A + A^T: the grid's fill-reducing order (KLU's COLAMD default is built for
      // unsymmetric circuit matrices and fills these far more)
      if (ls_ && spec_.kind != SundialsKind::arkode_imex) SUNLinSol_KLUSetOrdering(ls_.get(), 0);
    } else if (spec_.linsol == SundialsLinSol::dense) {
      A_.reset(SUNDenseMatrix(N, N, ctx_.get()));
      ls_.reset(SUNLinSol_Dense(yv_.get(), A_.get(), ctx_.get()));
    } else {
      ls_.reset(SUNLinSol_SPGMR(yv_.get(), SUN_PREC_NONE, 0, ctx_.get()));
    }
    if (!ls_) throw std::runtime_error("SUNDIALS linear solver creation failed");
  }

  // counters since the last (Re)Init, added to the accumulated ones
  void collect() {
    const IntegratorStats s = read_counters(spec_.kind, mem_);
    stats_.steps = base_.steps + s.steps;
    stats_.rhs_evals = base_.rhs_evals + s.rhs_evals;
    stats_.jac_evals = schur_ ? schur_->setups() : base_.jac_evals + s.jac_evals;  // Schur: its factorisations
    stats_.jv_evals = base_.jv_evals + s.jv_evals;
    stats_.lin_iters = base_.lin_iters + s.lin_iters;
    stats_.nonlin_iters = base_.nonlin_iters + s.nonlin_iters;
    stats_.rejected = base_.rejected + s.rejected;
    stats_.failures = base_.failures + s.failures;
  }

  Outcome to_outcome(int flag) const { return sundials_detail::to_outcome(flag, last_msg_); }

  void free_mem() {
    if (!mem_) return;
    free_memory(spec_.kind, mem_);
    ls_.reset();
    A_.reset();
    yv_.reset();
    ctx_.reset();
  }

  SundialsSpec spec_;
  const Model<double>* model_ = nullptr;
  double* y_ = nullptr;
  double t_ = 0;
  IntegratorConfig cfg_;
  std::size_t n_ = 0;
  double h_fixed_ = 0;                      // the fixed step ERKStep holds
  std::vector<Eigen::Triplet<double>> jx_;  // Jacobian triplets, reused
  Eigen::SparseMatrix<double, Eigen::RowMajor, sunindextype> jcsr_;  // CVODE + KLU: the Jacobian in CSR
  ImexSplit split_;                         // IMEX: the split and its CSR Jacobian
  std::vector<double> jval_;                // IMEX: the Jacobian's values, reused
  IntegratorStats base_;
  std::string last_msg_, setup_error_;
  std::unique_ptr<SchurSolver> schur_;      // outlives ls_, whose content it is
  // declaration order = reverse destruction order: the context outlives the rest
  CtxPtr ctx_;
  VecPtr yv_;
  MatPtr A_;
  LsPtr ls_;
  void* mem_ = nullptr;
};

}  // namespace

std::unique_ptr<Integrator<double>> make_sundials(const SundialsSpec& spec) {
  return std::make_unique<SundialsIntegrator>(spec);
}

}  // namespace wavetank
