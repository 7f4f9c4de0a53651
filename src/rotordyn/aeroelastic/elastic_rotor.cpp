// Elastic-blade aeroelastic rotor (docs/theory/aeroelastic-rotor.md): modal reduction of the
// rotating beam (seed 002 §II.3, notes 002 §1.3), blade-element airloads with elastic
// kinematics (notes 002 §1.6, rotor::section_airloads with the seed 002 Eq. 7 damage) and the
// force-summation root loads (notes 002 §1.8).
#include "rotordyn/aeroelastic/elastic_rotor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "rotordyn/aeroelastic/vec3.hpp"
#include "rotordyn/blade/quadrature.hpp"
#include "rotordyn/core/error.hpp"
#include "rotordyn/inflow/inflow.hpp"

namespace rotordyn::aeroelastic {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

[[noreturn]] void bad(const std::string& key, const std::string& expected) {
  throw InputError({{}, 0, 0, key}, expected);
}

}  // namespace

// Global DOF of element e's local DOF i (beam_element.hpp local order: end node 1, end node 2,
// interior φ(1/2), u(1/3), u(2/3)).
namespace {
int global_dof(int n_elements, int e, int i) {
  if (i < blade::kBeamNodeDofs) return blade::beam_node_dof(e, static_cast<blade::BeamNodeDof>(i));
  if (i < 2 * blade::kBeamNodeDofs)
    return blade::beam_node_dof(e + 1, static_cast<blade::BeamNodeDof>(i - blade::kBeamNodeDofs));
  return blade::beam_interior_dof(n_elements, e, i - 2 * blade::kBeamNodeDofs);
}
}  // namespace

Eigen::Matrix<double, blade::kBeamElementDofs, Eigen::Dynamic> modal_element_shapes(
    const std::vector<blade::BeamMode>& modes, int n_elements, int e) {
  Eigen::Matrix<double, blade::kBeamElementDofs, Eigen::Dynamic> L(blade::kBeamElementDofs,
                                                                   static_cast<int>(modes.size()));
  for (int k = 0; k < static_cast<int>(modes.size()); ++k)
    for (int i = 0; i < blade::kBeamElementDofs; ++i)
      L(i, k) = modes[static_cast<std::size_t>(k)].shape(global_dof(n_elements, e, i));
  return L;
}

