// Blade-element airloads (docs/theory/blade-element.md). Section velocities from the rigid
// blade kinematics (seed 004 notes §1.2; seed 003 Eqs 3.7–3.8; seed 001 Eqs 7–13), inflow
// angle, angle of attack, Mach number, airfoil coefficients and the resolution of lift and
// drag into out-of-plane and in-plane section forces (seed 001 Eq. 6, seed 003 Eq. 5.13).
#include "rotordyn/rotor/blade_element.hpp"

#include <cmath>
#include <numbers>

#include "rotordyn/inflow/inflow.hpp"

namespace rotordyn::rotor::detail {

namespace {
double dot(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
}  // namespace

BladeFrame blade_frame(const BladeMotion& q, bool small_angles) {
  // Lag ζ (back) about −ẑ, then flap β about −ĉ: ŝ = A r̂ + B t̂ + C ẑ with A = cβ cζ,
  // B = −cβ sζ, C = sβ (exact) or A = 1, B = −ζ, C = β (first order). In the non-rotating
  // frame r̂' = t̂, t̂' = −r̂ (ψ = Ωt), hence
  //   ŝ'  = (A' − B) r̂ + (B' + A) t̂ + C' ẑ,
  //   ŝ'' = (A'' − 2B' − A) r̂ + (B'' + 2A' − B) t̂ + C'' ẑ.
  double A, A1, A2, B, B1, B2, C, C1, C2;
  BladeFrame f;
  const double b = q.beta, b1 = q.dbeta, b2 = q.ddbeta;
  const double z = q.zeta, z1 = q.dzeta, z2 = q.ddzeta;
  if (small_angles) {
    A = 1.0, A1 = 0.0, A2 = 0.0;
    B = -z, B1 = -z1, B2 = -z2;
    C = b, C1 = b1, C2 = b2;
    f.s = {1.0, -z, b};
    f.c = {z, 1.0, 0.0};
    f.n = {-b, 0.0, 1.0};
  } else {
    const double cb = std::cos(b), sb = std::sin(b), cz = std::cos(z), sz = std::sin(z);
    A = cb * cz;
    A1 = -sb * b1 * cz - cb * sz * z1;
    A2 = -cb * b1 * b1 * cz - sb * b2 * cz + 2.0 * sb * sz * b1 * z1 - cb * cz * z1 * z1 -
         cb * sz * z2;
    B = -cb * sz;
    B1 = sb * sz * b1 - cb * cz * z1;
    B2 = cb * sz * b1 * b1 + 2.0 * sb * cz * b1 * z1 + sb * sz * b2 + cb * sz * z1 * z1 -
         cb * cz * z2;
    C = sb;
    C1 = cb * b1;
    C2 = -sb * b1 * b1 + cb * b2;
    f.s = {A, B, C};
    f.c = {sz, cz, 0.0};
    f.n = {-sb * cz, sb * sz, cb};
  }
  f.ds = {A1 - B, B1 + A, C1};
  f.dds = {A2 - 2.0 * B1 - A, B2 + 2.0 * A1 - B, C2};
  return f;
}

void hub_motion(const HubMotion* hub, double psi, double& dz, double& ddz) {
  dz = 0.0;
  ddz = 0.0;
  if (hub == nullptr) return;
  for (const Harmonic& h : hub->z_m) {
    const double n = h.n, c = std::cos(n * psi), s = std::sin(n * psi);
    dz += n * (h.sin * c - h.cos * s);
    ddz -= n * n * (h.cos * c + h.sin * s);
  }
}

double root_pitch(const RotorModel& model, const Controls& c, double psi, const BladeMotion& q) {
  const RotorSpec& sp = model.spec();
  return c.theta0_rad + c.theta1c_rad * std::cos(psi) + c.theta1s_rad * std::sin(psi) -
         std::tan(sp.delta3_rad) * (q.beta - sp.precone_rad) + q.phi;
}

AzimuthAero azimuth_aero(const RotorModel& model, const AeroContext& ctx, double psi,
                         const BladeMotion& q, AirloadMap* map, int j) {
  const RotorSpec& sp = model.spec();
  const AeroOptions& ao = sp.aero;
  const double R = sp.radius_m, omegaR = model.tip_speed_m_s();
  const double eb = sp.hinge_offset_m / R;
  const double cpsi = std::cos(psi), spsi = std::sin(psi);
  const BladeFrame f = blade_frame(q, ao.small_angles);
  double dz = 0.0, ddz = 0.0;
  hub_motion(ctx.hub, psi, dz, ddz);
  const double zdot = dz / R;  // ż_H / (ΩR)

  // Air velocity relative to the hub, rotating basis, without λ (nondimensional by ΩR):
  // free stream μ along hub +x = cos ψ r̂ − sin ψ t̂; hub moving up → air moves down.
  const std::array<double, 3> v0{ctx.mu * cpsi, -ctx.mu * spsi, -zdot};
  // U_T = −w·ĉ, U_P = −w·n̂, U_R = w·ŝ with w = v_air − ē t̂ − s ŝ' (blade point velocity).
  const double ut0 = -dot(v0, f.c) + eb * f.c[1], ut1 = dot(f.ds, f.c);
  const double up0 = -dot(v0, f.n) + eb * f.n[1], up1 = dot(f.ds, f.n);
  const double ur0 = dot(v0, f.s) - eb * f.s[1];
  const double theta_root = root_pitch(model, ctx.controls, psi, q);

  const auto& x = model.station_r_over_R();
  const auto& w = model.station_weight();
  const auto& chord = model.station_chord_m();
  const auto& twist = model.station_twist_rad();
  const auto& lin = model.linear_sections();
  const auto& fade = model.station_lift_fade();
  const int Nr = static_cast<int>(x.size());
  const double qfac = 0.5 * ctx.density * omegaR * omegaR;
  const double mach_fac = omegaR / ctx.sound_speed;

  AzimuthAero out;
  for (int i = 0; i < Nr; ++i) {
    const double xi = x[static_cast<std::size_t>(i)];
    const double s = xi - eb;
    const double lam =
        ctx.lambda_c + ctx.lambda_i0 * (1.0 + ctx.kx * xi * cpsi + ctx.ky * xi * spsi);
    double ut, up, ur;
    if (ao.small_angles) {
      // Textbook velocities (seed 004 notes §1.2; seed 003 Eq. 3.8).
      ut = xi + ctx.mu * spsi - s * q.dzeta;
      up = lam + zdot + s * q.dbeta + ctx.mu * q.beta * cpsi;
      ur = ctx.mu * cpsi;
    } else {
      ut = ut0 + s * ut1;
      up = up0 + lam * f.n[2] + s * up1;
      ur = ur0 - lam * f.s[2];
    }
    const double theta = theta_root + twist[static_cast<std::size_t>(i)];
    double U2, U, cphi, sphi, phi;
    if (ao.small_angles) {
      phi = ut != 0.0 ? up / ut : 0.0;
      U2 = ut * ut;
      U = std::abs(ut);
      cphi = 1.0;
      sphi = phi;
    } else {
      U2 = ut * ut + up * up;
      U = std::sqrt(U2);
      if (ao.reverse_flow) {
        phi = std::atan2(up, ut);
        cphi = U > 0.0 ? ut / U : 1.0;
        sphi = U > 0.0 ? up / U : 0.0;
      } else {
        phi = ut != 0.0 ? std::atan(up / ut) : 0.0;
        cphi = U > 0.0 ? std::abs(ut) / U : 1.0;
        sphi = U > 0.0 ? (ut >= 0.0 ? up : -up) / U : 0.0;
      }
    }
    const double alpha = theta - phi;
    const double Uall2 = ao.radial_flow ? U2 + ur * ur : U2;
    const double mach = std::sqrt(Uall2) * mach_fac;
    double cl, cd, cm;
    if (ao.linear_lift) {
      const auto& ls = lin[static_cast<std::size_t>(i)];
      // Thin-airfoil reverse flow: with the flow from the trailing edge (U_T < 0 and the
      // full-quadrant φ) the section acts as a plate at α ∓ π, so the lift reverses with U_T
      // (Johnson, Helicopter Theory §5.2, reverse-flow region). Without the wrap, a·α would
      // grow to about a·π there. The small-angle textbook form needs no wrap (its α = θ − U_P/U_T
      // already reverses the lift through U_T²).
      const bool reversed = ao.reverse_flow && !ao.small_angles && ut < 0.0;
      const double alpha_lift =
          !reversed ? alpha : (alpha > 0.0 ? alpha - std::numbers::pi : alpha + std::numbers::pi);
      cl = ls.cl0 + ls.a * alpha_lift;
      cd = ls.cd0;
      cm = ls.cm0;
    } else {
      const airfoil::Coefficients co = sp.airfoils.evaluate(xi, alpha, mach);
      cl = co.cl;
      cd = co.cd;
      cm = co.cm;
    }
    switch (ao.tip_loss) {
      case TipLoss::kNone:
        break;
      case TipLoss::kLiftFade:
        cl *= fade[static_cast<std::size_t>(i)];
        break;
      case TipLoss::kPrandtl:
        // Prandtl F(r, φ) (inflow module); F = 1 where the local inflow is not downward.
        if (xi >= 1.0) {
          cl = 0.0;
        } else if (phi > 0.0 && ut > 0.0) {
          cl *= inflow::prandtl_tip_loss(sp.num_blades, xi, phi);
        }
        break;
    }
    const double c = chord[static_cast<std::size_t>(i)];
    const double qc = qfac * c;
    const double L = qc * U2 * cl, D = qc * U2 * cd;
    const double Msec = qc * U2 * c * cm;
    double fz, fx;
    if (ao.small_angles) {
      fz = L;             // F_z ≈ L (seed 003 Eq. 3.16)
      fx = L * sphi + D;  // F_x ≈ L φ + D (seed 004 notes §1.2)
    } else {
      fz = L * cphi - D * sphi;  // seed 001 Eq. 6 / seed 003 Eq. 5.13
      fx = L * sphi + D * cphi;
    }
    const double fr = ao.radial_flow ? qfac * c * cd * U * ur : 0.0;  // radial (yawed) drag
    const double dr = w[static_cast<std::size_t>(i)] * R;
    out.fn_N += fz * dr;
    out.fx_N += fx * dr;
    out.fr_N += fr * dr;
    out.flap_Nm += s * R * fz * dr;
    out.lag_Nm += s * R * fx * dr;
    out.pitch_Nm += Msec * dr;
    if (map != nullptr) {
      const std::size_t k = static_cast<std::size_t>(j * Nr + i);
      map->alpha_rad[k] = alpha;
      map->mach[k] = mach;
      map->cl[k] = cl;
      map->cd[k] = cd;
      map->cm[k] = cm;
      map->ut[k] = ut;
      map->up[k] = up;
      map->ur[k] = ur;
      map->fz_N_m[k] = fz;
      map->fx_N_m[k] = fx;
      map->fr_N_m[k] = fr;
      map->m_Nm_m[k] = Msec;
    }
  }
  return out;
}

}  // namespace rotordyn::rotor::detail
