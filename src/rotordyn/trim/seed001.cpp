// Seed 001 thrust-moment trim and blade-element thrust moment (docs/theory/trim.md, "Seed 001").
#include "rotordyn/trim/seed001.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "rotordyn/core/error.hpp"
#include "rotordyn/inflow/inflow.hpp"

namespace rotordyn::trim {

namespace {
[[noreturn]] void bad(const std::string& what) {
  throw InputError(SourceLocation{"", 0, 0, "analysis.trim"}, what);
}
}  // namespace

ThrustMomentFunction Seed001Blade::function() const {
  if (elements < 1 || !(radius_m > 0.0) || !(hinge_offset_m >= 0.0) ||
      !(hinge_offset_m < radius_m) || !(chord_m > 0.0) || !(omega_rad_s > 0.0) ||
      !(airspeed_m_s >= 0.0) || !(density_kg_m3 > 0.0) || !(speed_of_sound_m_s > 0.0) || !airfoil) {
    bad("seed 001 blade: needs elements >= 1, R > 0, 0 <= e < R, chord > 0, Omega > 0, V >= 0, "
        "density and sound speed > 0 and an airfoil");
  }
  const Seed001Blade b = *this;
  return [b](double psi, double theta) {
    const double dr = (b.radius_m - b.hinge_offset_m) / b.elements;
    const double ca = std::cos(b.alpha_tpp_rad), sa = std::sin(b.alpha_tpp_rad);
    const double cb = std::cos(b.coning_rad), sb = std::sin(b.coning_rad);
    // Eq. 7: U_P normal to the blade, positive down.
    const double up = b.induced_velocity_m_s * cb + b.airspeed_m_s * sa * cb +
                      b.airspeed_m_s * ca * std::cos(psi) * sb;
    AzimuthLoads out;
    for (int n = 0; n < b.elements; ++n) {
      const double rbar = (n + 0.5) * dr;
      const double r = b.hinge_offset_m + rbar;
      const double ut = b.omega_rad_s * r + b.airspeed_m_s * ca * std::sin(psi);  // Eq. 8
      const double phi = std::atan2(up, ut);                                      // Eq. 10
      const double alpha =
          theta + b.linear_twist_rad * (r / b.radius_m - b.reference_r_over_R) - phi;  // Eq. 9
      const double u2 = up * up + ut * ut;
      const airfoil::Coefficients c =
          b.airfoil->evaluate(alpha, std::sqrt(u2) / b.speed_of_sound_m_s);
      const double dT = 0.5 * b.density_kg_m3 * b.chord_m * dr * u2 *
                        (c.cl * std::cos(phi) - c.cd * std::sin(phi));  // Eqs 11–12
      out.thrust_N += dT;
      out.moment_Nm += rbar * dT;  // Eq. 6
    }
    return out;
  };
}

Seed001StartUp seed001_start_up(double weight_N, double fuselage_lift_N, double fuselage_drag_N,
                                double rotor_drag_N) {
  const double lift = weight_N - fuselage_lift_N;
  if (!(lift > 0.0) || !std::isfinite(fuselage_drag_N + rotor_drag_N)) {
    bad(fmt::format("seed 001 start-up needs W − L_F > 0 and finite drags (got W − L_F = {})",
                    lift));
  }
  Seed001StartUp s;
  s.alpha_tpp_rad = std::atan((fuselage_drag_N + rotor_drag_N) / lift);  // Eq. 1
  s.thrust_N = lift / std::cos(s.alpha_tpp_rad);                         // Eq. 2
  return s;
}

TrimResult trim_thrust_moment_seed001(const Seed001Problem& p, double thrust_target_N,
                                      const rotor::Controls& initial, const TrimOptions& options) {
  if (!p.loads || p.num_blades < 1 || !(p.thrust_arm_m > 0.0) || p.azimuths < 4 ||
      !(p.pitch_increment_rad > 0.0) || p.outer_passes < 1 || !(thrust_target_N > 0.0)) {
    bad("seed 001 trim needs a loads function, num_blades >= 1, thrust_arm > 0, azimuths >= 4, "
        "pitch_increment > 0, outer_passes >= 1 and a positive thrust target");
  }
  const int K = p.azimuths;
  std::vector<double> psi(K), s(K), c(K), theta(K), m1(K), t1(K), dthdm(K);
  for (int k = 0; k < K; ++k) {
    psi[k] = 2.0 * std::numbers::pi * k / K;
    s[k] = std::sin(psi[k]);
    c[k] = std::cos(psi[k]);
  }
  TrimResult res;
  res.method = "seed001-thrust-moment";
  res.unknown_names = {"theta0", "theta1c", "theta1s"};
  rotor::Controls u = initial;
  double arm = p.thrust_arm_m;
  double mean_m = 0.0, ms = 0.0, mc = 0.0, mean_t = 0.0, target_m = 0.0;
  auto sweep = [&](const rotor::Controls& ctl) {
    mean_m = ms = mc = mean_t = 0.0;
    for (int k = 0; k < K; ++k) {
      theta[k] = ctl.theta0_rad + ctl.theta1c_rad * c[k] + ctl.theta1s_rad * s[k];
      const AzimuthLoads l = p.loads(psi[k], theta[k]);
      m1[k] = l.moment_Nm;
      t1[k] = l.thrust_N;
      mean_m += m1[k] / K;  // Eqs 15–17
      ms += 2.0 * m1[k] * s[k] / K;
      mc += 2.0 * m1[k] * c[k] / K;
      mean_t += t1[k] / K;
    }
    ++res.evaluations;
    return std::isfinite(mean_m + ms + mc + mean_t);
  };
  auto residual_set = [&]() {
    const double scale = std::abs(target_m);
    const double rt = (p.num_blades * mean_t - thrust_target_N) / thrust_target_N;
    res.residuals = {
        {"mean_thrust_moment", mean_m - target_m, "N m", (mean_m - target_m) / scale, false},
        {"thrust_moment_1c", mc, "N m", mc / scale, false},
        {"thrust_moment_1s", ms, "N m", ms / scale, false},
        {"thrust", p.num_blades * mean_t - thrust_target_N, "N", rt, false}};
    double norm = 0.0;
    for (auto& r : res.residuals) {
      r.converged = std::abs(r.scaled) <= options.tolerance;
      norm = std::max(norm, std::abs(r.scaled));
    }
    return norm;
  };
  rotor::Controls best = u;
  double best_norm = HUGE_VAL;
  std::vector<NamedResidual> best_residuals;
  res.message = "iteration cap reached";
  bool done = false;
  for (int pass = 0; pass < p.outer_passes && !done; ++pass) {
    target_m = thrust_target_N / p.num_blades * arm;  // seed 001 Eq. 5 numerator (T/b) r̄_T
    for (int iter = 0; iter < options.max_iterations; ++iter) {
      if (!sweep(u)) {
        res.message = "the thrust moment could not be evaluated (non-finite)";
        done = true;
        break;
      }
      const double norm = residual_set();
      res.history.push_back({res.iterations, norm, {u.theta0_rad, u.theta1c_rad, u.theta1s_rad}});
      if (norm < best_norm) {
        best_norm = norm;
        best = u;
        best_residuals = res.residuals;
      }
      const bool inner_done = std::abs(res.residuals[0].scaled) <= options.tolerance &&
                              res.residuals[1].converged && res.residuals[2].converged;
      if (inner_done) break;
      ++res.iterations;
      // Second pitch set θ + Δθ: local slope dθ/dM per azimuth (seed 001 L574–577).
      bool ok = true;
      for (int k = 0; k < K; ++k) {
        const double m2 = p.loads(psi[k], theta[k] + p.pitch_increment_rad).moment_Nm;
        const double dm = m2 - m1[k];
        if (!std::isfinite(dm) || dm == 0.0) {
          ok = false;
          break;
        }
        dthdm[k] = p.pitch_increment_rad / dm;
      }
      ++res.evaluations;
      if (!ok) {
        res.message = "the thrust moment does not change with pitch at some azimuth (stall?)";
        done = true;
        break;
      }
      // Eq. 14: ΔM_ψ = (M̄_T − M̄) − M_s sin ψ − M_c cos ψ; Eq. 18: θ² = θ¹ + (dθ/dM) ΔM;
      // Eq. 19: keep the steady and first harmonic of θ².
      rotor::Controls next;
      for (int k = 0; k < K; ++k) {
        const double dM = (target_m - mean_m) - ms * s[k] - mc * c[k];
        const double th2 = theta[k] + dthdm[k] * dM;
        next.theta0_rad += th2 / K;
        next.theta1c_rad += 2.0 * th2 * c[k] / K;
        next.theta1s_rad += 2.0 * th2 * s[k] / K;
      }
      u = next;
    }
    if (done) break;
    // Outer loop: the hinge-to-resultant-thrust distance from the computed loads.
    if (res.residuals.size() == 4 && res.residuals[3].converged &&
        std::abs(res.residuals[0].scaled) <= options.tolerance && res.residuals[1].converged &&
        res.residuals[2].converged) {
      res.message = "converged";
      done = true;
      break;
    }
    if (mean_t > 0.0) arm = mean_m / mean_t;
  }
  if (!sweep(best)) best = u;
  best_norm = residual_set();
  res.controls = best;
  res.residual_norm = best_norm;
  res.converged = best_norm <= options.tolerance;
  if (res.converged) res.message = "converged";
  return res;
}

double seed001_coning_rad(const rotor::RotorModel& model, double thrust_N) {
  const rotor::RotorSpec& r = model.spec();
  const double e = r.hinge_offset_m, omega = r.rotor_speed_rad_s;
  const blade::HingeInertia& I = model.hinge_inertia();
  // seed 001 Eq. 5 with r̄_T = 0.7R − e
  const double sin_beta0 = (thrust_N / r.num_blades) * (0.7 * r.radius_m - e) /
                           (omega * omega * (e * I.first_moment_kg_m + I.flap_inertia_kg_m2));
  return std::asin(std::clamp(sin_beta0, -0.5, 0.5));
}

Seed001Problem seed001_problem(const rotor::RotorModel& model, const rotor::OperatingPoint& op,
                               double thrust_N) {
  const rotor::RotorSpec& r = model.spec();
  if (r.airfoils.stations().size() != 1 || !r.chord_table.empty() || !r.twist_table.empty() ||
      r.taper_ratio != 1.0) {
    throw InputError(
        {"", 0, 0, "trim.method"},
        "method 'seed001-thrust-moment' models a rectangular blade with linear twist "
        "and one airfoil (seed 001); this rotor has tables, taper or several airfoils");
  }
  const double R = r.radius_m, omega = r.rotor_speed_rad_s;
  const double tip = R * omega;
  const double CT = thrust_N / (op.density_kg_m3 * std::numbers::pi * R * R * tip * tip);
  const double mu = op.airspeed_m_s * std::cos(op.alpha_shaft_rad) / tip;
  const double lambda_c = op.airspeed_m_s * std::sin(op.alpha_shaft_rad) / tip;
  Seed001Blade b;
  b.radius_m = R;
  b.hinge_offset_m = r.hinge_offset_m;
  b.chord_m = r.chord_root_m;
  b.linear_twist_rad = r.linear_twist_rad;
  b.reference_r_over_R = 0.75;  // rotordyn quotes θ0 at 0.75R (seed 001: 0.7R)
  b.airfoil = r.airfoils.stations().front().airfoil;
  b.omega_rad_s = omega;
  b.airspeed_m_s = op.airspeed_m_s;
  b.alpha_tpp_rad = op.alpha_shaft_rad;
  // seed 001 Eqs 3–4: v_i from Wheatley's equation at the target thrust
  b.induced_velocity_m_s = inflow::uniform_momentum(CT, mu, lambda_c).lambda_i * tip;
  b.coning_rad = seed001_coning_rad(model, thrust_N);
  b.density_kg_m3 = op.density_kg_m3;
  b.speed_of_sound_m_s = op.speed_of_sound_m_s;
  Seed001Problem p;
  p.loads = b.function();
  p.num_blades = r.num_blades;
  p.thrust_arm_m = 0.7 * R - r.hinge_offset_m;  // thrust at 0.7R (seed 001 L462–487)
  p.azimuths = 36;                              // 10° steps, as the seed
  return p;
}

}  // namespace rotordyn::trim
