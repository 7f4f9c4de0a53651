// Periodic shooting (seed 000C Eqs 8–13, §C.4; docs/theory/shooting.md).
#include "rotordyn/periodic/shooting.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "rotordyn/core/error.hpp"

namespace rotordyn::periodic {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double inf_norm(const Eigen::VectorXd& v) {
  return v.size() ? v.cwiseAbs().maxCoeff() : 0.0;
}

// Counts the calls of f and of the analytic Jacobian of the wrapped system.
class Counting final : public PeriodicSystem {
 public:
  explicit Counting(const PeriodicSystem& s) : s_(s) {}
  int state_dimension() const override { return s_.state_dimension(); }
  void derivative(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xd) const override {
    ++f_calls;
    s_.derivative(psi, x, xd);
  }
  bool jacobian(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                Eigen::Ref<Eigen::MatrixXd> A) const override {
    const bool ok = s_.jacobian(psi, x, A);
    if (ok) ++j_calls;
    return ok;
  }
  mutable long f_calls = 0, j_calls = 0;

 private:
  const PeriodicSystem& s_;
};

// The system with its variational equations (seed 000C Eq 8): z = [x; vec Φ],
// x' = f(x, ψ), Φ' = A(ψ, x) Φ with A = ∂f/∂x (analytic, or forward differences of f).
class Variational final : public PeriodicSystem {
 public:
  Variational(const PeriodicSystem& s, double fd_step)
      : s_(s), n_(s.state_dimension()), fd_step_(fd_step), A_(n_, n_), fx_(n_), xp_(n_), fp_(n_) {}
  int state_dimension() const override { return n_ * (n_ + 1); }
  void derivative(double psi, const Eigen::Ref<const Eigen::VectorXd>& z,
                  Eigen::Ref<Eigen::VectorXd> zd) const override {
    const auto x = z.head(n_);
    s_.derivative(psi, x, fx_);
    zd.head(n_) = fx_;
    linearise(psi, x);
    const Eigen::Map<const Eigen::MatrixXd> phi(z.data() + n_, n_, n_);
    Eigen::Map<Eigen::MatrixXd> dphi(zd.data() + n_, n_, n_);
    dphi.noalias() = A_ * phi;
  }
  // Block-diagonal approximation diag(A, A, …, A) of the augmented Jacobian (the ∂(AΦ)/∂x
  // coupling is left out); used only by CVODE's Newton iteration, not for accuracy.
  bool jacobian(double psi, const Eigen::Ref<const Eigen::VectorXd>& z,
                Eigen::Ref<Eigen::MatrixXd> J) const override {
    const auto x = z.head(n_);
    s_.derivative(psi, x, fx_);
    linearise(psi, x);
    J.setZero();
    for (int k = 0; k <= n_; ++k) J.block(k * n_, k * n_, n_, n_) = A_;
    return true;
  }

