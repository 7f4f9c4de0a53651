// Adaptive integration with SUNDIALS 6.4 (docs/theory/shooting.md, "Adaptive marching").
// CVODE: Hindmarsh et al., "SUNDIALS: Suite of nonlinear and differential/algebraic equation
// solvers", ACM TOMS 31 (2005); ARKODE: Reynolds et al., ARKODE user guide v5.4.
#include "rotordyn/periodic/adaptive.hpp"

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <numbers>
#include <string>
#include <type_traits>

#include "rotordyn/core/error.hpp"

namespace rotordyn::periodic {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double inf_norm(const Eigen::VectorXd& v) {
  return v.size() ? v.cwiseAbs().maxCoeff() : 0.0;
}

// RAII deleters for the SUNDIALS objects (each owns exactly one object).
struct ContextDeleter {
  void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct CvodeDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};
struct ErkDeleter {
  void operator()(void* mem) const { ERKStepFree(&mem); }
};
using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinearSolverPtr =
    std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter>;
using CvodePtr = std::unique_ptr<void, CvodeDeleter>;
using ErkPtr = std::unique_ptr<void, ErkDeleter>;

// A SUNDIALS flag name as a std::string (the *GetReturnFlagName functions return malloc'ed text).
std::string flag_name(char* name) {
  std::string s = name ? name : "unknown flag";
  std::free(name);
  return s;
}

}  // namespace

struct AdaptiveIntegrator::Impl {
  const PeriodicSystem* system;
  AdaptiveOptions options;
  int n;
  // Declaration order = reverse destruction order: the integrator memory goes first, the
  // context last.
  ContextPtr context;
  VectorPtr y;
  MatrixPtr matrix;
  LinearSolverPtr linear_solver;
  CvodePtr cvode;
  ErkPtr erk;
  double psi = 0.0;
  bool initialised = false;
  std::exception_ptr pending;  // exception thrown by the system inside a SUNDIALS callback
  std::string last_message;    // last SUNDIALS error message
  AdaptiveStatistics totals;   // counters of integrations before the last reset

  Impl(const PeriodicSystem& s, const AdaptiveOptions& o)
      : system(&s), options(o), n(s.state_dimension()) {
    if (n <= 0) throw InputError({}, "a periodic system with at least one state");
    if (!(o.relative_tolerance > 0.0) || !(o.absolute_tolerance > 0.0))
      throw InputError({}, "positive relative and absolute tolerances for the adaptive integrator");
    if (o.max_internal_steps < 1)
      throw InputError({}, "max_internal_steps >= 1 for the adaptive integrator");
    if (o.method == AdaptiveMethod::kErk && (o.erk_order < 2 || o.erk_order > 8))
      throw InputError({}, "an ARKODE explicit Runge-Kutta order between 2 and 8");
    SUNContext c = nullptr;
    if (SUNContext_Create(nullptr, &c) != 0 || c == nullptr)
      throw ConvergenceError("SUNDIALS: could not create a SUNContext");
    context.reset(c);
    y.reset(N_VNew_Serial(n, context.get()));
    if (!y) throw ConvergenceError("SUNDIALS: could not allocate a serial N_Vector");
    N_VConst(0.0, y.get());
  }

  Eigen::Map<Eigen::VectorXd> y_map() { return {N_VGetArrayPointer(y.get()), n}; }

  static int rhs(realtype t, N_Vector yv, N_Vector ydot, void* data) {
    auto* self = static_cast<Impl*>(data);
    const Eigen::Map<const Eigen::VectorXd> x(N_VGetArrayPointer(yv), self->n);
    Eigen::Map<Eigen::VectorXd> f(N_VGetArrayPointer(ydot), self->n);
    try {
      self->system->derivative(t, x, f);
    } catch (...) {
      self->pending = std::current_exception();
      return -1;  // unrecoverable: the exception is rethrown after the SUNDIALS call returns
    }
    return f.allFinite() ? 0 : 1;  // recoverable: CVODE/ARKODE retry with a smaller step
  }