namespace {

void validate_beam(const blade::BeamBlade& b, double radius_m, const std::string& key) {
  if (b.elements.empty()) bad(key + ".beam", "at least one beam element");
  if (b.precone_rad != 0.0 || !b.kinks.empty())
    bad(key + ".beam",
        "a straight blade without precone or sweep/droop kinks (the elastic rotor "
        "kinematics are written about a radial elastic axis)");
  if (b.root.type == blade::BeamRootType::kTeetering)
    bad(key + ".beam.root", "a hingeless or articulated root (teetering is not supported here)");
  const double tip = b.tip_radius_m();
  if (!(std::abs(tip - radius_m) <= 1e-6 * radius_m))
    bad(key + ".beam", "a beam whose tip (root radius + element lengths = " + std::to_string(tip) +
                           " m) is at the rotor radius " + std::to_string(radius_m) + " m");
}

ModalBlade build_modal_blade(const BladeStructureSpec& bs, const rotor::RotorModel& rm, int ng,
                             const std::string& key, bool inertial_forcing) {
  const double Om = rm.omega_rad_s(), R = rm.radius_m();
  validate_beam(bs.beam, R, key);
  if (!(bs.modal_damping_ratio >= 0.0) || !std::isfinite(bs.modal_damping_ratio))
    bad(key + ".modal_damping_ratio", "a non-negative, finite damping ratio");
  if (bs.aero_damage) rotor::validate_aero_damage(*bs.aero_damage, key + ".aero_damage");
  const blade::BeamBlade& beam = bs.beam;
  const std::vector<blade::BeamMode> all = blade::beam_modes(beam, Om, 0);
  const std::vector<bool> flags = blade::select_modes(all, bs.modes);
  ModalBlade mb;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (flags[i]) mb.modes.push_back(all[i]);
  const int nm = mb.mode_count();
  if (nm == 0) bad(key + ".modes", "a mode selection that keeps at least one mode");
  mb.root_radius_m = beam.root_radius_m;
  mb.root = beam.root;
  mb.aero_damage = bs.aero_damage;
  if (bs.aero_damage) mb.aero_damage_fraction = rotor::damaged_fractions(rm, *bs.aero_damage);
  mb.root_flap_slope.resize(nm);
  mb.root_lag_slope.resize(nm);
  mb.root_twist.resize(nm);
  for (int k = 0; k < nm; ++k) {
    const blade::BeamMode& m = mb.modes[static_cast<std::size_t>(k)];
    mb.root_flap_slope(k) = m.shape(blade::beam_node_dof(0, blade::kDofWs));
    mb.root_lag_slope(k) = m.shape(blade::beam_node_dof(0, blade::kDofVs));
    mb.root_twist(k) = m.shape(blade::beam_node_dof(0, blade::kDofPhi));
    mb.carries_flap = mb.carries_flap || m.kind == blade::BeamModeKind::kFlap;
    mb.carries_lag = mb.carries_lag || m.kind == blade::BeamModeKind::kLag;
    mb.carries_pitch = mb.carries_pitch || m.kind == blade::BeamModeKind::kTorsion;
  }
  mb.frequency_per_rev.resize(nm);
  mb.stiffness = Eigen::MatrixXd::Zero(nm, nm);
  mb.damping = Eigen::MatrixXd::Zero(nm, nm);
  for (int k = 0; k < nm; ++k) {
    const blade::BeamMode& m = mb.modes[static_cast<std::size_t>(k)];
    if (!(m.eigenvalue_rad2_s2 > 0.0))
      bad(key + ".modes", "modes with positive ω² (a selected mode is statically divergent)");
    const double nu2 = m.eigenvalue_rad2_s2 / (Om * Om);
    mb.frequency_per_rev(k) = std::sqrt(nu2);
    mb.stiffness(k, k) = nu2;
    mb.damping(k, k) = 2.0 * bs.modal_damping_ratio * std::sqrt(nu2);  // 2 ζ ν (per Ω)
  }
  // Root lag damper on v' (articulated root): moment C_ζ v̇'(root), generalized force
  // −C_ζ v'_k v'_l q̇_l; divided by Ω² with d/dt = Ω d/dψ → (C_ζ/Ω) v'_k v'_l q'_l.
  if (beam.root.type == blade::BeamRootType::kArticulated && beam.root.lag_damper_Nms_rad > 0.0) {
    Eigen::VectorXd vs(nm);
    const int dof = blade::beam_node_dof(0, blade::kDofVs);
    for (int k = 0; k < nm; ++k) vs(k) = mb.modes[static_cast<std::size_t>(k)].shape(dof);
    mb.damping += beam.root.lag_damper_Nms_rad / Om * vs * vs.transpose();
  }

  const int ne = static_cast<int>(beam.elements.size());
  std::vector<double> r_in(static_cast<std::size_t>(ne));
  double r = beam.root_radius_m;
  for (int e = 0; e < ne; ++e) {
    r_in[static_cast<std::size_t>(e)] = r;
    r += beam.elements[static_cast<std::size_t>(e)].length_m;
  }

  // Aerodynamic stations: shapes of the elastic axis (zero inboard of the beam root: hub).
  const auto& xs = rm.station_r_over_R();
  const int Nr = static_cast<int>(xs.size());
  for (Eigen::MatrixXd* M : {&mb.u, &mb.v, &mb.w, &mb.dv, &mb.dw, &mb.phi})
    *M = Eigen::MatrixXd::Zero(Nr, nm);
  mb.ac_offset_m = Eigen::VectorXd::Zero(Nr);
  for (int i = 0; i < Nr; ++i) {
    const double ri = xs[static_cast<std::size_t>(i)] * R;
    if (ri < beam.root_radius_m) continue;
    int e = ne - 1;
    for (int k = 0; k < ne; ++k) {
      if (ri <=
          r_in[static_cast<std::size_t>(k)] + beam.elements[static_cast<std::size_t>(k)].length_m) {
        e = k;
        break;
      }
    }
    const double l = beam.elements[static_cast<std::size_t>(e)].length_m;
    const double s = std::clamp((ri - r_in[static_cast<std::size_t>(e)]) / l, 0.0, 1.0);
    const blade::BeamShapeRows rows = blade::beam_shape_rows(s, l);
    const auto L = modal_element_shapes(mb.modes, ne, e);
    mb.u.row(i) = rows.u * L;
    mb.v.row(i) = rows.v * L;
    mb.w.row(i) = rows.w * L;
    mb.dv.row(i) = rows.dv * L;
    mb.dw.row(i) = rows.dw * L;
    mb.phi.row(i) = rows.phi * L;
    mb.ac_offset_m(i) = beam.elements[static_cast<std::size_t>(e)].ac_offset_m;
  }

  // Structural Gauss points: c.g. displacement per mode, rotating frame (x radial, y lead, z up).
  // Section c.g. at (r + u, −v + e_g cos(θ+φ), w + e_g sin(θ+φ)), linearised in φ — the same
  // kinetic energy as the beam mass matrix (beam_element.cpp: bending rotary inertia left out),
  // so Σ m P_k·P_l + I_cg φ_k φ_l = δ_kl for the mass-normalised shapes.
  const blade::Quadrature gq = blade::gauss_legendre(ng, 0.0, 1.0);
  const int Ng = ne * ng;
  for (Eigen::VectorXd* V :
       {&mb.g_radius_m, &mb.g_weight_m, &mb.g_mass_kg_m, &mb.g_cg_lead_m, &mb.g_cg_up_m,
        &mb.g_pitch_rad, &mb.g_inertia_cg_kg_m, &mb.g_propeller_kg_m})
    V->resize(Ng);
  for (Eigen::MatrixXd* M : {&mb.g_px, &mb.g_py, &mb.g_pz, &mb.g_phi, &mb.g_pr}) M->resize(Ng, nm);
  for (int e = 0; e < ne; ++e) {
    const blade::BeamSection& sec = beam.elements[static_cast<std::size_t>(e)];
    const auto L = modal_element_shapes(mb.modes, ne, e);
    const double l = sec.length_m, th = sec.pitch_rad, eg = sec.cg_offset_m;
    for (int g = 0; g < ng; ++g) {
      const int j = e * ng + g;
      const double s = gq.nodes[static_cast<std::size_t>(g)];
      const blade::BeamShapeRows rows = blade::beam_shape_rows(s, l);
      mb.g_radius_m(j) = r_in[static_cast<std::size_t>(e)] + s * l;
      mb.g_weight_m(j) = gq.weights[static_cast<std::size_t>(g)] * l;
      mb.g_mass_kg_m(j) = sec.mass_kg_m;
      mb.g_cg_lead_m(j) = eg * std::cos(th);
      mb.g_cg_up_m(j) = eg * std::sin(th);
      mb.g_pitch_rad(j) = th;
      const double i_eta = sec.mass_kg_m * (sec.km2_m * sec.km2_m - eg * eg);
      const double i_zeta = sec.mass_kg_m * sec.km1_m * sec.km1_m;
      mb.g_inertia_cg_kg_m(j) = i_eta + i_zeta;
      mb.g_propeller_kg_m(j) = i_eta - i_zeta;
      const Eigen::RowVectorXd u = rows.u * L, v = rows.v * L, w = rows.w * L, ph = rows.phi * L;
      // Eq. A10b: the section turned by the lag and flap slopes moves its offset c.g. radially,
      // by e_lead v' − e_up w' (v lag-positive: the slope of the lead displacement is −v').
      mb.g_pr.row(j) = inertial_forcing ? Eigen::RowVectorXd(eg * std::cos(th) * (rows.dv * L) -
                                                             eg * std::sin(th) * (rows.dw * L))
                                        : Eigen::RowVectorXd::Zero(nm);
      mb.g_px.row(j) = u + mb.g_pr.row(j);
      mb.g_py.row(j) = -v - eg * std::sin(th) * ph;
      mb.g_pz.row(j) = w + eg * std::cos(th) * ph;
      mb.g_phi.row(j) = ph;
    }
  }
  // Foreshortening tensor: cumulative ∫ slope products (degree ≤ 4 in s: 4-point Gauss exact).
  mb.g_foreshortening.assign(static_cast<std::size_t>(Ng), Eigen::MatrixXd::Zero(nm, nm));
  {
    const blade::Quadrature q4 = blade::gauss_legendre(4, 0.0, 1.0);
    Eigen::MatrixXd cum = Eigen::MatrixXd::Zero(nm, nm);
    auto slope_products = [&](int e, double a, double b) {  // ∫ over local s ∈ [a, b] (× l)
      const double l = beam.elements[static_cast<std::size_t>(e)].length_m;
      const auto L = modal_element_shapes(mb.modes, ne, e);
      Eigen::MatrixXd out = Eigen::MatrixXd::Zero(nm, nm);
      for (int k = 0; k < 4; ++k) {
        const double sk = a + (b - a) * q4.nodes[static_cast<std::size_t>(k)];
        const blade::BeamShapeRows rows = blade::beam_shape_rows(sk, l);
        const Eigen::RowVectorXd dw = rows.dw * L, dvv = rows.dv * L;
        out += q4.weights[static_cast<std::size_t>(k)] * (b - a) * l *
               (dw.transpose() * dw + dvv.transpose() * dvv);
      }
      return out;
    };
    for (int e = 0; e < ne; ++e) {
      for (int g = 0; g < ng; ++g)
        mb.g_foreshortening[static_cast<std::size_t>(e * ng + g)] =
            cum + slope_products(e, 0.0, gq.nodes[static_cast<std::size_t>(g)]);
      cum += slope_products(e, 0.0, 1.0);
    }
  }
  // Eq. A10a span integrals: ∫ (I_η − I_ζ) ½ {sin, cos} 2θ_s φ_k dr and ∫ I_cg φ_k dr.
  {
    const Eigen::VectorXd w = mb.g_weight_m;
    const Eigen::VectorXd prop = w.cwiseProduct(mb.g_propeller_kg_m);
    const Eigen::VectorXd s2 = (2.0 * mb.g_pitch_rad.array()).sin().matrix();
    const Eigen::VectorXd c2 = (2.0 * mb.g_pitch_rad.array()).cos().matrix();
    mb.propeller_forcing_sin = mb.g_phi.transpose() * (0.5 * prop.cwiseProduct(s2));
    mb.propeller_forcing_cos = mb.g_phi.transpose() * (0.5 * prop.cwiseProduct(c2));
    mb.pitch_inertia = mb.g_phi.transpose() * w.cwiseProduct(mb.g_inertia_cg_kg_m);
  }
  // Eq. A10b: modal mass of the radial c.g. motion, and the centrifugal forcing of the offset
  // c.g. at rest, f0 = mΩ²(r, e_lead, 0), on the c.g. displacements (its radial part on u, the
  // blade's stretch under the tension the modes are prestressed by, is left out).
  {
    const Eigen::VectorXd mw0 = mb.g_mass_kg_m.cwiseProduct(mb.g_weight_m);
    const Eigen::MatrixXd gu = mb.g_px - mb.g_pr;
    mb.mass = Eigen::MatrixXd::Identity(nm, nm);
    mb.offset_forcing = Eigen::VectorXd::Zero(nm);
    if (inertial_forcing) {
      mb.mass += gu.transpose() * mw0.asDiagonal() * mb.g_pr +
                 mb.g_pr.transpose() * mw0.asDiagonal() * gu +
                 mb.g_pr.transpose() * mw0.asDiagonal() * mb.g_pr;
      mb.offset_forcing = mb.g_pr.transpose() * mw0.cwiseProduct(mb.g_radius_m) +
                          mb.g_py.transpose() * mw0.cwiseProduct(mb.g_cg_lead_m);
    }
    mb.mass_inverse = mb.mass.inverse();
  }
  // Coriolis matrix of the modes: generalized force of −2mΩ ẑ × ṗ on mode k is
  // −2Ω ∫ m P_k·(ẑ × P_l) q̇_l, ẑ × (a, b, c) = (−b, a, 0).
  const Eigen::VectorXd mw = mb.g_mass_kg_m.cwiseProduct(mb.g_weight_m);
  mb.coriolis = mb.g_py.transpose() * mw.asDiagonal() * mb.g_px -
                mb.g_px.transpose() * mw.asDiagonal() * mb.g_py;
  return mb;
}

using detail::cross;
using detail::dot;
using detail::Vec3;

}  // namespace

