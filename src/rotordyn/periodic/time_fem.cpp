// Finite elements in time (docs/theory/time-finite-element.md; seed 002 §II.3, lines 144–148).
#include "rotordyn/periodic/time_fem.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "rotordyn/core/error.hpp"

namespace rotordyn::periodic {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * kPi;

double inf_norm(const Eigen::VectorXd& v) {
  return v.size() ? v.cwiseAbs().maxCoeff() : 0.0;
}

// Legendre polynomial P_k(s) and its derivative by the three-term recurrence
// (Abramowitz & Stegun 22.7.10, 22.8.5).
void legendre(int k, double s, double& P, double& dP) {
  double p0 = 1.0, p1 = s;
  if (k == 0) {
    P = 1.0;
    dP = 0.0;
    return;
  }
  for (int j = 2; j <= k; ++j) {
    const double p2 = ((2.0 * j - 1.0) * s * p1 - (j - 1.0) * p0) / j;
    p0 = p1;
    p1 = p2;
  }
  P = p1;
  dP = std::abs(s) < 1.0 ? k * (p0 - s * p1) / (1.0 - s * s)
                         : 0.5 * k * (k + 1.0) * (s > 0 ? 1.0 : (k % 2 ? 1.0 : -1.0));
}

// Gauss–Legendre nodes and weights on [−1, 1] (A & S 25.4.29), Newton on P_Q.
void gauss_legendre(int Q, std::vector<double>& s, std::vector<double>& w) {
  s.resize(static_cast<std::size_t>(Q));
  w.resize(static_cast<std::size_t>(Q));
  for (int i = 0; i < Q; ++i) {
    double x = -std::cos(kPi * (i + 0.75) / (Q + 0.5)), P = 0, dP = 0;
    for (int it = 0; it < 100; ++it) {
      legendre(Q, x, P, dP);
      const double dx = P / dP;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    legendre(Q, x, P, dP);
    s[static_cast<std::size_t>(i)] = x;
    w[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - x * x) * dP * dP);
  }
}

// Gauss–Lobatto nodes on [−1, 1]: ±1 and the roots of P'_p (A & S 25.4.32). Newton on P'_p with
// P''_p = (2 s P'_p − p(p+1) P_p) / (1 − s²) (Legendre's equation).
std::vector<double> gauss_lobatto(int p) {
  std::vector<double> s(static_cast<std::size_t>(p + 1));
  s.front() = -1.0;
  s.back() = 1.0;
  for (int k = 1; k < p; ++k) {
    double x = -std::cos(kPi * k / p), P = 0, dP = 0;
    for (int it = 0; it < 100; ++it) {
      legendre(p, x, P, dP);
      const double d2P = (2.0 * x * dP - p * (p + 1.0) * P) / (1.0 - x * x);
      const double dx = dP / d2P;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    s[static_cast<std::size_t>(k)] = x;
  }
  return s;
}

// Lagrange basis through `nodes` and its derivative at s.
void lagrange(const std::vector<double>& nodes, double s, Eigen::VectorXd& L, Eigen::VectorXd& dL) {
  const int N = static_cast<int>(nodes.size());
  L.resize(N);
  dL.resize(N);
  for (int k = 0; k < N; ++k) {
    const double sk = nodes[static_cast<std::size_t>(k)];
    double value = 1.0, deriv = 0.0;
    for (int m = 0; m < N; ++m) {
      if (m == k) continue;
      const double sm = nodes[static_cast<std::size_t>(m)];
      const double a = (s - sm) / (sk - sm);
      deriv = deriv * a + value / (sk - sm);
      value *= a;
    }
    L(k) = value;
    dL(k) = deriv;
  }
}

// Counts f calls.
struct Evaluator {
  const PeriodicSystem& system;
  long calls = 0;
  void f(double psi, const Eigen::VectorXd& x, Eigen::VectorXd& out) {
    ++calls;
    system.derivative(psi, x, out);
  }
};

}  // namespace

Eigen::VectorXd TimeFiniteElementSolution::value(double psi) const {
  const int N = static_cast<int>(node_psi_rad.size());
  if (N == 0 || elements < 1 || order < 1)
    throw InputError({}, "a solved time finite-element solution");
  const double h = kTwoPi / elements;
  double t = std::fmod(psi, kTwoPi);
  if (t < 0) t += kTwoPi;
  const int e = std::min(elements - 1, static_cast<int>(t / h));
  const double psi_e = e * h;
  std::vector<double> ref(static_cast<std::size_t>(order + 1));
  for (int k = 0; k < order; ++k)
    ref[static_cast<std::size_t>(k)] =
        2.0 * (node_psi_rad[static_cast<std::size_t>(e * order + k)] - psi_e) / h - 1.0;
  ref.back() = 1.0;
  Eigen::VectorXd L, dL;
  lagrange(ref, 2.0 * (t - psi_e) / h - 1.0, L, dL);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(nodal_states.rows());
  for (int k = 0; k <= order; ++k) x += L(k) * nodal_states.col((e * order + k) % N);
  return x;
}

TimeFiniteElementSolution solve_time_finite_element(const PeriodicSystem& system,
                                                    const TimeFiniteElementOptions& options,
                                                    const FourierSeries& initial) {
  const int n = system.state_dimension();
  const int Nt = options.elements, p = options.order;
  if (n <= 0) throw InputError({}, "a periodic system with at least one state");
  if (Nt < 1) throw InputError({}, "at least one time element");
  if (p < 1) throw InputError({}, "time elements of order p >= 1");
  const int Q = options.quadrature_points > 0 ? options.quadrature_points : p + 1;
  if (Q < p) throw InputError({}, "at least p Gauss points per time element");
  if (options.max_iterations < 0) throw InputError({}, "max_iterations >= 0");
  if (!(options.fd_step > 0.0)) throw InputError({}, "a positive forward-difference step");
  if (options.harmonics < 0) throw InputError({}, "a non-negative number of harmonics");
  if (initial.coefficients.size() > 0 && initial.rows() != n)
    throw InputError({}, "an initial Fourier series with one row per state");
  const int N = Nt * p;  // distinct nodes; node Nt·p is node 0 (periodicity, seed 002 l. 146)
  const int size = N * n;
  const double h = kTwoPi / Nt;

  // Reference element: Lobatto nodes, Gauss points, basis values, Legendre test functions.
  const std::vector<double> lob = gauss_lobatto(p);
  std::vector<double> gs, gw;
  gauss_legendre(Q, gs, gw);
  Eigen::MatrixXd Lq(Q, p + 1), dLq(Q, p + 1), Pq(Q, p);
  for (int q = 0; q < Q; ++q) {
    Eigen::VectorXd L, dL;
    lagrange(lob, gs[static_cast<std::size_t>(q)], L, dL);
    Lq.row(q) = L.transpose();
    dLq.row(q) = dL.transpose() * (2.0 / h);  // d/dψ
    for (int i = 0; i < p; ++i) {
      double P = 0, dP = 0;
      legendre(i, gs[static_cast<std::size_t>(q)], P, dP);
      // Moment weight: (2i+1)/2 · w_q · P_i(ξ_q) makes residual i the i-th Legendre
      // coefficient of x' − f on the element.
      Pq(q, i) = 0.5 * (2.0 * i + 1.0) * gw[static_cast<std::size_t>(q)] * P;
    }
  }
  auto node = [&](int e, int k) { return (e * p + k) % N; };

  TimeFiniteElementSolution out;
  out.elements = Nt;
  out.order = p;
  out.node_psi_rad.resize(static_cast<std::size_t>(N));
  for (int e = 0; e < Nt; ++e)
    for (int k = 0; k < p; ++k)
      out.node_psi_rad[static_cast<std::size_t>(e * p + k)] =
          e * h + 0.5 * (lob[static_cast<std::size_t>(k)] + 1.0) * h;

  Eigen::VectorXd X = Eigen::VectorXd::Zero(size);  // X(g·n + s) = x_s at node g
  if (initial.coefficients.size() > 0)
    for (int g = 0; g < N; ++g)
      X.segment(g * n, n) = initial.value(out.node_psi_rad[static_cast<std::size_t>(g)]);

  Evaluator ev{system};
  Eigen::VectorXd xq(n), fq(n), xp(n), fp(n);
  Eigen::MatrixXd A(n, n);
  Eigen::VectorXd R(size);
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<std::size_t>(Nt) * p * n * (p + 1) * n);
  Eigen::SparseMatrix<double> J(size, size);
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  bool analysed = false, converged = false;
  double rnorm = 0.0;
  int it = 0;
  std::vector<Eigen::MatrixXd> Aq(static_cast<std::size_t>(Q));