  static int jacobian(realtype t, N_Vector yv, N_Vector fy, SUNMatrix J, void* data, N_Vector,
                      N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(data);
    const int n = self->n;
    const Eigen::Map<const Eigen::VectorXd> x(N_VGetArrayPointer(yv), n);
    Eigen::Map<Eigen::MatrixXd> A(SUNDenseMatrix_Data(J), n, n);  // column-major, ldim = n
    try {
      if (!self->system->jacobian(t, x, A)) {
        // The system declined this time: forward differences of f (same rule as solvers.cpp).
        const Eigen::Map<const Eigen::VectorXd> f0(N_VGetArrayPointer(fy), n);
        Eigen::VectorXd xp = x, fp(n);
        for (int j = 0; j < n; ++j) {
          const double h = 1e-7 * std::max(1.0, std::abs(x(j)));
          xp(j) = x(j) + h;
          self->system->derivative(t, xp, fp);
          xp(j) = x(j);
          A.col(j) = (fp - f0) / h;
        }
      }
    } catch (...) {
      self->pending = std::current_exception();
      return -1;
    }
    return A.allFinite() ? 0 : 1;
  }

  static void error_handler(int, const char* module, const char* function, char* msg, void* data) {
    auto* self = static_cast<Impl*>(data);
    self->last_message = std::string(module ? module : "") + "::" + (function ? function : "") +
                         ": " + (msg ? msg : "");
  }

  void check(int flag, const char* what, bool cvode_flag) {
    if (flag >= 0) return;
    if (pending) {
      std::exception_ptr e = pending;
      pending = nullptr;
      std::rethrow_exception(e);
    }
    const std::string name = cvode_flag ? flag_name(CVodeGetReturnFlagName(flag))
                                        : flag_name(ERKStepGetReturnFlagName(flag));
    throw ConvergenceError(std::string("SUNDIALS ") + what +
                           " failed near psi = " + std::to_string(psi) + " rad (" + name + ")" +
                           (last_message.empty() ? "" : ": " + last_message));
  }

  void setup_cvode() {
    const int lmm = options.method == AdaptiveMethod::kBdf ? CV_BDF : CV_ADAMS;
    cvode.reset(CVodeCreate(lmm, context.get()));
    if (!cvode) throw ConvergenceError("SUNDIALS: CVodeCreate failed");
    void* mem = cvode.get();
    check(CVodeSetErrHandlerFn(mem, &Impl::error_handler, this), "CVodeSetErrHandlerFn", true);
    check(CVodeInit(mem, &Impl::rhs, psi, y.get()), "CVodeInit", true);
    check(CVodeSetUserData(mem, this), "CVodeSetUserData", true);
    check(CVodeSStolerances(mem, options.relative_tolerance, options.absolute_tolerance),
          "CVodeSStolerances", true);
    check(CVodeSetMaxNumSteps(mem, options.max_internal_steps), "CVodeSetMaxNumSteps", true);
    if (options.max_step_rad > 0.0)
      check(CVodeSetMaxStep(mem, options.max_step_rad), "CVodeSetMaxStep", true);
    matrix.reset(SUNDenseMatrix(n, n, context.get()));
    if (!matrix) throw ConvergenceError("SUNDIALS: could not allocate a dense SUNMatrix");
    linear_solver.reset(SUNLinSol_Dense(y.get(), matrix.get(), context.get()));
    if (!linear_solver) throw ConvergenceError("SUNDIALS: could not create SUNLinSol_Dense");
    check(CVodeSetLinearSolver(mem, linear_solver.get(), matrix.get()), "CVodeSetLinearSolver",
          true);
    // Analytic Jacobian when the system provides one (probed once at the initial state).
    Eigen::MatrixXd probe(n, n);
    if (system->jacobian(psi, y_map(), probe))
      check(CVodeSetJacFn(mem, &Impl::jacobian), "CVodeSetJacFn", true);
  }