 private:
  template <class X>
  void linearise(double psi, const X& x) const {
    if (s_.jacobian(psi, x, A_)) return;
    xp_ = x;
    for (int j = 0; j < n_; ++j) {
      const double h = fd_step_ * std::max(1.0, std::abs(xp_(j)));
      xp_(j) += h;
      s_.derivative(psi, xp_, fp_);
      xp_(j) = x(j);
      A_.col(j) = (fp_ - fx_) / h;
    }
  }
  const PeriodicSystem& s_;
  int n_;
  double fd_step_;
  mutable Eigen::MatrixXd A_;
  mutable Eigen::VectorXd fx_, xp_, fp_;
};

// One revolution ψ = 0 → 2π by the selected integrator: (dim × (M + 1)) states at ψ_j = 2πj/M.
struct Revolver {
  const ShootingOptions& opt;
  int samples() const {
    return opt.integrator == ShootingIntegrator::kRk4 ? opt.steps_per_period : opt.adaptive.samples;
  }
  Eigen::MatrixXd run(const PeriodicSystem& sys, const Eigen::VectorXd& x0) const {
    const int M = samples();
    if (opt.integrator == ShootingIntegrator::kRk4)
      return integrate_rk4(sys, x0, 0.0, kTwoPi / M, M);
    return integrate_adaptive(sys, opt.adaptive, x0, 0.0, kTwoPi, M);
  }
};

void check_options(const ShootingOptions& o) {
  if (o.integrator == ShootingIntegrator::kRk4 && o.steps_per_period < 1)
    throw InputError({}, "shooting with RK4 needs at least one step per period");
  if (o.integrator == ShootingIntegrator::kAdaptive && o.adaptive.samples < 1)
    throw InputError({}, "shooting with the adaptive integrator needs adaptive.samples >= 1");
  if (o.max_iterations < 0) throw InputError({}, "shooting needs max_iterations >= 0");
  if (!(o.fd_step > 0.0)) throw InputError({}, "a positive forward-difference step");
  if (o.harmonics < 0) throw InputError({}, "a non-negative number of harmonics");
  if (o.max_step_halvings < 0) throw InputError({}, "max_step_halvings >= 0");
}

// States, derivatives and series of the first M samples of a revolution (n × (M + 1)).
PeriodicSolution package(const PeriodicSystem& system, const Eigen::MatrixXd& rev, int harmonics) {
  const int n = static_cast<int>(rev.rows());
  const int M = static_cast<int>(rev.cols()) - 1;
  PeriodicSolution sol;
  sol.states = rev.leftCols(M);
  sol.derivatives.resize(n, M);
  sol.psi_rad.resize(static_cast<std::size_t>(M));
  Eigen::VectorXd f(n);
  for (int j = 0; j < M; ++j) {
    const double psi = kTwoPi * j / M;
    sol.psi_rad[static_cast<std::size_t>(j)] = psi;
    system.derivative(psi, sol.states.col(j), f);
    sol.derivatives.col(j) = f;
  }
  sol.series = fourier_from_samples(sol.states, std::min(harmonics, (M - 1) / 2));
  return sol;
}

// Φ(2π) from one variational revolution (last column of the augmented states).
Eigen::MatrixXd monodromy_of(const Eigen::MatrixXd& z, int n) {
  return Eigen::Map<const Eigen::MatrixXd>(z.col(z.cols() - 1).data() + n, n, n);
}

Eigen::VectorXd augmented_start(const Eigen::VectorXd& x0) {
  const int n = static_cast<int>(x0.size());
  Eigen::VectorXd z(n * (n + 1));
  z.head(n) = x0;
  Eigen::Map<Eigen::MatrixXd>(z.data() + n, n, n).setIdentity();
  return z;
}

}  // namespace

ShootingResult solve_periodic_shooting(const PeriodicSystem& system, const ShootingOptions& options,
                                       const Eigen::VectorXd& initial_state) {
  check_options(options);
  const int n = system.state_dimension();
  if (n <= 0) throw InputError({}, "a periodic system with at least one state");
  if (initial_state.size() != n) throw InputError({}, "an initial state with one entry per state");
  const Counting counted(system);
  const Variational variational(counted, options.fd_step);
  const Revolver revolver{options};
  const int M = revolver.samples();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);

  ShootingResult out;
  Eigen::VectorXd x0 = initial_state;
  Eigen::MatrixXd rev, phi;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  bool have_lu = false, converged = false;
  int it = 0;
  double rnorm = 0.0;
  for (;; ++it) {
    const bool need_phi = !(options.modified_newton && have_lu);
    const bool variational_now = need_phi && options.monodromy == MonodromyMethod::kVariational;
    if (variational_now) {
      const Eigen::MatrixXd z = revolver.run(variational, augmented_start(x0));
      rev = z.topRows(n);
      phi = monodromy_of(z, n);
      out.revolution_equivalents += n + 1;
    } else {
      rev = revolver.run(counted, x0);
      out.revolution_equivalents += 1;
    }
    ++out.revolutions;
    // Periodicity residual r = x(2π; x0) − x0 (seed 000C Eq 5b) and the stated criterion.
    const Eigen::VectorXd r = rev.col(M) - x0;
    rnorm = inf_norm(r);
    out.residual_history.push_back(rnorm);
    if (!std::isfinite(rnorm)) break;
    if (rnorm <= options.tolerance * std::max(1.0, inf_norm(x0))) {
      converged = true;
      break;
    }
    if (it >= options.max_iterations) break;
    if (need_phi && options.monodromy == MonodromyMethod::kFiniteDifference) {
      // Columns Φ e_j ≈ (x(2π; x0 + ε_j e_j) − x(2π; x0)) / ε_j (seed 000C Eqs 9–10).
      phi.resize(n, n);
      for (int j = 0; j < n; ++j) {
        Eigen::VectorXd xp = x0;
        const double h = options.fd_step * std::max(1.0, std::abs(x0(j)));
        xp(j) += h;
        phi.col(j) = (revolver.run(counted, xp).col(M) - rev.col(M)) / h;
      }
      out.revolutions += n;
      out.revolution_equivalents += n;
    }
    if (need_phi) {
      lu.compute(phi - I);
      have_lu = true;
    }
    // Newton on the initial conditions: (Φ − I) Δx0 = −r (seed 000C Eq 13).
    const Eigen::VectorXd next = x0 - lu.solve(r);
    if (!next.allFinite()) break;  // keep the last iterate whose revolution is returned
    x0 = next;
  }
  out.solution = package(system, rev, options.harmonics);
  out.solution.converged = converged;
  out.solution.iterations = it;
  out.solution.residual_norm = rnorm;
  out.initial_state = x0;
  out.monodromy = phi;
  out.function_evaluations = counted.f_calls;
  out.jacobian_evaluations = counted.j_calls;
  return out;
}

