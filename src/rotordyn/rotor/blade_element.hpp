// Blade-element kinematics and section airloads of one rigid blade at one azimuth
// (docs/theory/blade-element.md). Internal to the rotor module.
#pragma once

#include <array>

#include "rotordyn/rotor/rotor.hpp"

namespace rotordyn::rotor::detail {

/// Everything fixed during one periodic solve.
struct AeroContext {
  double mu = 0.0;            ///< V cos α / ΩR
  double lambda_c = 0.0;      ///< free-stream normal inflow ratio (positive down)
  double lambda_i0 = 0.0;     ///< mean induced inflow ratio
  double kx = 0.0, ky = 0.0;  ///< Drees gradients (0 for uniform)
  double density = 1.225, sound_speed = 340.294;
  Controls controls;
  const HubMotion* hub = nullptr;
};

/// Blade motion at one azimuth (rad, d/dψ, d²/dψ²); unused DOFs are zero.
struct BladeMotion {
  double beta = 0, dbeta = 0, ddbeta = 0;
  double zeta = 0, dzeta = 0, ddzeta = 0;
  double phi = 0, dphi = 0, ddphi = 0;
};

/// Orthonormal (exact) or first-order (small angles) blade triad in the rotating basis
/// (r̂, t̂, ẑ): span ŝ, chordwise toward the leading edge ĉ, normal n̂; and ŝ', ŝ'' (d/dψ in
/// the non-rotating frame, components in the rotating basis).
/// Also the component-wise ψ-derivatives (in the rotating basis) of ŝ' and n̂, used for the
/// time derivative of U_P: dsc = d/dψ{ŝ'}, dn = d/dψ{n̂}.
struct BladeFrame {
  std::array<double, 3> s, c, n, ds, dds, dsc, dn;
  std::array<double, 3> dds_dbeta2, dds_dzeta2;  ///< ∂ŝ''/∂β'', ∂ŝ''/∂ζ'' (ŝ'' is linear in them)
  /// ŝ'' of a frame computed without accelerations, with β'', ζ'' added.
  void add_accelerations(double ddbeta, double ddzeta) {
    for (std::size_t k = 0; k < 3; ++k) dds[k] += dds_dbeta2[k] * ddbeta + dds_dzeta2[k] * ddzeta;
  }
};
BladeFrame blade_frame(const BladeMotion& q, bool small_angles);

/// Vertical hub displacement derivatives z_H'(ψ), z_H''(ψ) [m per rad, m per rad²].
void hub_motion(const HubMotion* hub, double psi, double& dz_m, double& ddz_m);

/// Integrated aerodynamic loads of blade 1 at azimuth ψ (SI).
struct AzimuthAero {
  double fn_N = 0.0;      ///< Σ F_z dr, along n̂ (out of plane, up)
  double fx_N = 0.0;      ///< Σ F_x dr, along −ĉ (in plane, drag/lag direction)
  double fr_N = 0.0;      ///< Σ F_r dr, along ŝ (radial)
  double flap_Nm = 0.0;   ///< Σ (r − e) F_z dr: moment about the flap hinge (raises β)
  double lag_Nm = 0.0;    ///< Σ (r − e) F_x dr: moment about the lag hinge (raises ζ)
  double pitch_Nm = 0.0;  ///< Σ M dr about ŝ (nose up)
  /// Apparent-mass coefficients (AeroOptions::noncirculatory): the derivatives of the six
  /// loads above {fn, fx, fr, flap, lag, pitch} with respect to β'' and φ'' [load per rad/rad²].
  /// The loads above hold the noncirculatory terms with the β'', φ'' of the BladeMotion passed
  /// in; add_apparent_mass adds the part of accelerations found later.
  std::array<std::array<double, 2>, 6> apparent_mass{};
  BladeFrame frame{};  ///< the blade triad of the BladeMotion passed in
};

/// a += apparent_mass · (ddbeta, ddphi): completes the loads once the accelerations are known.
void add_apparent_mass(AzimuthAero& a, double ddbeta, double ddphi);

/// Section loads at every station; when `map`/`j` are given, the section quantities are
/// stored in row j of the map (which must be sized).
AzimuthAero azimuth_aero(const RotorModel& model, const AeroContext& ctx, double psi,
                         const BladeMotion& q, AirloadMap* map = nullptr, int j = 0);
/// The same with cos ψ and sin ψ given (the hot path computes them once per azimuth).
AzimuthAero azimuth_aero(const RotorModel& model, const AeroContext& ctx, double psi,
                         double cos_psi, double sin_psi, const BladeMotion& q,
                         AirloadMap* map = nullptr, int j = 0);

/// Total blade pitch at the root (before twist): θ0 + θ1c cos ψ + θ1s sin ψ − tan δ3 (β − β_p) + φ.
double root_pitch(const RotorModel& model, const Controls& c, double psi, const BladeMotion& q);
/// The same with cos ψ and sin ψ given.
double root_pitch(const RotorModel& model, const Controls& c, double cos_psi, double sin_psi,
                  const BladeMotion& q);

}  // namespace rotordyn::rotor::detail