  void setup_erk() {
    erk.reset(ERKStepCreate(&Impl::rhs, psi, y.get(), context.get()));
    if (!erk) throw ConvergenceError("SUNDIALS: ERKStepCreate failed");
    void* mem = erk.get();
    check(ERKStepSetErrHandlerFn(mem, &Impl::error_handler, this), "ERKStepSetErrHandlerFn", false);
    check(ERKStepSetUserData(mem, this), "ERKStepSetUserData", false);
    check(ERKStepSetOrder(mem, options.erk_order), "ERKStepSetOrder", false);
    // Highest-degree Hermite dense output (ARKODE allows 5); the default is lower.
    check(ERKStepSetInterpolantDegree(mem, 5), "ERKStepSetInterpolantDegree", false);
    check(ERKStepSStolerances(mem, options.relative_tolerance, options.absolute_tolerance),
          "ERKStepSStolerances", false);
    check(ERKStepSetMaxNumSteps(mem, options.max_internal_steps), "ERKStepSetMaxNumSteps", false);
    if (options.max_step_rad > 0.0)
      check(ERKStepSetMaxStep(mem, options.max_step_rad), "ERKStepSetMaxStep", false);
  }

  AdaptiveStatistics current() const {
    AdaptiveStatistics s;
    if (cvode) {
      void* mem = cvode.get();
      long lin_rhs = 0;
      CVodeGetNumSteps(mem, &s.steps);
      CVodeGetNumRhsEvals(mem, &s.rhs_evaluations);
      CVodeGetNumLinRhsEvals(mem, &lin_rhs);
      s.rhs_evaluations += lin_rhs;
      CVodeGetNumJacEvals(mem, &s.jacobian_evaluations);
      CVodeGetNumErrTestFails(mem, &s.error_test_failures);
      CVodeGetNumNonlinSolvConvFails(mem, &s.nonlinear_failures);
    } else if (erk) {
      void* mem = erk.get();
      ERKStepGetNumSteps(mem, &s.steps);
      ERKStepGetNumRhsEvals(mem, &s.rhs_evaluations);
      ERKStepGetNumErrTestFails(mem, &s.error_test_failures);
    }
    return s;
  }

  void reset(double psi0, const Eigen::VectorXd& x0) {
    if (x0.size() != n) throw InputError({}, "an initial state with one entry per state");
    if (!x0.allFinite()) throw InputError({}, "a finite initial state");
    pending = nullptr;
    last_message.clear();
    if (initialised) {  // keep the counters of the finished integration
      const AdaptiveStatistics c = current();
      totals.steps += c.steps;
      totals.rhs_evaluations += c.rhs_evaluations;
      totals.jacobian_evaluations += c.jacobian_evaluations;
      totals.error_test_failures += c.error_test_failures;
      totals.nonlinear_failures += c.nonlinear_failures;
    }
    psi = psi0;
    y_map() = x0;
    const bool use_cvode = options.method != AdaptiveMethod::kErk;
    if (!initialised) {
      if (use_cvode)
        setup_cvode();
      else
        setup_erk();
      initialised = true;
    } else if (use_cvode) {
      check(CVodeReInit(cvode.get(), psi, y.get()), "CVodeReInit", true);
    } else {
      check(ERKStepReInit(erk.get(), &Impl::rhs, psi, y.get()), "ERKStepReInit", false);
    }
  }

  Eigen::MatrixXd advance(double span, int intervals) {
    if (!initialised) throw InputError({}, "AdaptiveIntegrator::reset before advance");
    if (!(span > 0.0) || intervals < 1)
      throw InputError({}, "a positive span and at least one output interval");
    const double start = psi, end = psi + span;
    const bool use_cvode = cvode != nullptr;
    if (use_cvode)
      check(CVodeSetStopTime(cvode.get(), end), "CVodeSetStopTime", true);
    else
      check(ERKStepSetStopTime(erk.get(), end), "ERKStepSetStopTime", false);
    Eigen::MatrixXd out(n, intervals);
    for (int j = 1; j <= intervals; ++j) {
      const double tout = j == intervals ? end : start + span * j / intervals;
      realtype t = psi;
      const int flag = use_cvode ? CVode(cvode.get(), tout, y.get(), &t, CV_NORMAL)
                                 : ERKStepEvolve(erk.get(), tout, y.get(), &t, ARK_NORMAL);
      psi = t;
      check(flag, use_cvode ? "CVode" : "ERKStepEvolve", use_cvode);
      if (pending) check(-1, use_cvode ? "CVode" : "ERKStepEvolve", use_cvode);
      out.col(j - 1) = y_map();
      if (!out.col(j - 1).allFinite())
        throw ConvergenceError("SUNDIALS integration produced a non-finite state near psi = " +
                               std::to_string(psi) + " rad");
    }
    psi = end;
    return out;
  }
};