ShootingResult solve_linear_periodic_shooting(const PeriodicSystem& system,
                                              const ShootingOptions& options) {
  check_options(options);
  const int n = system.state_dimension();
  if (n <= 0) throw InputError({}, "a periodic system with at least one state");
  const Counting counted(system);
  const Revolver revolver{options};
  const int M = revolver.samples();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  ShootingResult out;
  Eigen::VectorXd xf_end;
  Eigen::MatrixXd phi(n, n);
  if (options.monodromy == MonodromyMethod::kVariational) {
    // x_f (zero initial state) and Φ in one augmented revolution (seed 000C Eqs 2–3, 11).
    const Variational variational(counted, options.fd_step);
    const Eigen::MatrixXd z = revolver.run(variational, augmented_start(zero));
    xf_end = z.col(M).head(n);
    phi = monodromy_of(z, n);
    out.revolutions = 1;
    out.revolution_equivalents = n + 1;
  } else {
    xf_end = revolver.run(counted, zero).col(M);
    // By linearity x(2π; e_j) − x_f(2π) = Φ e_j exactly (seed 000C Eq 11), so unit columns.
    for (int j = 0; j < n; ++j)
      phi.col(j) = revolver.run(counted, Eigen::VectorXd::Unit(n, j)).col(M) - xf_end;
    out.revolutions = n + 1;
    out.revolution_equivalents = n + 1;
  }
  out.residual_history.push_back(inf_norm(xf_end));
  // x0 = (I − Φ)⁻¹ x_f(2π) (seed 000C Eq 12).
  const Eigen::VectorXd x0 = (Eigen::MatrixXd::Identity(n, n) - phi).partialPivLu().solve(xf_end);
  const Eigen::MatrixXd rev = revolver.run(counted, x0);
  ++out.revolutions;
  out.revolution_equivalents += 1;
  const double rnorm = inf_norm(Eigen::VectorXd(rev.col(M) - x0));
  out.residual_history.push_back(rnorm);
  out.solution = package(system, rev, options.harmonics);
  out.solution.converged =
      std::isfinite(rnorm) && rnorm <= options.tolerance * std::max(1.0, inf_norm(x0));
  out.solution.iterations = 1;
  out.solution.residual_norm = rnorm;
  out.initial_state = x0;
  out.monodromy = phi;
  out.function_evaluations = counted.f_calls;
  out.jacobian_evaluations = counted.j_calls;
  return out;
}

namespace {

// A ConstrainedPeriodicSystem at fixed parameters p, seen as a PeriodicSystem (f only).
class AtParameters final : public PeriodicSystem {
 public:
  AtParameters(const ConstrainedPeriodicSystem& s, const Eigen::VectorXd& p)
      : s_(s), p_(p), y_(s.output_dimension()) {}
  int state_dimension() const override { return s_.state_dimension(); }
  void derivative(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xd) const override {
    ++f_calls;
    s_.evaluate(psi, x, p_, xd, y_);
  }
  mutable long f_calls = 0;

 private:
  const ConstrainedPeriodicSystem& s_;
  Eigen::VectorXd p_;
  mutable Eigen::VectorXd y_;
};

struct ParallelEvaluation {
  Eigen::MatrixXd rev;       // n × (M + 1)
  Eigen::MatrixXd outputs;   // q × (M + 1)
  Eigen::VectorXd ybar;      // q
  Eigen::VectorXd residual;  // n + m: [x(2π) − x0; c(p, ȳ)]
};

ParallelEvaluation evaluate_parallel(const ConstrainedPeriodicSystem& sys, const Revolver& revolver,
                                     const Eigen::VectorXd& x0, const Eigen::VectorXd& p,
                                     long& f_calls) {
  const int n = sys.state_dimension(), m = sys.parameter_dimension(), q = sys.output_dimension();
  const AtParameters at(sys, p);
  ParallelEvaluation e;
  e.rev = revolver.run(at, x0);
  const int M = static_cast<int>(e.rev.cols()) - 1;
  e.outputs.resize(q, M + 1);
  Eigen::VectorXd xd(n), y(q);
  for (int j = 0; j <= M; ++j) {
    sys.evaluate(kTwoPi * j / M, e.rev.col(j), p, xd, y);
    e.outputs.col(j) = y;
  }
  f_calls += at.f_calls + M + 1;
  // Composite trapezoidal mean over [0, 2π] (equals the periodic trapezoidal mean of solvers.hpp
  // once x(2π) = x(0)).
  e.ybar = q > 0
               ? Eigen::VectorXd(
                     (e.outputs.rowwise().sum() - 0.5 * (e.outputs.col(0) + e.outputs.col(M))) / M)
               : Eigen::VectorXd();
  e.residual.resize(n + m);
  e.residual.head(n) = e.rev.col(M) - x0;
  if (m > 0) {
    Eigen::VectorXd c(m);
    sys.constraints(p, e.ybar, c);
    e.residual.tail(m) = c;
  }
  return e;
}

}  // namespace