ElasticRotor::ElasticRotor(ElasticRotorSpec spec) : spec_(std::move(spec)), rotor_(spec_.rotor) {
  const rotor::RotorSpec& rs = spec_.rotor;
  if (spec_.structural_gauss_points < 2 || spec_.structural_gauss_points > 12)
    bad("structural_gauss_points", "2 to 12 Gauss points per beam element");
  const std::size_t nb = spec_.blades.size();
  if (nb != 1 && nb != static_cast<std::size_t>(rs.num_blades))
    bad("blades", "one blade structure (identical blades) or one per blade (" +
                      std::to_string(rs.num_blades) + ")");
  for (std::size_t k = 0; k < nb; ++k)
    blades_.push_back(build_modal_blade(spec_.blades[k], rotor_, spec_.structural_gauss_points,
                                        "blades[" + std::to_string(k) + "]",
                                        spec_.inertial_forcing));
  const blade::BeamBlade& b0 = spec_.blades[0].beam;
  double mass = 0.0;
  for (const auto& e : b0.elements) mass += e.mass_kg_m * e.length_m;
  m0_ = mass / (b0.tip_radius_m() - b0.root_radius_m);
}

const ModalBlade& ElasticRotor::blade(int k) const {
  if (k < 0 || k >= num_blades())
    bad("blade", "a blade index 0.." + std::to_string(num_blades() - 1));
  return blades_.size() == 1 ? blades_[0] : blades_[static_cast<std::size_t>(k)];
}

