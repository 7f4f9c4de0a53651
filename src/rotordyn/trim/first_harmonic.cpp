// Analytic first-harmonic rotor; equations in docs/theory/trim.md ("Analytic evaluator").
#include "rotordyn/trim/first_harmonic.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "rotordyn/core/error.hpp"

namespace rotordyn::trim {

namespace {

[[noreturn]] void bad(const std::string& what) {
  throw InputError(SourceLocation{"", 0, 0, "rotor"}, what);
}

// 5-point Gauss–Legendre on [0, 1]: exact for the polynomial strip integrands (degree ≤ 9).
constexpr std::array<double, 5> kGaussX = {0.04691007703066800, 0.23076534494715845, 0.5,
                                           0.76923465505284155, 0.95308992296933200};
constexpr std::array<double, 5> kGaussW = {0.11846344252809454, 0.23931433524968324,
                                           0.28444444444444444, 0.23931433524968324,
                                           0.11846344252809454};
// Azimuth samples: the integrands are trigonometric polynomials of degree ≤ 6 in ψ, so the
// 16-point rectangle rule is exact.
constexpr int kAzimuths = 16;

}  // namespace

FirstHarmonicState first_harmonic_state(const FirstHarmonicRotor& rotor, double mu, double lambda_c,
                                        const rotor::Controls& controls) {
  if (rotor.num_blades < 1) bad("num_blades must be >= 1");
  if (!(rotor.solidity > 0.0) || !(rotor.lift_slope > 0.0) || !(rotor.lock_number > 0.0) ||
      !(rotor.flap_frequency_per_rev > 0.0) || !(rotor.kappa > 0.0) || !(rotor.cd0 >= 0.0)) {
    bad("first-harmonic rotor: solidity, lift slope, Lock number, flap frequency and kappa must "
        "be > 0 and cd0 >= 0");
  }
  if (!std::isfinite(mu) || mu < 0.0 || !std::isfinite(lambda_c)) {
    bad(fmt::format("advance ratio must be finite and >= 0 (got mu = {}, lambda_c = {})", mu,
                    lambda_c));
  }
  const double sa = rotor.solidity * rotor.lift_slope;
  const double g = rotor.lock_number,
               nu2 = rotor.flap_frequency_per_rev * rotor.flap_frequency_per_rev;
  const double tw = rotor.twist_rad;
  const double th = controls.theta0_rad - 0.75 * tw;  // pitch at the root (θ0 quoted at 0.75R)
  const double t1c = controls.theta1c_rad, t1s = controls.theta1s_rad;
  const double mu2 = mu * mu;

  FirstHarmonicState s;
  s.mu = mu;
  s.lambda_c = lambda_c;
  // C_T/(σa) = θ_r/6 (1 + 3μ²/2) + θ_tw/8 (1 + μ²) + μθ1s/4 − λ/4 (Johnson ch. 5).
  const double ct_fixed =
      sa * (th / 6.0 * (1.0 + 1.5 * mu2) + tw / 8.0 * (1.0 + mu2) + mu * t1s / 4.0);
  auto ct_of = [&](double lam) { return ct_fixed - sa * lam / 4.0; };
  // Inflow: h(λ) = λ − λ_c − κ C_T(λ) / (2√(μ² + λ²)) = 0 (seed 004 Eqs 13–14), Newton with
  // a step limit; h is increasing wherever C_T λ ≥ 0.
  double lam = lambda_c + std::sqrt(0.5 * std::abs(ct_of(lambda_c)) + 1e-6);
  for (int it = 0; it < 200; ++it) {
    const double q2 = mu2 + lam * lam;
    const double q = std::sqrt(std::max(q2, 1e-30));
    const double ct = ct_of(lam);
    const double h = lam - lambda_c - rotor.kappa * ct / (2.0 * q);
    const double dh = 1.0 + rotor.kappa * sa / (8.0 * q) + rotor.kappa * ct * lam / (2.0 * q2 * q);
    double step = dh > 0.1 ? -h / dh : -h;
    step = std::clamp(step, -0.02, 0.02);
    lam += step;
    if (std::abs(step) < 1e-15 && std::abs(h) < 1e-14) {
      s.converged = true;
      break;
    }
  }
  s.lambda = lam;
  s.CT = ct_of(lam);

  // Flapping, first-harmonic balance (seed 004 Eqs 10–12; notes §1.4, root-pitch form).
  s.beta0 =
      g / nu2 * (th / 8.0 * (1.0 + mu2) + tw * (0.1 + mu2 / 12.0) + mu * t1s / 6.0 - lam / 6.0);
  const double a11 = nu2 - 1.0, a12 = g / 8.0 * (1.0 + 0.5 * mu2);
  const double a21 = -g / 8.0 * (1.0 - 0.5 * mu2), a22 = nu2 - 1.0;
  const double b1 = g / 8.0 * (1.0 + 0.5 * mu2) * t1c - g * mu / 6.0 * s.beta0;
  const double b2 = g / 8.0 * (1.0 + 1.5 * mu2) * t1s + g * mu / 3.0 * th + g * mu / 4.0 * tw -
                    g * mu / 4.0 * lam;
  const double det = a11 * a22 - a12 * a21;
  s.beta1c = (b1 * a22 - a12 * b2) / det;
  s.beta1s = (a11 * b2 - a21 * b1) / det;

  // Rotor forces by exact quadrature of the strip loads (Johnson ch. 5): per unit span on
  // ρc(ΩR)², f_z = (a/2)(u_T² θ − u_T u_P), f_x = (a/2)(θ u_T u_P − u_P²) + (c_d0/2) u_T².
  const double a = rotor.lift_slope;
  double ct = 0.0, ch = 0.0, cy = 0.0, cq = 0.0;
  for (int j = 0; j < kAzimuths; ++j) {
    const double psi = 2.0 * std::numbers::pi * j / kAzimuths;
    const double c = std::cos(psi), sn = std::sin(psi);
    const double beta = s.beta0 + s.beta1c * c + s.beta1s * sn;
    const double dbeta = -s.beta1c * sn + s.beta1s * c;
    for (std::size_t i = 0; i < kGaussX.size(); ++i) {
      const double r = kGaussX[i], w = kGaussW[i];
      const double theta = th + tw * r + t1c * c + t1s * sn;
      const double ut = r + mu * sn;
      const double up = lam + r * dbeta + mu * beta * c;
      const double fz = 0.5 * a * (ut * ut * theta - ut * up);
      const double fx = 0.5 * a * (theta * ut * up - up * up) + 0.5 * rotor.cd0 * ut * ut;
      ct += w * fz;
      ch += w * (fx * sn - beta * fz * c);   // H: drag resolved aft, lift tilted by β
      cy += w * (-fx * c - beta * fz * sn);  // side force toward the advancing side
      cq += w * r * fx;
    }
  }
  const double norm = rotor.solidity / kAzimuths;
  s.CT_quadrature = ct * norm;
  s.CH = ch * norm;
  s.CY = cy * norm;
  s.CQ = cq * norm;
  // Hub moments of the flap springs, K_β = (ν² − 1) I_b Ω², I_b = ρacR⁴/γ:
  // My = −(N/2) K_β β1c, Mx = (N/2) K_β β1s → coefficients ∓ σa(ν² − 1)β/(2γ).
  s.CMy = -sa * (nu2 - 1.0) * s.beta1c / (2.0 * g);
  s.CMx = sa * (nu2 - 1.0) * s.beta1s / (2.0 * g);
  return s;
}

rotor::RotorEvaluation evaluate_first_harmonic(const FirstHarmonicRotor& rotor,
                                               const rotor::OperatingPoint& op,
                                               const rotor::Controls& controls) {
  if (!(rotor.radius_m > 0.0) || !(rotor.tip_speed_m_s > 0.0)) {
    bad("first-harmonic rotor: radius and tip speed must be > 0");
  }
  if (!(op.airspeed_m_s >= 0.0) || !(op.density_kg_m3 > 0.0)) {
    bad(fmt::format("airspeed must be >= 0 and density > 0 (got {} m/s, {} kg/m^3)",
                    op.airspeed_m_s, op.density_kg_m3));
  }
  const double vt = rotor.tip_speed_m_s;
  const double mu = op.airspeed_m_s * std::cos(op.alpha_shaft_rad) / vt;
  const double lambda_c = op.airspeed_m_s > 0.0
                              ? op.airspeed_m_s * std::sin(op.alpha_shaft_rad) / vt
                              : op.climb_speed_m_s / vt;
  const FirstHarmonicState s = first_harmonic_state(rotor, mu, lambda_c, controls);
  const double fscale =
      op.density_kg_m3 * std::numbers::pi * rotor.radius_m * rotor.radius_m * vt * vt;
  const double mscale = fscale * rotor.radius_m;
  rotor::RotorEvaluation e;
  e.converged = s.converged;
  e.hub_mean.Fx_N = s.CH * fscale;
  e.hub_mean.Fy_N = s.CY * fscale;
  e.hub_mean.Fz_N = s.CT * fscale;
  e.hub_mean.Mx_Nm = s.CMx * mscale;
  e.hub_mean.My_Nm = s.CMy * mscale;
  e.hub_mean.Mz_Nm = -s.CQ * mscale;
  e.thrust_N = e.hub_mean.Fz_N;
  e.CT = s.CT;
  e.torque_Nm = s.CQ * mscale;
  e.power_W = e.torque_Nm * vt / rotor.radius_m;
  e.mu = mu;
  e.lambda = s.lambda;
  e.lambda_i = s.lambda - lambda_c;
  e.beta0_rad = s.beta0;
  e.beta1c_rad = s.beta1c;
  e.beta1s_rad = s.beta1s;
  return e;
}

FirstHarmonicRotor first_harmonic_approximation(const rotor::RotorModel& model,
                                                double density_kg_m3, double speed_of_sound_m_s) {
  if (!(density_kg_m3 > 0.0) || !(speed_of_sound_m_s > 0.0)) {
    bad("first-harmonic approximation: density and speed of sound must be > 0");
  }
  const rotor::RotorSpec& spec = model.spec();
  FirstHarmonicRotor fh;
  fh.num_blades = model.num_blades();
  fh.radius_m = model.radius_m();
  fh.tip_speed_m_s = model.tip_speed_m_s();
  fh.solidity = model.solidity();
  const double mach75 = 0.75 * fh.tip_speed_m_s / speed_of_sound_m_s;
  if (spec.aero.linear_lift && !model.linear_sections().empty()) {
    // Linear-lift model: a and C_d0 of the station nearest 0.75R.
    const auto& x = model.station_r_over_R();
    std::size_t k = 0;
    for (std::size_t i = 1; i < x.size(); ++i) {
      if (std::abs(x[i] - 0.75) < std::abs(x[k] - 0.75)) k = i;
    }
    fh.lift_slope = model.linear_sections()[k].a;
    fh.cd0 = model.linear_sections()[k].cd0;
  } else {
    fh.lift_slope = spec.airfoils.lift_slope_per_rad(0.75, mach75);
    fh.cd0 = std::max(spec.airfoils.evaluate(0.75, 0.0, mach75).cd, 0.0);
  }
  fh.lock_number = model.lock_number(density_kg_m3);
  fh.flap_frequency_per_rev = model.flap_frequency_per_rev();
  const auto& x = model.station_r_over_R();
  const auto& tw = model.station_twist_rad();
  fh.twist_rad = x.size() >= 2 && x.back() > x.front()
                     ? (tw.back() - tw.front()) / (x.back() - x.front())
                     : 0.0;
  fh.kappa = spec.induced_power_factor;
  return fh;
}

}  // namespace rotordyn::trim