AdaptiveIntegrator::AdaptiveIntegrator(const PeriodicSystem& system, const AdaptiveOptions& options)
    : impl_(std::make_unique<Impl>(system, options)) {}
AdaptiveIntegrator::~AdaptiveIntegrator() = default;
AdaptiveIntegrator::AdaptiveIntegrator(AdaptiveIntegrator&&) noexcept = default;
AdaptiveIntegrator& AdaptiveIntegrator::operator=(AdaptiveIntegrator&&) noexcept = default;

void AdaptiveIntegrator::reset(double psi0_rad, const Eigen::VectorXd& x0) {
  impl_->reset(psi0_rad, x0);
}
Eigen::MatrixXd AdaptiveIntegrator::advance(double span_rad, int intervals) {
  return impl_->advance(span_rad, intervals);
}
double AdaptiveIntegrator::psi_rad() const {
  return impl_->psi;
}
Eigen::VectorXd AdaptiveIntegrator::state() const {
  return Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(impl_->y.get()), impl_->n);
}
AdaptiveStatistics AdaptiveIntegrator::statistics() const {
  AdaptiveStatistics s = impl_->current();
  const AdaptiveStatistics& t = impl_->totals;
  s.steps += t.steps;
  s.rhs_evaluations += t.rhs_evaluations;
  s.jacobian_evaluations += t.jacobian_evaluations;
  s.error_test_failures += t.error_test_failures;
  s.nonlinear_failures += t.nonlinear_failures;
  return s;
}

Eigen::MatrixXd integrate_adaptive(const PeriodicSystem& system, const AdaptiveOptions& options,
                                   const Eigen::VectorXd& x0, double psi0, double span,
                                   int intervals) {
  AdaptiveIntegrator integrator(system, options);
  integrator.reset(psi0, x0);
  Eigen::MatrixXd out(system.state_dimension(), intervals + 1);
  out.col(0) = x0;
  out.rightCols(intervals) = integrator.advance(span, intervals);
  return out;
}

PeriodicSolution march_to_periodic_adaptive(const PeriodicSystem& system,
                                            const AdaptiveOptions& options,
                                            const Eigen::VectorXd& x0,
                                            AdaptiveStatistics* statistics) {
  const int n = system.state_dimension();
  const int M = options.samples;
  if (M < 1) throw InputError({}, "adaptive marching needs at least one output sample per period");
  if (options.max_periods < 1) throw InputError({}, "adaptive marching needs max_periods >= 1");
  if (x0.size() != n) throw InputError({}, "an initial state with one entry per state");
  const int H = std::min(options.harmonics, (M - 1) / 2);
  AdaptiveIntegrator integrator(system, options);
  integrator.reset(0.0, x0);
  PeriodicSolution sol;
  Eigen::VectorXd x = x0;
  Eigen::MatrixXd rev(n, M);
  double change = 0.0;
  int k = 0;
  while (k < options.max_periods) {
    const Eigen::MatrixXd out = integrator.advance(kTwoPi, M);  // ψ = 2πk + 2πj/M, j = 1..M
    ++k;
    rev.col(0) = x;
    rev.rightCols(M - 1) = out.leftCols(M - 1);
    const Eigen::VectorXd end = out.col(M - 1);
    // Periodicity criterion of march_to_periodic (solvers.hpp, TimeMarchingOptions::tolerance).
    change = inf_norm(end - x);
    const double scale = std::max(1.0, inf_norm(x));
    x = end;
    if (change <= options.tolerance * scale) {
      sol.converged = true;
      break;
    }
  }
  sol.iterations = k;
  sol.residual_norm = change;
  sol.states = rev;
  sol.derivatives.resize(n, M);
  sol.psi_rad.resize(static_cast<std::size_t>(M));
  Eigen::VectorXd f(n);
  for (int j = 0; j < M; ++j) {
    const double psi = kTwoPi * j / M;
    sol.psi_rad[static_cast<std::size_t>(j)] = psi;
    system.derivative(psi, sol.states.col(j), f);
    sol.derivatives.col(j) = f;
  }
  sol.series = fourier_from_samples(sol.states, H);
  if (statistics) *statistics = integrator.statistics();
  return sol;
}

}  // namespace rotordyn::periodic