void ElasticRotor::set_reference_mass_kg_m(double m0) {
  if (!(m0 > 0.0) || !std::isfinite(m0))
    bad("reference_mass_per_length", "a positive, finite m0 [kg/m]");
  m0_ = m0;
}

FlowState make_flow_state(const ElasticRotor& rotor, const rotor::OperatingPoint& op,
                          const rotor::Controls& controls, double lambda_i) {
  if (!std::isfinite(op.airspeed_m_s) || op.airspeed_m_s < 0.0)
    bad("flight.speed", "a non-negative, finite airspeed");
  if (!std::isfinite(op.alpha_shaft_rad) || std::abs(op.alpha_shaft_rad) >= 0.5 * std::numbers::pi)
    bad("flight.alpha_shaft", "a shaft angle |α| < 90°");
  if (!(op.density_kg_m3 > 0.0) || !(op.speed_of_sound_m_s > 0.0))
    bad("flight.atmosphere", "positive density and speed of sound");
  if (!std::isfinite(lambda_i)) bad("inflow.lambda_i", "a finite induced inflow ratio");
  const double VR = rotor.rotor().tip_speed_m_s();
  FlowState f;
  // Rotor conventions (rotor/response.cpp flow_of): μ = V cos α/ΩR, λ_c = V sin α/ΩR.
  f.mu = op.airspeed_m_s * std::cos(op.alpha_shaft_rad) / VR;
  f.lambda_c = op.airspeed_m_s > 0.0 ? op.airspeed_m_s * std::sin(op.alpha_shaft_rad) / VR
                                     : op.climb_speed_m_s / VR;
  f.lambda_i = lambda_i;
  f.density_kg_m3 = op.density_kg_m3;
  f.speed_of_sound_m_s = op.speed_of_sound_m_s;
  f.controls = controls;
  if (rotor.spec().rotor.inflow_model == rotor::InflowModel::kDrees) {
    const inflow::LinearInflow li = inflow::drees(f.mu, f.lambda_c + lambda_i, lambda_i);
    f.kx = li.kx;
    f.ky = li.ky;
  }
  return f;
}

