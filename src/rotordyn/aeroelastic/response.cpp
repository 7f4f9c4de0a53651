// Periodic response of the elastic rotor and force-summation hub loads (docs/theory/
// aeroelastic-rotor.md; seed 002 §II.3 lines 146–148, notes 002 §1.4, §1.5, §1.8); warm starts
// and frozen Jacobians: docs/theory/time-finite-element.md "Warm starts and frozen Jacobians".
#include "rotordyn/aeroelastic/response.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "rotordyn/core/error.hpp"
#include "rotordyn/inflow/inflow.hpp"

namespace rotordyn::aeroelastic {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// One periodic solve (FEM in time or harmonic balance) of one PeriodicSystem.
struct UnitSolution {
  bool is_fem = true;
  periodic::TimeFiniteElementSolution fem;
  periodic::PeriodicSolution hb;
  const periodic::PeriodicSolution& solution() const { return is_fem ? fem.solution : hb; }
  Eigen::VectorXd value(double psi) const { return is_fem ? fem.value(psi) : hb.series.value(psi); }
};

// Trigonometric interpolant (H = N/2, 2H + 1 ≥ N coefficients, minimum norm) through the N
// nodal states of a time-FEM solution: evaluated at the same nodes it returns the nodal
// unknowns to rounding (the solution's own 8-harmonic series does not, by its truncation).
periodic::FourierSeries nodal_interpolant(const periodic::TimeFiniteElementSolution& s) {
  const int N = static_cast<int>(s.node_psi_rad.size()), H = N / 2;
  Eigen::MatrixXd B(N, 2 * H + 1);
  for (int g = 0; g < N; ++g) {
    const double psi = s.node_psi_rad[static_cast<std::size_t>(g)];
    B(g, 0) = 1.0;
    for (int m = 1; m <= H; ++m) {
      B(g, 2 * m - 1) = std::cos(m * psi);
      B(g, 2 * m) = std::sin(m * psi);
    }
  }
  periodic::FourierSeries f;
  f.coefficients = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(B)
                       .solve(Eigen::MatrixXd(s.nodal_states.transpose()))
                       .transpose();
  return f;
}

using UnitJacobians = std::vector<std::pair<double, Eigen::MatrixXd>>;  // (ψ, ∂f/∂x)

// The system with ∂f/∂x by forward differences as time_fem forms them (step fd·max(1, |x_t|)),
// stored by ψ; `frozen`: the stored matrix is returned instead (modified Newton).
class StoredJacobianSystem : public periodic::PeriodicSystem {
 public:
  StoredJacobianSystem(const periodic::PeriodicSystem& s, UnitJacobians& store, bool frozen,
                       double fd_step)
      : s_(s), store_(store), frozen_(frozen), fd_(fd_step) {}
  int state_dimension() const override { return s_.state_dimension(); }
  void derivative(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xdot) const override {
    s_.derivative(psi, x, xdot);
  }
  bool jacobian(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                Eigen::Ref<Eigen::MatrixXd> A) const override {
    auto it =
        std::find_if(store_.begin(), store_.end(), [&](const auto& e) { return e.first == psi; });
    if (frozen_ && it != store_.end()) {
      A = it->second;
      return true;
    }
    periodic::jacobian_or_differences(s_, psi, x, fd_, A);
    if (it != store_.end())
      it->second = A;
    else
      store_.emplace_back(psi, A);
    return true;
  }