  // Residual (and, if `with_jacobian`, the sparse Jacobian) at X.
  auto assemble = [&](bool with_jacobian) {
    R.setZero();
    triplets.clear();
    for (int e = 0; e < Nt; ++e) {
      for (int q = 0; q < Q; ++q) {
        const double psi = e * h + 0.5 * (gs[static_cast<std::size_t>(q)] + 1.0) * h;
        xq.setZero();
        Eigen::VectorXd dxq = Eigen::VectorXd::Zero(n);
        for (int k = 0; k <= p; ++k) {
          xq += Lq(q, k) * X.segment(node(e, k) * n, n);
          dxq += dLq(q, k) * X.segment(node(e, k) * n, n);
        }
        ev.f(psi, xq, fq);
        const Eigen::VectorXd res = dxq - fq;
        for (int i = 0; i < p; ++i) R.segment((e * p + i) * n, n) += Pq(q, i) * res;
        if (!with_jacobian) continue;
        Eigen::MatrixXd& Am = Aq[static_cast<std::size_t>(q)];
        Am.resize(n, n);
        if (!system.jacobian(psi, xq, Am)) {
          for (int t = 0; t < n; ++t) {
            xp = xq;
            const double d = options.fd_step * std::max(1.0, std::abs(xq(t)));
            xp(t) += d;
            ev.f(psi, xp, fp);
            Am.col(t) = (fp - fq) / d;
          }
        }
      }
      if (!with_jacobian) continue;
      // ∂r_{e,i}/∂X_{node(e,k)} = Σ_q Pq(q,i) [dLq(q,k) I − A_q Lq(q,k)].
      for (int i = 0; i < p; ++i)
        for (int k = 0; k <= p; ++k) {
          Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, n);
          for (int q = 0; q < Q; ++q) {
            B.diagonal().array() += Pq(q, i) * dLq(q, k);
            B.noalias() -= (Pq(q, i) * Lq(q, k)) * Aq[static_cast<std::size_t>(q)];
          }
          const int row = (e * p + i) * n, col = node(e, k) * n;
          for (int s = 0; s < n; ++s)
            for (int t = 0; t < n; ++t) triplets.emplace_back(row + s, col + t, B(s, t));
        }
    }
    if (with_jacobian) J.setFromTriplets(triplets.begin(), triplets.end());  // sums duplicates
  };

  assemble(false);
  rnorm = inf_norm(R);
  out.residual_history.push_back(rnorm);
  for (; std::isfinite(rnorm); ++it) {
    if (rnorm <= options.tolerance) {
      converged = true;
      break;
    }
    if (it >= options.max_iterations) break;
    assemble(true);  // Jacobian and residual at X
    if (!analysed) {
      lu.analyzePattern(J);
      analysed = true;
    }
    lu.factorize(J);
    if (lu.info() != Eigen::Success) break;
    const Eigen::VectorXd step = lu.solve(R);
    if (!step.allFinite()) break;
    X -= step;
    assemble(false);
    rnorm = inf_norm(R);
    out.residual_history.push_back(rnorm);
  }

  out.nodal_states = Eigen::Map<const Eigen::MatrixXd>(X.data(), n, N);
  const int M = options.samples > 0 ? options.samples : 4 * N;
  const int H = std::min(options.harmonics, (M - 1) / 2);
  PeriodicSolution& sol = out.solution;
  sol.converged = converged;
  sol.iterations = it;
  sol.residual_norm = rnorm;
  sol.states.resize(n, M);
  sol.derivatives.resize(n, M);
  sol.psi_rad.resize(static_cast<std::size_t>(M));
  for (int j = 0; j < M; ++j) {
    const double psi = kTwoPi * j / M;
    sol.psi_rad[static_cast<std::size_t>(j)] = psi;
    sol.states.col(j) = out.value(psi);
    xq = sol.states.col(j);
    system.derivative(psi, xq, fq);
    sol.derivatives.col(j) = fq;
  }
  // Fourier coefficients of the element interpolant by Gauss quadrature on each element
  // (exact for the polynomial times a trigonometric factor up to the quadrature's degree).
  std::vector<double> fs, fw;
  gauss_legendre(p + 8 + H, fs, fw);
  sol.series.coefficients = Eigen::MatrixXd::Zero(n, 2 * H + 1);
  for (int e = 0; e < Nt; ++e)
    for (std::size_t q = 0; q < fs.size(); ++q) {
      const double psi = e * h + 0.5 * (fs[q] + 1.0) * h;
      const Eigen::VectorXd x = out.value(psi);
      const double w = 0.5 * h * fw[q];
      sol.series.coefficients.col(0) += x * (w / kTwoPi);
      for (int m = 1; m <= H; ++m) {
        sol.series.coefficients.col(2 * m - 1) += x * (w * std::cos(m * psi) / kPi);
        sol.series.coefficients.col(2 * m) += x * (w * std::sin(m * psi) / kPi);
      }
    }
  out.function_evaluations = ev.calls;
  return out;
}

}  // namespace rotordyn::periodic