ParallelShootingResult solve_parallel_shooting(const ConstrainedPeriodicSystem& system,
                                               const ShootingOptions& options,
                                               const Eigen::VectorXd& initial_state,
                                               const Eigen::VectorXd& initial_parameters) {
  check_options(options);
  const int n = system.state_dimension(), m = system.parameter_dimension();
  if (n <= 0) throw InputError({}, "a periodic system with at least one state");
  if (initial_state.size() != n) throw InputError({}, "an initial state with one entry per state");
  if (initial_parameters.size() != m)
    throw InputError({}, "initial parameters with one entry per parameter");
  const Revolver revolver{options};
  ParallelShootingResult out;
  Eigen::VectorXd u(n + m);
  u << initial_state, initial_parameters;
  long f_calls = 0;
  ParallelEvaluation e;
  bool converged = false;
  int it = 0;
  auto norm_of = [&](const ParallelEvaluation& ev) {
    return inf_norm(ev.residual);  // max-norm of [x(2π) − x0; c]
  };
  e = evaluate_parallel(system, revolver, u.head(n), u.tail(m), f_calls);
  ++out.revolutions;
  out.residual_history.push_back(norm_of(e));
  for (;; ++it) {
    const double rx = inf_norm(Eigen::VectorXd(e.residual.head(n)));
    const double rc = m > 0 ? inf_norm(Eigen::VectorXd(e.residual.tail(m))) : 0.0;
    if (!std::isfinite(rx) || !std::isfinite(rc)) break;
    if (rx <= options.tolerance * std::max(1.0, inf_norm(Eigen::VectorXd(u.head(n)))) &&
        rc <= options.tolerance) {
      converged = true;
      break;
    }
    if (it >= options.max_iterations) break;
    // Combined partial-derivative matrix: perturb each unknown in turn, one revolution each
    // (seed 000C §C.4, parallel method). Periodicity rows are Φ − I, constraint rows ∂c/∂[x0; p]
    // through ȳ.
    Eigen::MatrixXd J(n + m, n + m);
    for (int k = 0; k < n + m; ++k) {
      Eigen::VectorXd up = u;
      const double h = options.fd_step * std::max(1.0, std::abs(u(k)));
      up(k) += h;
      J.col(k) = (evaluate_parallel(system, revolver, up.head(n), up.tail(m), f_calls).residual -
                  e.residual) /
                 h;
    }
    out.revolutions += n + m;
    const Eigen::VectorXd step = J.partialPivLu().solve(e.residual);
    // Step halving while the residual max-norm does not decrease (each trial is one revolution,
    // and the accepted trial is the next iterate's evaluation).
    bool accepted = false;
    double lambda = 1.0;
    for (int trial = 0; trial <= options.max_step_halvings; ++trial, lambda *= 0.5) {
      const Eigen::VectorXd next = u - lambda * step;
      if (!next.allFinite()) continue;
      ParallelEvaluation trial_eval =
          evaluate_parallel(system, revolver, next.head(n), next.tail(m), f_calls);
      ++out.revolutions;
      const double trial_norm = norm_of(trial_eval);
      if (!std::isfinite(trial_norm)) continue;
      if (trial_norm < norm_of(e) || trial == options.max_step_halvings) {
        u = next;
        e = std::move(trial_eval);
        accepted = true;
        break;
      }
    }
    if (!accepted) break;  // keep the last iterate whose revolution is returned
    out.residual_history.push_back(norm_of(e));
  }
  const AtParameters at(system, u.tail(m));
  const int M = static_cast<int>(e.rev.cols()) - 1;
  out.solution.periodic = package(at, e.rev, options.harmonics);
  out.solution.periodic.converged = converged;
  out.solution.periodic.iterations = it;
  out.solution.periodic.residual_norm = out.residual_history.back();
  out.solution.parameters = u.tail(m);
  out.solution.output_means = e.ybar;
  out.solution.outputs = e.outputs.leftCols(M);
  out.initial_state = u.head(n);
  out.iterations = it;
  out.function_evaluations = f_calls;
  return out;
}

}  // namespace rotordyn::periodic