 private:
  const periodic::PeriodicSystem& s_;
  UnitJacobians& store_;
  bool frozen_;
  double fd_;
};

constexpr int kFrozenIterations = 12;

UnitSolution solve_unit(const periodic::PeriodicSystem& sys, const ElasticResponseOptions& o,
                        const periodic::FourierSeries& initial, UnitJacobians& jac) {
  UnitSolution u;
  u.is_fem = o.method == ResponseMethod::kTimeFiniteElement;
  if (!u.is_fem) {
    u.hb = periodic::solve_harmonic_balance(sys, o.harmonic_balance, initial);
    return u;
  }
  // Only the nodal states are used (value(), nodal_interpolant): no output samples.
  periodic::TimeFiniteElementOptions fo = o.time_fem;
  fo.samples = 1;
  fo.harmonics = 0;
  if (!o.reuse_jacobians) {
    u.fem = periodic::solve_time_finite_element(sys, fo, initial);
    return u;
  }
  periodic::FourierSeries start = initial;
  int frozen_iterations = 0;
  if (!jac.empty()) {
    periodic::TimeFiniteElementOptions ff = fo;
    ff.max_iterations = std::min(kFrozenIterations, fo.max_iterations);
    u.fem = periodic::solve_time_finite_element(StoredJacobianSystem(sys, jac, true, fo.fd_step),
                                                ff, initial);
    if (u.fem.solution.converged) return u;
    frozen_iterations = u.fem.solution.iterations;
    const std::vector<double>& h = u.fem.residual_history;
    if (std::isfinite(h.back()) && h.back() < h.front()) start = nodal_interpolant(u.fem);
  }
  u.fem = periodic::solve_time_finite_element(StoredJacobianSystem(sys, jac, false, fo.fd_step), fo,
                                              start);
  u.fem.solution.iterations += frozen_iterations;
  return u;
}

// Which blades are solved together, and how each blade's state is read from the solutions.
struct Solved {
  std::vector<UnitSolution> units;
  bool converged = true;
  int iterations = 0;
  double residual = 0.0;
};

enum class Layout { kPhaseShift, kEach, kStacked };

Layout layout_of(const ElasticRotor& r, BladeSolve s) {
  switch (s) {
    case BladeSolve::kAuto:
      return r.identical_blades() ? Layout::kPhaseShift : Layout::kEach;
    case BladeSolve::kEachBlade:
      return Layout::kEach;
    case BladeSolve::kStacked:
      return Layout::kStacked;
  }
  return Layout::kEach;
}

// State [q; q'] of blade k at reference azimuth ψ.
Eigen::VectorXd blade_state(const ElasticRotor& r, Layout layout, const Solved& s, int k,
                            double psi) {
  const int N = r.num_blades();
  switch (layout) {
    case Layout::kPhaseShift:
      return s.units[0].value(psi + kTwoPi * k / N);
    case Layout::kEach:
      return s.units[static_cast<std::size_t>(k)].value(psi);
    case Layout::kStacked: {
      int off = 0;
      for (int b = 0; b < k; ++b) off += 2 * r.blade(b).mode_count();
      return s.units[0].value(psi).segment(off, 2 * r.blade(k).mode_count());
    }
  }
  return {};
}

periodic::FourierSeries unit_series(const UnitSolution& u) {
  return u.is_fem ? nodal_interpolant(u.fem) : u.hb.series;
}

// S(ψ + δ): a_m' = a_m cos mδ + b_m sin mδ, b_m' = b_m cos mδ − a_m sin mδ.
periodic::FourierSeries shifted(const periodic::FourierSeries& s, double delta) {
  periodic::FourierSeries out = s;
  for (int m = 1; m <= s.harmonics(); ++m) {
    const double c = std::cos(m * delta), sn = std::sin(m * delta);
    out.coefficients.col(2 * m - 1) =
        c * s.coefficients.col(2 * m - 1) + sn * s.coefficients.col(2 * m);
    out.coefficients.col(2 * m) =
        c * s.coefficients.col(2 * m) - sn * s.coefficients.col(2 * m - 1);
  }
  return out;
}

int unit_count(const ElasticRotor& r, Layout layout) {
  return layout == Layout::kEach ? r.num_blades() : 1;
}
int unit_dimension(const ElasticRotor& r, Layout layout, int i) {
  if (layout != Layout::kStacked) return 2 * r.blade(i).mode_count();
  int n = 0;
  for (int k = 0; k < r.num_blades(); ++k) n += 2 * r.blade(k).mode_count();
  return n;
}

// jacs: one store per solved unit (read and updated).
Solved solve_all(const ElasticRotor& r, Layout layout, const FlowState& flow,
                 const ElasticResponseOptions& o, const std::vector<periodic::FourierSeries>& warm,
                 std::vector<UnitJacobians>& jacs) {
  Solved s;
  auto initial = [&](std::size_t i) {
    return i < warm.size() ? warm[i] : periodic::FourierSeries{};
  };
  auto add = [&](UnitSolution&& u) {
    const periodic::PeriodicSolution& ps = u.solution();
    s.converged = s.converged && ps.converged;
    s.iterations += ps.iterations;
    s.residual = std::max(s.residual, ps.residual_norm);
    s.units.push_back(std::move(u));
  };
  if (layout == Layout::kStacked) {
    const ElasticRotorSystem sys(r, flow);
    add(solve_unit(sys, o, initial(0), jacs[0]));
  } else {
    for (int k = 0; k < unit_count(r, layout); ++k) {
      const ElasticBladeSystem sys(r, k, flow);
      const auto i = static_cast<std::size_t>(k);
      // Cold dissimilar blades: blade k starts from blade 0's solution at its own azimuth
      // (ψ + 2πk/N), the blades differing only by their damage.
      const bool from_blade0 =
          i >= warm.size() && k > 0 && s.units[0].solution().converged &&
          s.units[0].is_fem == (o.method == ResponseMethod::kTimeFiniteElement) &&
          r.blade(k).mode_count() == r.blade(0).mode_count();
      add(solve_unit(
          sys, o,
          from_blade0 ? shifted(unit_series(s.units[0]), kTwoPi * k / r.num_blades()) : initial(i),
          jacs[i]));
    }
  }
  return s;
}

// Per-unit series of a solve → per-blade states [q; q'] in the reference azimuth.
std::vector<periodic::FourierSeries> blade_states_of(
    const ElasticRotor& r, Layout layout, const std::vector<periodic::FourierSeries>& u) {
  const int N = r.num_blades();
  std::vector<periodic::FourierSeries> b(static_cast<std::size_t>(N));
  int off = 0;
  for (int k = 0; k < N; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const int rows = 2 * r.blade(k).mode_count();
    switch (layout) {
      case Layout::kPhaseShift:
        b[i] = k == 0 ? u[0] : shifted(u[0], kTwoPi * k / N);
        break;
      case Layout::kEach:
        b[i] = u[i];
        break;
      case Layout::kStacked:
        b[i].coefficients = u[0].coefficients.middleRows(off, rows);
        break;
    }
    off += rows;
  }
  return b;
}

// Per-blade states → the initial series of each solved unit.
std::vector<periodic::FourierSeries> units_of(const ElasticRotor& r, Layout layout,
                                              const std::vector<periodic::FourierSeries>& b) {
  switch (layout) {
    case Layout::kPhaseShift:
      return {b[0]};
    case Layout::kEach:
      return b;
    case Layout::kStacked: {
      int rows = 0, cols = 0;
      for (const auto& s : b)
        rows += s.rows(), cols = std::max(cols, static_cast<int>(s.coefficients.cols()));
      periodic::FourierSeries st;
      st.coefficients = Eigen::MatrixXd::Zero(rows, cols);
      int off = 0;
      for (const auto& s : b) {
        st.coefficients.block(off, 0, s.rows(), s.coefficients.cols()) = s.coefficients;
        off += s.rows();
      }
      return {st};
    }
  }
  return b;
}

// Linear extrapolation in λ_i of the periodic unknowns from the last two passes:
// S(λ) ≈ S1 + (S1 − S0)·t, t = (λ − λ1)/(λ1 − λ0) (the secant step of the inflow, applied to
// the periodic state; the solver then starts one secant step closer to its solution).
std::vector<periodic::FourierSeries> extrapolated(const std::vector<periodic::FourierSeries>& s0,
                                                  const std::vector<periodic::FourierSeries>& s1,
                                                  double t) {
  std::vector<periodic::FourierSeries> out = s1;
  if (s0.size() != s1.size()) return out;
  for (std::size_t i = 0; i < s1.size(); ++i)
    if (s0[i].coefficients.rows() == s1[i].coefficients.rows() &&
        s0[i].coefficients.cols() == s1[i].coefficients.cols())
      out[i].coefficients += t * (s1[i].coefficients - s0[i].coefficients);
  return out;
}

// s += t·d where the shapes agree (d may hold fewer harmonics).
void add_scaled(std::vector<periodic::FourierSeries>& s,
                const std::vector<periodic::FourierSeries>& d, double t) {
  for (std::size_t i = 0; i < std::min(s.size(), d.size()); ++i) {
    auto& c = s[i].coefficients;
    const auto& e = d[i].coefficients;
    if (c.rows() != e.rows()) continue;
    const Eigen::Index cols = std::min(c.cols(), e.cols());
    c.leftCols(cols) += t * e.leftCols(cols);
  }
}

// Mean rotor thrust. Identical blades solved once (phase shift): blade k at reference ψ_j is
// blade 0 at ψ_{j + kM/N} (M a multiple of N), so T = N × blade 0's azimuth mean.
double mean_thrust_N(const ElasticRotor& r, Layout layout, const Solved& s, const FlowState& flow,
                     int M) {
  double T = 0.0;
  const int blades = layout == Layout::kPhaseShift ? 1 : r.num_blades();
  for (int k = 0; k < blades; ++k) {
    const int n = r.blade(k).mode_count();
    for (int j = 0; j < M; ++j) {
      const double psi = kTwoPi * j / M;
      const Eigen::VectorXd x = blade_state(r, layout, s, k, psi);
      const Eigen::VectorXd q = x.head(n), qd = x.tail(n);
      T += blade_azimuth_loads(r, k, flow, psi + kTwoPi * k / r.num_blades(), q, qd, nullptr)
               .thrust_N;
    }
  }
  return (layout == Layout::kPhaseShift ? r.num_blades() : 1) * T / M;
}

// Harmonics n = 0..H of M samples at ψ_j = 2πj/M; c, s: cos/sin ψ_j (cos nψ_j = c[nj mod M]).
std::vector<rotor::Harmonic> harmonics_of(const std::vector<double>& v, int H,
                                          const std::vector<double>& ct,
                                          const std::vector<double>& st) {
  const int M = static_cast<int>(v.size());
  std::vector<rotor::Harmonic> out(static_cast<std::size_t>(H + 1));
  for (int n = 0; n <= H; ++n) {
    double c = 0.0, s = 0.0;
    for (int j = 0; j < M; ++j) {
      const auto idx = static_cast<std::size_t>((static_cast<long>(n) * j) % M);
      c += v[static_cast<std::size_t>(j)] * ct[idx];
      s += v[static_cast<std::size_t>(j)] * st[idx];
    }
    out[static_cast<std::size_t>(n)] =
        n == 0 ? rotor::Harmonic{0, c / M, 0.0} : rotor::Harmonic{n, 2.0 * c / M, 2.0 * s / M};
  }
  return out;
}

// Rotating (blade at azimuth ψ: x radial, y lead, z up) → hub frame (rotor/response.cpp to_hub).
rotor::HubLoads to_hub(const rotor::BladeRootLoads& b, double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  rotor::HubLoads h;
  h.Fx_N = b.Fx_N * c - b.Fy_N * s;
  h.Fy_N = b.Fx_N * s + b.Fy_N * c;
  h.Fz_N = b.Fz_N;
  h.Mx_Nm = b.Mx_Nm * c - b.My_Nm * s;
  h.My_Nm = b.Mx_Nm * s + b.My_Nm * c;
  h.Mz_Nm = b.Mz_Nm;
  return h;
}

}  // namespace