namespace {

// blade_azimuth_loads with the two uses of q'' apart: `qdd` (or nullptr) for the inertial root
// loads, `qdd_aero` (or nullptr) for the apparent-mass part of the noncirculatory airloads
// (nullptr: the loads hold only their q''-free part; M_a is filled either way).
// Control pitch θ_c and its ψ-derivatives at the blade azimuth ψ.
struct ControlPitch {
  double theta = 0.0, rate = 0.0, accel = 0.0;
};
ControlPitch control_pitch(const rotor::Controls& c, double psi) {
  const double cp = std::cos(psi), sp = std::sin(psi);
  return {c.theta0_rad + c.theta1c_rad * cp + c.theta1s_rad * sp,
          -c.theta1c_rad * sp + c.theta1s_rad * cp, -(c.theta1c_rad * cp + c.theta1s_rad * sp)};
}

BladeAzimuthLoads azimuth_loads(const ElasticRotor& rotor, int k, const FlowState& flow, double psi,
                                const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd* qdd, const Eigen::VectorXd* qdd_aero,
                                Eigen::MatrixXd* airloads) {
  const rotor::RotorModel& rm = rotor.rotor();
  const ModalBlade& B = rotor.blade(k);
  const double R = rm.radius_m(), Om = rm.omega_rad_s();
  const double cpsi = std::cos(psi), spsi = std::sin(psi);
  const int nm = B.mode_count();
  const auto& xs = rm.station_r_over_R();
  const auto& ws = rm.station_weight();
  const auto& twist = rm.station_twist_rad();
  const int Nr = static_cast<int>(xs.size());
  if (airloads != nullptr) airloads->resize(Nr, 4);

  const Eigen::VectorXd u = B.u * q, v = B.v * q, w = B.w * q, dv = B.dv * q, dw = B.dw * q,
                        ph = B.phi * q;
  const Eigen::VectorXd ud = B.u * qd, vd = B.v * qd, wd = B.w * qd, phd = B.phi * qd;
  const rotor::Controls& c = flow.controls;
  const double theta_ctrl = c.theta0_rad + c.theta1c_rad * cpsi + c.theta1s_rad * spsi;
  const rotor::SectionAir air = rotor::section_air(rm, flow.density_kg_m3, flow.speed_of_sound_m_s);
  const rotor::AeroDamage* damage = B.aero_damage ? &*B.aero_damage : nullptr;

  BladeAzimuthLoads out;
  out.generalized_force = Eigen::VectorXd::Zero(nm);
  // Noncirculatory airloads ("Noncirculatory (apparent-mass) airloads"): control pitch rate
  // θ_c' and θ_c'', the slope rate w_r' and, when given, the q'' parts w'', φ''.
  const rotor::AeroOptions& ao = rm.spec().aero;
  const bool nc = ao.noncirculatory;
  double thc1 = 0.0, thc2 = 0.0, mass_fac = 0.0;
  Eigen::VectorXd dwd, wdd_nc, phdd_nc;
  Eigen::MatrixXd nc_xw, nc_xp;  // apparent-mass factors per station (Eq. A8)
  if (nc) {
    thc1 = -c.theta1c_rad * spsi + c.theta1s_rad * cpsi;
    thc2 = -(c.theta1c_rad * cpsi + c.theta1s_rad * spsi);
    mass_fac = std::numbers::pi * 0.25 * flow.density_kg_m3 * Om * Om * R;  // ρπ/4 Ω²R
    dwd = B.dw * qd;
    if (qdd_aero != nullptr) wdd_nc = B.w * *qdd_aero, phdd_nc = B.phi * *qdd_aero;
    nc_xw.resize(Nr, nm);
    nc_xp.resize(Nr, nm);
  }
  const auto& chord = rm.station_chord_m();
  Vec3 F, M;
  for (int i = 0; i < Nr; ++i) {
    const auto is = static_cast<std::size_t>(i);
    const double x = xs[is];
    // Section velocities / ΩR with the elastic motion, linear in the deflections (notes 002
    // §1.6 [R]; with rigid slopes they are the rotor's small-angle set, blade-element.md):
    //   U_T = x + u/R + μ sin ψ − v'/R,  U_P = λ + w'/R + μ w_r cos ψ,  U_R = μ cos ψ
    // (v lag-positive, ( )' = d/dψ, w_r = ∂w/∂r); θ = θ_c + twist + φ.
    const double lam =
        flow.lambda_c + flow.lambda_i * (1.0 + flow.kx * x * cpsi + flow.ky * x * spsi);
    const double ut = x + u(i) / R + flow.mu * spsi - vd(i) / R;
    const double up = lam + wd(i) / R + flow.mu * dw(i) * cpsi;
    const double ur = flow.mu * cpsi;
    const double theta = theta_ctrl + twist[is] + ph(i);
    // Inflow angle, Mach, coefficients (seed 002 Eq. 7 damage), tip loss and resolution: the
    // rotor's section function (seed 001 Eq. 6, seed 003 Eq. 5.13).
    const rotor::SectionAirloads sec =
        rotor::section_airloads(rm, i, {ut, up, ur}, theta, air, damage,
                                damage != nullptr ? B.aero_damage_fraction[is] : 0.0);
    double fz = sec.fz_N_m, fx = sec.fx_N_m;
    const double fr = sec.fr_N_m;
    double m_qc = sec.m_Nm_m;
    if (nc) {
      // Theodorsen's noncirculatory lift and moment about the quarter chord (a = −½), plunge
      // h = −U_P (blade-element.md NC1–NC2), with (A2)–(A3): θ' = θ_c' + φ', θ'' = θ_c'' + φ'',
      // U_P' = λ' + w''/R + μ (w_r' cos ψ − w_r sin ψ) (Eq. A7).
      const double ch = chord[is];
      const double ma = mass_fac * ch * ch;  // ρπ(c²/4)Ω²R [N/m per unit nondimensional accel.]
      const double c4 = 0.25 * ch / R;       // (c/4)/R
      const double lam_dot = flow.lambda_i * x * (-flow.kx * spsi + flow.ky * cpsi);
      const double th1 = thc1 + phd(i);
      double th2 = thc2, updot = lam_dot + flow.mu * (dwd(i) * cpsi - dw(i) * spsi);
      if (qdd_aero != nullptr) th2 += phdd_nc(i), updot += wdd_nc(i) / R;
      const double Lnc = ma * (ut * th1 - updot + c4 * th2);
      const double Mnc = -ma * ch * (-0.25 * updot + 0.5 * ut * th1 + 0.375 * c4 * th2);
      // Along the chord normal cos θ n̂ − sin θ ĉ (small angles: n̂ − θ ĉ), as the rigid rotor.
      const double nz = ao.small_angles ? 1.0 : std::cos(theta);
      const double nx = ao.small_angles ? theta : std::sin(theta);
      fz += Lnc * nz;
      fx += Lnc * nx;
      m_qc += Mnc;
      // M_a = −∂(Q/Ω²)/∂q'' (Eq. A8): U_P' ∋ w_m/R q_m'', θ'' ∋ φ_m q_m'', so ∂L_nc/∂q_m'' =
      // ma(−w_m/R + (c/4R) φ_m), ∂M_nc/∂q_m'' = ma c(w_m/4R − (3c/32R) φ_m); a unit L_nc does
      // the virtual work p_l = −(n_z w_r + n_x v_r) u_l + n_x v_l + n_z w_l + e_d n_z φ_l on
      // mode l (A4 with F_z = n_z L, F_x = n_x L, M_ea ∋ e_d F_z), a unit M_nc φ_l. Hence
      // M_a = −Σ dr/Ω² [p (∂L/∂q'')ᵀ + φ (∂M/∂q'')ᵀ] = −(Xwᵀ W + Xpᵀ Φ) over the stations.
      const double drs = ws[is] * R / (Om * Om);
      const double kw = -ma / R, kp = ma * c4, mw = 0.25 * ma * ch / R, mp = -0.375 * ma * ch * c4;
      const double pu = -(nz * dw(i) + nx * dv(i)), pe = B.ac_offset_m(i) * nz;
      for (int l = 0; l < nm; ++l) {
        const double pl =
            drs * (pu * B.u(i, l) + nx * B.v(i, l) + nz * B.w(i, l) + pe * B.phi(i, l));
        const double fl = drs * B.phi(i, l);
        nc_xw(i, l) = kw * pl + mw * fl;
        nc_xp(i, l) = kp * pl + mp * fl;
      }
    }
    // Moment about the elastic axis: quarter-chord moment plus the normal force at e_d.
    const double m_ea = m_qc + B.ac_offset_m(i) * fz;
    if (airloads != nullptr) airloads->row(i) << fz, fx, fr, m_ea;
    // Section triad to first order in the slopes: ŝ = (1, −v_r, w_r), ĉ = (v_r, 1, 0),
    // n̂ = (−w_r, 0, 1) (the rotor's small-angle triad with β → w_r, ζ → v_r).
    const Vec3 s_hat{1.0, -dv(i), dw(i)};
    const Vec3 f{-fz * dw(i) - fx * dv(i) + fr, -fx - fr * dv(i), fz + fr * dw(i)};
    const double dr = ws[is] * R;
    // Generalized force Q_k = ∫ f·(u_k, −v_k, w_k) + M_ea φ_k dr (virtual work).
    for (int m = 0; m < nm; ++m)
      out.generalized_force(m) +=
          dr * (f.x * B.u(i, m) - f.y * B.v(i, m) + f.z * B.w(i, m) + m_ea * B.phi(i, m));
    const Vec3 p{x * R + u(i), -v(i), w(i)};
    const Vec3 pxf = cross(p, f);
    F.x += f.x * dr, F.y += f.y * dr, F.z += f.z * dr;
    M.x += (pxf.x + m_ea * s_hat.x) * dr;
    M.y += (pxf.y + m_ea * s_hat.y) * dr;
    M.z += (pxf.z + m_ea * s_hat.z) * dr;
    out.thrust_N += f.z * dr;
    // Power on the moving blade: f·(Ω ẑ × p + ṗ) + M_ea ŝ·(Ω ẑ) + M_ea φ̇.
    const Vec3 vel{Om * (-p.y + ud(i)), Om * (p.x - vd(i)), Om * wd(i)};
    out.aerodynamic_power_W += dr * (dot(f, vel) + m_ea * Om * (s_hat.z + phd(i)));
  }
  out.generalized_force /= Om * Om;
  if (nc)
    out.apparent_mass =
        -(nc_xw.transpose().lazyProduct(B.w) + nc_xp.transpose().lazyProduct(B.phi));

  if (qdd != nullptr) {
    // Inertial loads (force summation, notes 002 §1.8): −m a at the section c.g. with
    // a = Ω²[p'' + 2 ẑ × p' + ẑ × (ẑ × p)] (rotating frame), moment p × (−m a); rotary inertia
    // −I_cg Ω² φ'' and the propeller moment −Ω² (I_η − I_ζ) sin(θ+φ) cos(θ+φ) about r̂.
    const Eigen::VectorXd px = B.g_px * q, py = B.g_py * q, pz = B.g_pz * q, gph = B.g_phi * q;
    const Eigen::VectorXd pxd = B.g_px * qd, pyd = B.g_py * qd;
    const Eigen::VectorXd pxa = B.g_px * *qdd, pya = B.g_py * *qdd, pza = B.g_pz * *qdd,
                          pha = B.g_phi * *qdd;
    const double Om2 = Om * Om;
    const bool fs = rotor.spec().foreshortening;
    // With inertial_forcing (Eq. A10): the control pitch θ_c in the propeller moment, θ_c'' in
    // the pitch inertia.
    const ControlPitch tc = rotor.spec().inertial_forcing ? control_pitch(c, psi) : ControlPitch{};
    for (int g = 0; g < static_cast<int>(B.g_radius_m.size()); ++g) {
      // Foreshortening (when on): u_F = −½ qᵀSq, u_F' = −qᵀSq', u_F'' = −qᵀSq'' − q'ᵀSq'.
      double uf = 0.0, ufd = 0.0, ufa = 0.0;
      if (fs) {
        const Eigen::MatrixXd& S = B.g_foreshortening[static_cast<std::size_t>(g)];
        const Eigen::VectorXd Sq = S * q;
        uf = -0.5 * q.dot(Sq);
        ufd = -Sq.dot(qd);
        ufa = -Sq.dot(*qdd) - qd.dot(S * qd);
      }
      const Vec3 p{B.g_radius_m(g) + px(g) + uf, B.g_cg_lead_m(g) + py(g), B.g_cg_up_m(g) + pz(g)};
      const Vec3 a{Om2 * (pxa(g) + ufa - 2.0 * pyd(g) - p.x),
                   Om2 * (pya(g) + 2.0 * (pxd(g) + ufd) - p.y), Om2 * pza(g)};
      const double mdr = B.g_mass_kg_m(g) * B.g_weight_m(g);
      const Vec3 f{-mdr * a.x, -mdr * a.y, -mdr * a.z};
      const Vec3 pxf = cross(p, f);
      const double al = B.g_pitch_rad(g) + tc.theta + gph(g);
      const double mx = -B.g_weight_m(g) * Om2 *
                        (B.g_inertia_cg_kg_m(g) * (pha(g) + tc.accel) +
                         B.g_propeller_kg_m(g) * std::sin(al) * std::cos(al));
      F.x += f.x, F.y += f.y, F.z += f.z;
      M.x += pxf.x + mx, M.y += pxf.y, M.z += pxf.z;
    }
  }
  if (rotor.spec().root_moments == RootMoments::kHingeReaction &&
      B.root.type == blade::BeamRootType::kArticulated) {
    // Moment about the hinge point (e, 0, 0), decomposed on the first-order root triad
    // (ŝ, ĉ, n̂) by solving B m = M (rotor/response.cpp root_loads); the hinge axes the modes
    // carry transmit the spring/damper moments of the beam root energy
    // ½K_β w'² + ½K_ζ v'² + ½K_φ(φ + K_Pβ w')² and the damper C_ζ v̇' (blade on hub:
    // −∂V/∂w' about ĉ, −∂V/∂v' about n̂, +∂V/∂φ about ŝ, as the rigid rotor's signs).
    const double e = B.root_radius_m;
    const Vec3 Mh{M.x, M.y + e * F.z, M.z - e * F.y};
    const double ws_r = B.root_flap_slope.dot(q), vs_r = B.root_lag_slope.dot(q),
                 ph_r = B.root_twist.dot(q), vsd_r = B.root_lag_slope.dot(qd);
    Eigen::Matrix3d T;
    T << 1.0, vs_r, -ws_r, -vs_r, 1.0, 0.0, ws_r, 0.0, 1.0;
    Eigen::Vector3d m = T.partialPivLu().solve(Eigen::Vector3d(Mh.x, Mh.y, Mh.z));
    const blade::BeamRoot& rt = B.root;
    const double link = rt.pitch_spring_Nm_rad * (ph_r + rt.pitch_flap_coupling * ws_r);
    if (B.carries_pitch) m(0) = link;
    if (B.carries_flap) m(1) = -(rt.flap_spring_Nm_rad * ws_r + rt.pitch_flap_coupling * link);
    if (B.carries_lag) m(2) = -(rt.lag_spring_Nm_rad * vs_r + rt.lag_damper_Nms_rad * Om * vsd_r);
    const Eigen::Vector3d mh = T * m;
    M = {mh(0), mh(1) - e * F.z, mh(2) + e * F.y};
  }
  out.root = {F.x, F.y, F.z, M.x, M.y, M.z};
  return out;
}

}  // namespace

Eigen::VectorXd undeformed_inertial_forcing(const ModalBlade& B, const rotor::Controls& controls,
                                            double psi) {
  // Eq. A10a (/ Ω²): m_x0 = −I_cg θ_c'' − (I_η − I_ζ) ½ sin 2(θ_s + θ_c) on φ_k, the moments the
  // root loads' m_x (§3) hold at q = 0 with the control pitch; ½ sin 2(θ_s + θ_c) = ½ sin 2θ_s
  // cos 2θ_c + ½ cos 2θ_s sin 2θ_c, with the span integrals precomputed (ModalBlade).
  const ControlPitch tc = control_pitch(controls, psi);
  return -(B.propeller_forcing_sin * std::cos(2.0 * tc.theta) +
           B.propeller_forcing_cos * std::sin(2.0 * tc.theta) + B.pitch_inertia * tc.accel);
}

namespace {

// q'' of the modal equations (A1) into `qdd`: the explicit right-hand side, then, with
// noncirculatory airloads, (I + M_a) q'' = rhs (Eq. A9).
void accelerations(const ElasticRotor& rotor, int k, const FlowState& flow, double psi,
                   const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                   Eigen::Ref<Eigen::VectorXd> qdd) {
  const ModalBlade& B = rotor.blade(k);
  const BladeAzimuthLoads l = azimuth_loads(rotor, k, flow, psi, q, qd, nullptr, nullptr, nullptr);
  // q'' = Q/Ω² − (C/Ω) q' − 2 G q' − ν² q (mass-normalised modes).
  qdd = l.generalized_force - B.damping * qd - 2.0 * B.coriolis * qd - B.stiffness * q;
  if (rotor.spec().foreshortening) qdd += foreshortening_coriolis(B, q, qd);
  if (rotor.spec().inertial_forcing) {
    qdd += undeformed_inertial_forcing(B, flow.controls, psi) + B.offset_forcing;
    // (I + ΔM) q'' = rhs (Eq. A10b), with the apparent mass when on (A9).
    if (rotor.spec().rotor.aero.noncirculatory)
      qdd = (B.mass + l.apparent_mass).partialPivLu().solve(Eigen::VectorXd(qdd));
    else
      qdd = B.mass_inverse * Eigen::VectorXd(qdd);
  } else if (rotor.spec().rotor.aero.noncirculatory) {
    const int n = B.mode_count();
    const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n) + l.apparent_mass;
    qdd = A.partialPivLu().solve(Eigen::VectorXd(qdd));
  }
}

}  // namespace