ElasticRotorResponse solve_elastic_response(const ElasticRotor& r, const rotor::OperatingPoint& op,
                                            const rotor::Controls& controls,
                                            const ElasticResponseOptions& o) {
  for (double c : {controls.theta0_rad, controls.theta1c_rad, controls.theta1s_rad})
    if (!std::isfinite(c)) throw InputError({{}, 0, 0, "controls"}, "finite control angles");
  if (o.max_inflow_iterations < 1)
    throw InputError({{}, 0, 0, "max_inflow_iterations"}, "at least one inflow iteration");
  const rotor::RotorModel& rm = r.rotor();
  const rotor::RotorSpec& sp = rm.spec();
  const int N = r.num_blades();
  int M = o.azimuth_samples > 0 ? o.azimuth_samples : 72;
  M = ((M + N - 1) / N) * N;
  const Layout layout = layout_of(r, o.blades);
  const double rhoA = op.density_kg_m3 * rm.disk_area_m2();
  const double VR = rm.tip_speed_m_s();

  const ElasticResponseWarmStart* ws = o.warm_start ? &*o.warm_start : nullptr;
  if (ws != nullptr) {
    bool ok = static_cast<int>(ws->blade_states.size()) == N && std::isfinite(ws->lambda_i) &&
              std::isfinite(ws->inflow_slope);
    for (int k = 0; ok && k < N; ++k)
      ok = ws->blade_states[static_cast<std::size_t>(k)].rows() == 2 * r.blade(k).mode_count() &&
           ws->blade_states[static_cast<std::size_t>(k)].coefficients.allFinite();
    if (!ok)
      throw InputError({{}, 0, 0, "warm_start"},
                       "a warm start from a response of a rotor with the same number of blades "
                       "and modes (one finite series of 2 x modes rows per blade)");
  }

  ElasticRotorResponse out;
  FlowState flow = make_flow_state(r, op, controls, 0.0);
  Solved solved;
  std::vector<periodic::FourierSeries> warm;  // per solved unit
  if (ws != nullptr) warm = units_of(r, layout, ws->blade_states);
  std::vector<periodic::FourierSeries> last;  // unit series of the last solve
  const int units = unit_count(r, layout);
  std::vector<UnitJacobians> jacs(static_cast<std::size_t>(units));
  if (ws != nullptr && ws->jacobian_layout == units &&
      static_cast<int>(ws->jacobians.size()) == units) {
    bool fits = true;
    for (int i = 0; i < units; ++i)
      for (const auto& e : ws->jacobians[static_cast<std::size_t>(i)])
        fits = fits && e.second.rows() == unit_dimension(r, layout, i) &&
               e.second.cols() == e.second.rows() && e.second.allFinite();
    if (fits) jacs = ws->jacobians;
  }
  auto solve_at = [&](const FlowState& f, Solved& s_out) {
    s_out = solve_all(r, layout, f, o, warm, jacs);
    out.total_solver_iterations += s_out.iterations;
    out.periodic_solves += static_cast<int>(s_out.units.size());
    last.clear();
    for (const auto& u : s_out.units) last.push_back(unit_series(u));
  };
  if (sp.inflow_model == rotor::InflowModel::kPrescribed) {
    flow = make_flow_state(r, op, controls, sp.prescribed_lambda_i);
    solve_at(flow, solved);
    out.converged = solved.converged;
    out.inflow_iterations = 1;
  } else {
    // λ_i = λ_mom(C_T(λ_i)) (seed 004 Eqs 13–14 via inflow::uniform_momentum; Drees keeps the
    // momentum mean, notes 002 §1.7 [R]): secant steps on g(λ_i) = λ_i − λ_mom(C_T(λ_i)),
    // the first one a fixed-point step (cold) or with the warm start's slope; each periodic
    // solve starts from the previous passes' state extrapolated linearly in λ_i.
    const inflow::MomentumOptions mo{sp.induced_power_factor, 1e-14, 100};
    auto g = [&](double lam_i, Solved& s_out) {
      const FlowState f = make_flow_state(r, op, controls, lam_i);
      solve_at(f, s_out);
      const double CT = mean_thrust_N(r, layout, s_out, f, M) / (rhoA * VR * VR);
      return lam_i - inflow::uniform_momentum(CT, f.mu, f.lambda_c, mo).lambda_i;
    };
    double l1 = 0.0, slope = 1.0;
    if (ws != nullptr) {
      l1 = ws->lambda_i;
      if (ws->inflow_slope > 0.0) slope = ws->inflow_slope;
    } else {
      const double a = sp.airfoils.lift_slope_per_rad(0.75, 0.0);
      const double ct_est =
          std::max(1e-5, rm.solidity() * a *
                             (controls.theta0_rad / 6.0 * (1.0 + 1.5 * flow.mu * flow.mu) +
                              flow.mu * controls.theta1s_rad / 4.0 - flow.lambda_c / 4.0) /
                             2.0);
      l1 = inflow::uniform_momentum(ct_est, flow.mu, flow.lambda_c, mo).lambda_i;
    }
    std::vector<periodic::FourierSeries> ws_slopes;  // per unit, when they fit
    if (ws != nullptr && static_cast<int>(ws->blade_state_slopes.size()) == N) {
      bool fits = true;
      for (int k = 0; k < N; ++k) {
        const auto& d = ws->blade_state_slopes[static_cast<std::size_t>(k)];
        fits = fits && d.rows() == 2 * r.blade(k).mode_count() && d.coefficients.allFinite();
      }
      if (fits) ws_slopes = units_of(r, layout, ws->blade_state_slopes);
    }
    double l0 = 0.0, g0 = 0.0, g1 = 0.0, l_solved = l1;  // λ_i of `solved`
    std::vector<periodic::FourierSeries> prev;           // unit series at l0
    bool done = false;
    int it = 0;
    while (it < o.max_inflow_iterations) {
      g1 = g(l1, solved);
      l_solved = l1;
      ++it;
      if (it >= 2 && g1 != g0 && l1 != l0) slope = (g1 - g0) / (l1 - l0);
      const double step = g1 / slope;
      if (std::abs(step) <= o.inflow_tolerance || g1 == 0.0) {
        done = true;
        break;
      }
      // Next pass: λ_i by the secant (or first) step, the periodic state extrapolated.
      const double l2 = l1 - step;
      if (it >= 2 && l1 != l0)
        warm = extrapolated(prev, last, (l2 - l1) / (l1 - l0));
      else {  // S(λ) ≈ S1 + dS/dλ (λ − λ1) with the warm start's slope (none: S1)
        warm = last;
        add_scaled(warm, ws_slopes, l2 - l1);
      }
      prev = last;
      l0 = l1, g0 = g1, l1 = l2;
    }
    out.inflow_iterations = it;
    if (done && it >= 2 && l1 != l0) {  // dS/dλ of the last two passes, for a warm start
      std::vector<periodic::FourierSeries> d = last;
      bool same = prev.size() == last.size();
      for (std::size_t i = 0; same && i < d.size(); ++i) {
        same = prev[i].coefficients.rows() == last[i].coefficients.rows() &&
               prev[i].coefficients.cols() == last[i].coefficients.cols();
        if (same) d[i].coefficients = (last[i].coefficients - prev[i].coefficients) / (l1 - l0);
      }
      if (same) out.warm_start.blade_state_slopes = blade_states_of(r, layout, d);
    } else if (ws != nullptr) {
      out.warm_start.blade_state_slopes = ws->blade_state_slopes;
    }
    out.warm_start.inflow_slope = slope;
    flow = make_flow_state(r, op, controls, l_solved);
    out.converged = done && solved.converged && std::abs(g1) <= 10.0 * o.inflow_tolerance + 1e-12;
    if (!done) out.message = "inflow iteration did not converge";
  }
  out.warm_start.lambda_i = flow.lambda_i;
  out.warm_start.blade_states = blade_states_of(r, layout, last);
  if (o.method == ResponseMethod::kTimeFiniteElement && o.reuse_jacobians) {
    out.warm_start.jacobians = std::move(jacs);
    out.warm_start.jacobian_layout = units;
  }
  if (!solved.converged) out.message = "periodic solver did not converge";
  out.solver_iterations = solved.iterations;
  out.residual_norm = solved.residual;
  out.mu = flow.mu;
  out.lambda_i = flow.lambda_i;
  out.lambda = flow.lambda_c + flow.lambda_i;
  out.drees_kx = flow.kx;
  out.drees_ky = flow.ky;

  // Loads at the M reference azimuths: root loads of every blade (inertial + aerodynamic,
  // integrated over the span), rotated to the hub frame and summed (force summation).
  out.psi_rad.resize(static_cast<std::size_t>(M));
  out.hub_history.assign(static_cast<std::size_t>(M), rotor::HubLoads{});
  out.blades.resize(static_cast<std::size_t>(N));
  const double Om = rm.omega_rad_s(), R = rm.radius_m();
  // Identical blades solved once: blade k's samples are blade 0's rotated by kM/N (blade k at
  // reference ψ_j is blade 0 at ψ_{j+kM/N}; blade_azimuth_loads depends on k only through
  // rotor.blade(k), shared).
  const bool reuse = layout == Layout::kPhaseShift;
  std::vector<double> cos_table(static_cast<std::size_t>(M)), sin_table(cos_table);
  for (int j = 0; j < M; ++j) {
    cos_table[static_cast<std::size_t>(j)] = std::cos(kTwoPi * j / M);
    sin_table[static_cast<std::size_t>(j)] = std::sin(kTwoPi * j / M);
  }
  for (int k = 0; k < N; ++k) {
    const ModalBlade& B = r.blade(k);
    const int n = B.mode_count();
    const ElasticBladeSystem sys(r, k, flow);
    const double off = kTwoPi * k / N;
    const int shift = k * (M / N);
    ElasticBladeResponse& br = out.blades[static_cast<std::size_t>(k)];
    const ElasticBladeResponse& b0 = out.blades[0];
    br.q.resize(n, M);
    br.qd.resize(n, M);
    br.qdd.resize(n, M);
    br.root.resize(static_cast<std::size_t>(M));
    const int dofs = static_cast<int>(B.modes[0].shape.size());
    const int ne = (dofs - 6) / 9;
    Eigen::VectorXd tw(n), tv(n), tp(n);
    for (int m = 0; m < n; ++m) {
      const Eigen::VectorXd& sh = B.modes[static_cast<std::size_t>(m)].shape;
      tw(m) = sh(blade::beam_node_dof(ne, blade::kDofW));
      tv(m) = sh(blade::beam_node_dof(ne, blade::kDofV));
      tp(m) = sh(blade::beam_node_dof(ne, blade::kDofPhi));
    }
    std::array<std::vector<double>, 6> comp;
    for (auto& c : comp) c.resize(static_cast<std::size_t>(M));
    br.tip_flap_m.resize(static_cast<std::size_t>(M));
    br.tip_lag_m.resize(static_cast<std::size_t>(M));
    br.tip_twist_rad.resize(static_cast<std::size_t>(M));
    Eigen::VectorXd xdot(2 * n);
    if (reuse && k > 0) {
      br.aerodynamic_power_W = b0.aerodynamic_power_W;
      br.damper_power_W = b0.damper_power_W;
      br.pitch_inertia_power_W = b0.pitch_inertia_power_W;
    }
    for (int j = 0; j < M; ++j) {
      const auto js = static_cast<std::size_t>(j);
      const double psi = kTwoPi * j / M;
      out.psi_rad[js] = psi;
      if (reuse && k > 0) {
        const int j0 = (j + shift) % M;
        br.q.col(j) = b0.q.col(j0);
        br.qd.col(j) = b0.qd.col(j0);
        br.qdd.col(j) = b0.qdd.col(j0);
        br.root[js] = b0.root[static_cast<std::size_t>(j0)];
      } else {
        const Eigen::VectorXd x = blade_state(r, layout, solved, k, psi);
        sys.derivative(psi, x, xdot);
        br.q.col(j) = x.head(n);
        br.qd.col(j) = x.tail(n);
        br.qdd.col(j) = xdot.tail(n);
        const Eigen::VectorXd q = x.head(n), qd = x.tail(n), qdd = xdot.tail(n);
        const BladeAzimuthLoads l = blade_azimuth_loads(r, k, flow, psi + off, q, qd, &qdd);
        br.root[js] = l.root;
        br.aerodynamic_power_W += l.aerodynamic_power_W / M;
        // Dissipation q̇ᵀ C q̇ with q̇ = Ω q', C = Ω·damping: Ω³ q'ᵀ damping q'.
        br.damper_power_W += Om * Om * Om * qd.dot(B.damping * qd) / M;
        if (r.spec().inertial_forcing)  // Eq. A10 on the twist, Ω³ q'ᵀ Q0/Ω²
          br.pitch_inertia_power_W +=
              Om * Om * Om * qd.dot(undeformed_inertial_forcing(B, flow.controls, psi + off)) / M;
      }
      const rotor::BladeRootLoads& root = br.root[js];
      const std::array<double, 6> a{root.Fx_N,  root.Fy_N,  root.Fz_N,
                                    root.Mx_Nm, root.My_Nm, root.Mz_Nm};
      for (std::size_t c = 0; c < 6; ++c) comp[c][js] = a[c];
      br.tip_flap_m[js] = tw.dot(br.q.col(j));
      br.tip_lag_m[js] = tv.dot(br.q.col(j));
      br.tip_twist_rad[js] = tp.dot(br.q.col(j));
      const rotor::HubLoads h = to_hub(root, psi + off);
      rotor::HubLoads& H = out.hub_history[js];
      H.Fx_N += h.Fx_N, H.Fy_N += h.Fy_N, H.Fz_N += h.Fz_N;
      H.Mx_Nm += h.Mx_Nm, H.My_Nm += h.My_Nm, H.Mz_Nm += h.Mz_Nm;
    }
    for (std::size_t c = 0; c < 6; ++c)
      br.root_harmonics[c] = harmonics_of(comp[c], M / 2 - 1, cos_table, sin_table);
    const double arm = R - B.root_radius_m;
    for (int j = 0; j < M; ++j) {
      const double w = br.tip_flap_m[static_cast<std::size_t>(j)] / arm;
      const double own = kTwoPi * j / M + off;
      br.beta0_rad += w / M;
      br.beta1c_rad += 2.0 * w * std::cos(own) / M;
      br.beta1s_rad += 2.0 * w * std::sin(own) / M;
    }
    out.aerodynamic_power_W += br.aerodynamic_power_W;
    out.damper_power_W += br.damper_power_W;
    out.pitch_inertia_power_W += br.pitch_inertia_power_W;
  }
  out.mirrored = sp.rotation == rotor::RotationDirection::kClockwise;
  std::array<std::vector<double>, 6> hc;
  for (auto& c : hc) c.resize(static_cast<std::size_t>(M));
  for (int j = 0; j < M; ++j) {
    rotor::HubLoads& H = out.hub_history[static_cast<std::size_t>(j)];
    if (out.mirrored) {  // mirror image of the analysis frame (rotor.hpp header)
      H.Fy_N = -H.Fy_N;
      H.Mx_Nm = -H.Mx_Nm;
      H.Mz_Nm = -H.Mz_Nm;
    }
    const std::array<double, 6> a = H.as_array();
    for (std::size_t c = 0; c < 6; ++c) hc[c][static_cast<std::size_t>(j)] = a[c];
  }
  for (std::size_t c = 0; c < 6; ++c)
    out.hub_harmonics[c] = harmonics_of(hc[c], M / 2 - 1, cos_table, sin_table);
  out.hub_mean = {out.hub_harmonics[0][0].cos, out.hub_harmonics[1][0].cos,
                  out.hub_harmonics[2][0].cos, out.hub_harmonics[3][0].cos,
                  out.hub_harmonics[4][0].cos, out.hub_harmonics[5][0].cos};
  out.thrust_N = out.hub_mean.Fz_N;
  out.CT = out.thrust_N / (rhoA * VR * VR);
  // Torque Q = −Mz in the analysis frame (absorbed power positive for either direction).
  out.torque_Nm = out.mirrored ? out.hub_mean.Mz_Nm : -out.hub_mean.Mz_Nm;
  out.power_W = Om * out.torque_Nm;
  return out;
}

namespace {
std::array<double, 6> scaled(const std::array<double, 6>& l, double f, double R) {
  return {l[0] / f, l[1] / f, l[2] / f, l[3] / (f * R), l[4] / (f * R), l[5] / (f * R)};
}
}  // namespace

std::array<double, 6> nondimensional_loads(const ElasticRotor& r, const std::array<double, 6>& l) {
  const double m0 = r.reference_mass_kg_m(), Om = r.rotor().omega_rad_s(), R = r.rotor().radius_m();
  return scaled(l, m0 * Om * Om * R * R, R);  // m0Ω²R² [N], m0Ω²R³ [N m]
}

std::array<double, 6> section_nondimensional_loads(const ElasticRotor& r,
                                                   const std::array<double, 6>& l) {
  const double m0 = r.reference_mass_kg_m(), Om = r.rotor().omega_rad_s(), R = r.rotor().radius_m();
  return scaled(l, m0 * Om * Om * R, R);  // m0Ω²R [N/m], m0Ω²R² [N m/m]
}

}  // namespace rotordyn::aeroelastic