BladeAzimuthLoads blade_azimuth_loads(const ElasticRotor& rotor, int k, const FlowState& flow,
                                      double psi, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& qd, const Eigen::VectorXd* qdd,
                                      Eigen::MatrixXd* airloads) {
  if (qdd == nullptr && rotor.spec().rotor.aero.noncirculatory) {
    // The apparent-mass airloads need q'': the one of the modal equations.
    const Eigen::VectorXd a = modal_accelerations(rotor, k, flow, psi, q, qd);
    return azimuth_loads(rotor, k, flow, psi, q, qd, nullptr, &a, airloads);
  }
  return azimuth_loads(rotor, k, flow, psi, q, qd, qdd, qdd, airloads);
}

Eigen::VectorXd modal_accelerations(const ElasticRotor& rotor, int k, const FlowState& flow,
                                    double psi_blade_rad, const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& qd) {
  const int n = rotor.blade(k).mode_count();
  if (q.size() != n || qd.size() != n)
    bad("q", "modal displacements and rates of size " + std::to_string(n));
  Eigen::VectorXd qdd(n);
  accelerations(rotor, k, flow, psi_blade_rad, q, qd, qdd);
  return qdd;
}

ElasticBladeSystem::ElasticBladeSystem(const ElasticRotor& rotor, int blade, const FlowState& flow)
    : rotor_(&rotor), blade_(blade), flow_(flow) {
  (void)rotor.blade(blade);  // validates the index
  offset_ = kTwoPi * blade / rotor.num_blades();
}

int ElasticBladeSystem::state_dimension() const {
  return 2 * rotor_->blade(blade_).mode_count();
}

void ElasticBladeSystem::derivative(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                                    Eigen::Ref<Eigen::VectorXd> xdot) const {
  const ModalBlade& B = rotor_->blade(blade_);
  const int n = B.mode_count();
  const Eigen::VectorXd q = x.head(n), qd = x.tail(n);
  xdot.head(n) = qd;
  accelerations(*rotor_, blade_, flow_, psi + offset_, q, qd, xdot.tail(n));
}

Eigen::VectorXd foreshortening_coriolis(const ModalBlade& B, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& qd) {
  // Coriolis force −2mΩ ẑ × ṗ with the foreshortened radial position p_x = r + P_x q + u_F,
  // ∂p_x/∂q_k = P_x,k − (Sq)_k, ṗ_x ∋ u_F' = −qᵀSq': beyond the linear 2G q' the generalized
  // force / Ω² is N_k = −∫ m [2 (Sq)_k p_y' − 2 P_y,k qᵀSq'] dr. It does no work (q'ᵀN = 0).
  const int n = B.mode_count();
  Eigen::VectorXd N = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd pyd = B.g_py * qd;
  for (int g = 0; g < static_cast<int>(B.g_radius_m.size()); ++g) {
    const Eigen::MatrixXd& S = B.g_foreshortening[static_cast<std::size_t>(g)];
    const Eigen::VectorXd Sq = S * q;
    const double mdr = B.g_mass_kg_m(g) * B.g_weight_m(g);
    const double ufd = Sq.dot(qd);  // −u_F'
    N -= 2.0 * mdr * (Sq * pyd(g) - B.g_py.row(g).transpose() * ufd);
  }
  return N;
}

ElasticRotorSystem::ElasticRotorSystem(const ElasticRotor& rotor, const FlowState& flow) {
  for (int k = 0; k < rotor.num_blades(); ++k) {
    blades_.emplace_back(rotor, k, flow);
    offsets_.push_back(dimension_);
    dimension_ += blades_.back().state_dimension();
  }
}

void ElasticRotorSystem::derivative(double psi, const Eigen::Ref<const Eigen::VectorXd>& x,
                                    Eigen::Ref<Eigen::VectorXd> xdot) const {
  for (std::size_t k = 0; k < blades_.size(); ++k) {
    const int n = blades_[k].state_dimension();
    blades_[k].derivative(psi, x.segment(offsets_[k], n), xdot.segment(offsets_[k], n));
  }
}

blade::BeamBlade dimensional_beam(const blade::BeamBlade& nd, double m0, double Om, double R) {
  if (!(m0 > 0.0) || !(Om > 0.0) || !(R > 0.0) || !std::isfinite(m0 * Om * R))
    bad("structure", "positive, finite m0, Ω and R to scale a nondimensional beam");
  blade::BeamBlade b = nd;
  const double fk = m0 * Om * Om * R * R * R * R;  // stiffness basis m0Ω²R⁴
  b.root_radius_m *= R;
  for (auto& s : b.elements) {
    s.length_m *= R;
    s.mass_kg_m *= m0;
    if (s.centrifugal_mass_kg_m >= 0.0) s.centrifugal_mass_kg_m *= m0;
    s.ei_flap_Nm2 *= fk;
    s.ei_lag_Nm2 *= fk;
    s.gj_Nm2 *= fk;
    s.ea_N *= m0 * Om * Om * R * R;
    s.cg_offset_m *= R;
    s.km1_m *= R;
    s.km2_m *= R;
    s.tension_axis_offset_m *= R;
    s.ac_offset_m *= R;
  }
  b.root.flap_spring_Nm_rad *= m0 * Om * Om * R * R * R;
  b.root.lag_spring_Nm_rad *= m0 * Om * Om * R * R * R;
  b.root.pitch_spring_Nm_rad *= m0 * Om * Om * R * R * R;
  b.root.lag_damper_Nms_rad *= m0 * Om * R * R * R;
  for (auto& k : b.kinks) k.radius_m *= R;
  return b;
}

}  // namespace rotordyn::aeroelastic
