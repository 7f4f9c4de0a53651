// Validation of the spanwise moments by force summation (issue 6 deliverable 5;
// docs/theory/aeroelastic-rotor.md, "Spanwise moments").
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "aero_test_util.hpp"
#include "rotordyn/aeroelastic/gazelle.hpp"
#include "rotordyn/aeroelastic/response.hpp"
#include "rotordyn/aeroelastic/spanwise_loads.hpp"
#include "rotordyn/blade/beam_element.hpp"
#include "rotordyn/blade/beam_modes.hpp"
#include "rotordyn/core/error.hpp"

namespace rotordyn::aeroelastic {
namespace {

using test::kDeg;

double max_abs(const Eigen::MatrixXd& m) {
  return m.cwiseAbs().maxCoeff();
}

ElasticRotorResponse gazelle_response(const ElasticRotor& r, double mu) {
  const ElasticRotorResponse s =
      solve_elastic_response(r, test::gazelle_flight(r, mu), test::gazelle_controls);
  EXPECT_TRUE(s.converged) << s.message;
  return s;
}

// (1) Consistency of two force summations: with SpanwiseKinematics::kRootLoads the sectional
// moments at the beam root are the response's root loads (moments about the rotor centre,
// RootMoments::kIntegrated) moved to the hinge point (e, 0, 0), M_e = M_0 − e x̂ × F, and
// resolved on the root triad ŝ = (1, −v'_r, w'_r), ĉ = (v'_r, 1, 0), n̂ = (−w'_r, 0, 1); at the
// tip nothing is outboard (Johnson, Helicopter Theory §16.2: the force-summation integrals run
// from r to R). The articulated flap hinge transmits no flap moment (Johnson §9.2): the linear
// force summation, consistent with the modal equations, gives that to the modal truncation.
TEST(SpanwiseMoments, RootEqualsTransferredRootLoadsAndTipVanishes) {
  const ElasticRotor r(gazelle_elastic_rotor_spec());
  const ElasticRotorResponse s = gazelle_response(r, 0.2);
  const ModalBlade& B = r.blade(0);
  const double R = r.rotor().radius_m(), e = B.root_radius_m;
  const std::vector<double> x{e / R, 0.5, 1.0};
  const rotor::OperatingPoint op = test::gazelle_flight(r, 0.2);
  const SpanwiseMoments m =
      spanwise_moments(r, op, test::gazelle_controls, s, 0, x, {SpanwiseKinematics::kRootLoads});
  ASSERT_EQ(m.flap_Nm.rows(), 3);
  ASSERT_EQ(m.flap_Nm.cols(), static_cast<int>(s.psi_rad.size()));
  double d_root = 0.0, scale = 0.0;
  for (int j = 0; j < m.flap_Nm.cols(); ++j) {
    const rotor::BladeRootLoads& L = s.blades[0].root[static_cast<std::size_t>(j)];
    const double Mx = L.Mx_Nm, My = L.My_Nm + e * L.Fz_N, Mz = L.Mz_Nm - e * L.Fy_N;
    const Eigen::VectorXd q = s.blades[0].q.col(j);
    const double ws = B.root_flap_slope.dot(q), vs = B.root_lag_slope.dot(q);
    scale = std::max({scale, std::abs(Mx), std::abs(My), std::abs(Mz)});
    d_root = std::max({d_root, std::abs(m.torsion_Nm(0, j) - (Mx - vs * My + ws * Mz)),
                       std::abs(m.flap_Nm(0, j) - (vs * Mx + My)),
                       std::abs(m.lag_Nm(0, j) - (-ws * Mx + Mz))});
  }
  std::printf("root vs transferred root loads: %.3e of the largest root moment %.1f N m\n",
              d_root / scale, scale);
  EXPECT_LT(d_root, 1e-10 * scale);
  const SpanwiseMoments lin = spanwise_moments(r, op, test::gazelle_controls, s, 0, x);
  for (const SpanwiseMoments* k : {&m, &lin}) {
    EXPECT_LT(max_abs(k->flap_Nm.row(2)), 1e-12 * scale);
    EXPECT_LT(max_abs(k->lag_Nm.row(2)), 1e-12 * scale);
    EXPECT_LT(max_abs(k->torsion_Nm.row(2)), 1e-12 * scale);
  }
  const double hinge = max_abs(lin.flap_Nm.row(0)), mid = max_abs(lin.flap_Nm.row(1));
  std::printf("flap at the hinge: linear %.1f N m (root-load kinematics %.1f), mid-span %.1f\n",
              hinge, max_abs(m.flap_Nm.row(0)), mid);
  EXPECT_LT(hinge, 0.5 * mid);
}

// (2) Closed form: a uniform, very stiff articulated blade in hover with prescribed uniform
// inflow, linear airfoil, small-angle sections (F_z = ½ρ(ΩR)²c a (x²θ − xλ), F_x = F_z λ/x +
// ½ρ(ΩR)²c c_d0 x²; Johnson, Helicopter Theory §5.2 / Bramwell §2). Rigid flap β from the
// hinge-moment balance ∫(ρ−e)F_z dρ = β ∫ mΩ²ρ(ρ−e) dρ (Johnson §9.2, ν² = 1 + 3e/(2(R−e))),
// then with w = (ρ−e)β the linear sectional moments about the axis at r (Johnson §16.2):
//   M_flap(r) = ∫_r^R (ρ−r)[β mΩ²ρ − F_z] dρ,   M_lag(r) = −∫_r^R (ρ−r) F_x dρ,
// so that M_flap(e) = 0 at the hinge.
// Largest deviation from the closed form (flap, lag), relative to the largest closed-form value,
// with `stations` Gauss stations for the airloads.
std::array<double, 2> hover_closed_form_error(int stations) {
  ElasticRotorSpec sp;
  sp.rotor = test::uniform_rotor_spec();
  sp.rotor.inflow_model = rotor::InflowModel::kPrescribed;
  const double lam = 0.05;
  sp.rotor.prescribed_lambda_i = lam;
  BladeStructureSpec b;
  b.beam = test::uniform_beam(1e4);
  b.modes.kind = blade::ModeSelectionRule::Kind::kByType;
  b.modes.per_type = {1, 0, 0, 0};
  sp.blades = {b};
  sp.foreshortening = false;
  sp.rotor.aero.radial_stations = stations;
  const ElasticRotor r(sp);
  const rotor::OperatingPoint op = test::forward_flight(0.0, 0.0);
  const rotor::Controls c{8.0 * kDeg, 0.0, 0.0};
  const ElasticRotorResponse s = solve_elastic_response(r, op, c);
  EXPECT_TRUE(s.converged) << s.message;
  const std::vector<double> x{0.05, 0.2, 0.4, 0.6, 0.8, 0.95};
  const SpanwiseMoments m = spanwise_moments(r, op, c, s, 0, x);

  const double R = 5.0, Om = 40.0, e = 0.25, mass = 10.0, chord = 0.3, a = 5.7, cd0 = 0.01;
  const double rc = 0.5, tw = -8.0 * kDeg, rho = 1.225, q0 = 0.5 * rho * Om * Om * R * R * chord;
  auto fz = [&](double p) {
    const double xx = p / R, th = c.theta0_rad + tw * (xx - 0.75);
    return p < rc ? 0.0 : q0 * a * (xx * xx * th - xx * lam);
  };
  auto fx = [&](double p) {
    return p < rc ? 0.0 : fz(p) * lam / (p / R) + q0 * cd0 * p * p / (R * R);
  };
  auto integral = [](auto g, double lo, double hi) {  // composite Simpson, 4000 panels
    const int n = 4000;
    const double h = (hi - lo) / n;
    double sum = g(lo) + g(hi);
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * g(lo + i * h);
    return sum * h / 3.0;
  };
  const double beta = integral([&](double p) { return (p - e) * fz(p); }, e, R) /
                      (mass * Om * Om * (std::pow(R, 3) / 3 - e * R * R / 2 + std::pow(e, 3) / 6));
  std::printf("beta0 closed form %.6f, elastic tip %.6f\n", beta, s.blades[0].beta0_rad);
  EXPECT_NEAR(s.blades[0].beta0_rad, beta, 1e-3 * beta);
  double dflap = 0.0, dlag = 0.0, sflap = 0.0, slag = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double ri = std::max(x[i] * R, e);
    const double flap =
        integral([&](double p) { return (p - ri) * (beta * mass * Om * Om * p - fz(p)); }, ri, R);
    const double lag = -integral([&](double p) { return (p - ri) * fx(p); }, ri, R);
    const int ii = static_cast<int>(i);
    dflap = std::max(dflap, max_abs((m.flap_Nm.row(ii).array() - flap).matrix()));
    dlag = std::max(dlag, max_abs((m.lag_Nm.row(ii).array() - lag).matrix()));
    sflap = std::max(sflap, std::abs(flap));
    slag = std::max(slag, std::abs(lag));
  }
  std::printf("%d stations, closed form: flap %.3e lag %.3e of the largest\n", stations,
              dflap / sflap, dlag / slag);
  return {dflap / sflap, dlag / slag};
}

TEST(SpanwiseMoments, StiffBladeInHoverMatchesTheRigidBladeClosedForm) {
  // The airloads are known at the rotor's stations only: a strip cut by the station is taken at
  // its constant load, so the error is O(h²) in the strip width h (4x smaller at 2x stations).
  const std::array<double, 2> coarse = hover_closed_form_error(24);
  const std::array<double, 2> fine = hover_closed_form_error(96);
  EXPECT_LT(coarse[0], 1e-2);
  EXPECT_LT(coarse[1], 1e-3);
  EXPECT_LT(fine[0], coarse[0] / 8.0);
  EXPECT_LT(fine[1], 3e-4);
}

// Element-local mode shapes (15 × n) of element e, the beam's DOF map (beam_element.hpp).
Eigen::MatrixXd element_shapes(const ModalBlade& B, int ne, int e) {
  Eigen::MatrixXd L(blade::kBeamElementDofs, B.mode_count());
  for (int k = 0; k < B.mode_count(); ++k)
    for (int i = 0; i < blade::kBeamElementDofs; ++i) {
      const int dof = i < blade::kBeamNodeDofs
                          ? blade::beam_node_dof(e, static_cast<blade::BeamNodeDof>(i))
                      : i < 2 * blade::kBeamNodeDofs
                          ? blade::beam_node_dof(e + 1, static_cast<blade::BeamNodeDof>(i - 6))
                          : blade::beam_interior_dof(ne, e, i - 12);
      L(i, k) = B.modes[static_cast<std::size_t>(k)].shape(dof);
    }
  return L;
}

// (3) Force summation against the deflection (curvature) method: the beam's bending and torsion
// moments from its strain energy (beam_element.cpp: pitch-rotated EI, GJ) at a station,
//   M_flap = −(EI_ww w'' + EI_vw v_L''),  M_lag = EI_vv v_L'' + EI_vw w'',  M_tor = GJ φ'
// (v_L = −v lead-positive). Bielawa, Rotary Wing Structural Dynamics and Aeroelasticity §6 /
// Johnson §16.2: the two agree as the modes converge, force summation converging faster. The
// azimuthal variation is compared, and the mean lag moments against the steady centrifugal
// load of the c.g. offset, mΩ² e_g (lead force) and mΩ²r at e_g (the Gazelle's structural pitch
// is 0), whose lag moment about the axis at r is −r ∫_r^R mΩ² e_g dρ: with the offset forcing of
// Eq. A10b the response carries it, so the two mean lag moments agree to a small part of it
// (measured 1.1 % at 0.5R, 16 % at 0.7R with 8/6/4 modes; without A10b the whole of it, 0.4 %
// and 4 % from 1: the modal response had no steady lag load).
struct CurvatureAgreement {
  std::array<double, 3> oscillatory{};  // max |FS − curvature| / max |curvature|, mean removed
  double lag_mean_ratio = 0.0;          // (mean FS − mean curvature) / steady c.g. moment
};
CurvatureAgreement curvature_agreement(std::array<int, 3> modes, double x) {
  ElasticRotorSpec sp = gazelle_elastic_rotor_spec();
  sp.blades[0].modes.per_type = {modes[0], modes[1], modes[2], 0};
  const ElasticRotor r(sp);
  const ElasticRotorResponse s = gazelle_response(r, 0.09);
  const ModalBlade& B = r.blade(0);
  const blade::BeamBlade& beam = r.spec().blades[0].beam;
  const double R = r.rotor().radius_m(), Om = r.rotor().omega_rad_s();
  const int ne = static_cast<int>(beam.elements.size());
  const SpanwiseMoments m =
      spanwise_moments(r, test::gazelle_flight(r, 0.09), test::gazelle_controls, s, 0, {x});
  double rin = beam.root_radius_m, steady_lag = 0.0;
  int e = 0;
  while (e < ne - 1 && rin + beam.elements[static_cast<std::size_t>(e)].length_m < x * R)
    rin += beam.elements[static_cast<std::size_t>(e++)].length_m;
  double ra = beam.root_radius_m;
  for (const blade::BeamSection& se : beam.elements) {
    const double lo = std::max(ra, x * R), rb = ra + se.length_m;
    if (rb > lo)
      steady_lag -=
          x * R * se.mass_kg_m * Om * Om * se.cg_offset_m * std::cos(se.pitch_rad) * (rb - lo);
    ra = rb;
  }
  const blade::BeamSection& sec = beam.elements[static_cast<std::size_t>(e)];
  const blade::BeamShapeRows rows =
      blade::beam_shape_rows((x * R - rin) / sec.length_m, sec.length_m);
  const Eigen::MatrixXd L = element_shapes(B, ne, e);
  const double cs = std::cos(sec.pitch_rad), sn = std::sin(sec.pitch_rad);
  const double ei_vv = sec.ei_lag_Nm2 * cs * cs + sec.ei_flap_Nm2 * sn * sn;
  const double ei_ww = sec.ei_flap_Nm2 * cs * cs + sec.ei_lag_Nm2 * sn * sn;
  const double ei_vw = (sec.ei_lag_Nm2 - sec.ei_flap_Nm2) * sn * cs;
  const Eigen::RowVectorXd wpp = rows.ddw * L * s.blades[0].q,
                           vpp = -(rows.ddv * L) * s.blades[0].q,
                           php = rows.dphi * L * s.blades[0].q;
  const std::array<Eigen::RowVectorXd, 3> curv{Eigen::RowVectorXd(-(ei_ww * wpp + ei_vw * vpp)),
                                               Eigen::RowVectorXd(ei_vv * vpp + ei_vw * wpp),
                                               Eigen::RowVectorXd(sec.gj_Nm2 * php)};
  const std::array<Eigen::RowVectorXd, 3> fs{m.flap_Nm.row(0), m.lag_Nm.row(0),
                                             m.torsion_Nm.row(0)};
  auto osc = [](const Eigen::RowVectorXd& v) { return Eigen::RowVectorXd(v.array() - v.mean()); };
  CurvatureAgreement out;
  for (std::size_t c = 0; c < 3; ++c)
    out.oscillatory[c] = max_abs(osc(fs[c]) - osc(curv[c])) / max_abs(osc(curv[c]));
  out.lag_mean_ratio = (fs[1].mean() - curv[1].mean()) / steady_lag;
  std::printf(
      "modes %d/%d/%d r/R %.2f: FS vs curvature (oscillatory) flap %.3f lag %.3f "
      "torsion %.3f; lag mean difference / steady c.g. moment %.4f\n",
      modes[0], modes[1], modes[2], x, out.oscillatory[0], out.oscillatory[1], out.oscillatory[2],
      out.lag_mean_ratio);
  return out;
}

TEST(SpanwiseMoments, ForceSummationMatchesCurvatureMethodAsModesConverge) {
  const CurvatureAgreement deck = curvature_agreement({2, 2, 1}, 0.5);  // seed 002 deck modes
  for (double x : {0.5, 0.7}) {
    const CurvatureAgreement many = curvature_agreement({8, 6, 4}, x);
    EXPECT_LT(many.oscillatory[0], 0.25);
    EXPECT_LT(many.oscillatory[1], 0.1);
    EXPECT_LT(many.oscillatory[2], 0.15);
    EXPECT_LT(std::abs(many.lag_mean_ratio), 0.2);
    if (x == 0.5) {
      for (std::size_t c = 0; c < 3; ++c) EXPECT_LT(many.oscillatory[c], deck.oscillatory[c]);
    }
  }
}

// (4) Seed 002 Damage 2 (outboard 20 % of blade 0: EI, GJ, mass × 0.5 and the Table 3
// aerodynamic deficiency, line 219): the damaged blade's moments differ from the undamaged
// blades', while the two undamaged blades of the same rotor, at fixed inflow (no coupling
// through λ_i), have the same moments in their own azimuth ψ_k = ψ + 2πk/N (to the
// time-FEM discretisation: the time elements sit at different own azimuths of blades 1 and 2).
TEST(SpanwiseMoments, DamagedBladeDiffersWhileUndamagedBladesAgree) {
  GazelleRotorOptions g;
  g.damage_outboard_fraction = 0.2;
  ElasticRotorSpec sp = gazelle_elastic_rotor_spec(g);
  sp.rotor.inflow_model = rotor::InflowModel::kPrescribed;
  sp.rotor.prescribed_lambda_i = 0.01;
  const ElasticRotor r(sp);
  const ElasticRotorResponse s = gazelle_response(r, 0.09);
  const rotor::OperatingPoint op = test::gazelle_flight(r, 0.09);
  const std::vector<double> x{0.3, 0.6, 0.85};
  const SpanwiseMoments m0 = spanwise_moments(r, op, test::gazelle_controls, s, 0, x);
  const SpanwiseMoments m1 = spanwise_moments(r, op, test::gazelle_controls, s, 1, x);
  const SpanwiseMoments m2 = spanwise_moments(r, op, test::gazelle_controls, s, 2, x);
  const int M = static_cast<int>(s.psi_rad.size()), shift = M / 3;
  EXPECT_NEAR(m1.blade_azimuth_offset_rad, 2.0 * std::numbers::pi / 3.0, 1e-15);
  for (int i = 0; i < 3; ++i) {
    double d12 = 0.0, d01 = 0.0;
    const double sc = max_abs(m1.flap_Nm.row(i)), sl = max_abs(m1.lag_Nm.row(i)),
                 st = max_abs(m1.torsion_Nm.row(i));
    for (int j = 0; j < M; ++j) {
      // blade 1 at reference ψ_j is at its own ψ_j + 120°, blade 2 at ψ_{j−M/3} + 240°: equal.
      const int j2 = (j - shift + M) % M;
      d12 = std::max({d12, std::abs(m1.flap_Nm(i, j) - m2.flap_Nm(i, j2)) / sc,
                      std::abs(m1.lag_Nm(i, j) - m2.lag_Nm(i, j2)) / sl,
                      std::abs(m1.torsion_Nm(i, j) - m2.torsion_Nm(i, j2)) / st});
      // blade 0 at reference ψ_{j+M/3} is at the same own azimuth as blade 1 at ψ_j.
      const int j0 = (j + shift) % M;
      d01 = std::max({d01, std::abs(m0.flap_Nm(i, j0) - m1.flap_Nm(i, j)) / sc,
                      std::abs(m0.lag_Nm(i, j0) - m1.lag_Nm(i, j)) / sl});
    }
    std::printf("r/R %.2f: undamaged blades 1 vs 2 %.2e, damaged 0 vs 1 %.3f (of max)\n", x[i], d12,
                d01);
    EXPECT_LT(d12, 1e-4);
    EXPECT_GT(d01, 0.05);
  }
}

TEST(SpanwiseMoments, BadInputIsRejected) {
  const ElasticRotor r(gazelle_elastic_rotor_spec());
  const rotor::OperatingPoint op = test::gazelle_flight(r, 0.09);
  const ElasticRotorResponse s = gazelle_response(r, 0.09);
  const rotor::Controls& c = test::gazelle_controls;
  auto expect_key = [&](auto f, const std::string& key) {
    try {
      f();
      ADD_FAILURE() << "no InputError for " << key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().key_path, key) << e.what();
      EXPECT_FALSE(e.detail().empty());
    }
  };
  expect_key([&] { spanwise_moments(r, op, c, s, 3, {0.5}); }, "blade");
  expect_key([&] { spanwise_moments(r, op, c, s, -1, {0.5}); }, "blade");
  expect_key([&] { spanwise_moments(r, op, c, s, 0, {}); }, "r_over_R");
  expect_key([&] { spanwise_moments(r, op, c, s, 0, {0.01}); }, "r_over_R");  // inside the hub
  expect_key([&] { spanwise_moments(r, op, c, s, 0, {1.01}); }, "r_over_R");
  expect_key([&] { spanwise_moments(r, op, c, s, 0, {std::numeric_limits<double>::quiet_NaN()}); },
             "r_over_R");
  ElasticRotorResponse bad = s;
  bad.converged = false;
  expect_key([&] { spanwise_moments(r, op, c, bad, 0, {0.5}); }, "response");
  expect_key([&] { spanwise_moments(r, op, c, ElasticRotorResponse{}, 0, {0.5}); }, "response");
  bad = s;
  bad.blades[0].qdd.resize(0, 0);
  expect_key([&] { spanwise_moments(r, op, c, bad, 0, {0.5}); }, "response");
  // Nondimensional moments: by m0Ω²R³.
  const SpanwiseMoments m = spanwise_moments(r, op, c, s, 0, {0.5});
  const SpanwiseMoments n = nondimensional_spanwise_moments(r, m);
  const double basis = r.reference_mass_kg_m() * std::pow(r.rotor().omega_rad_s(), 2) *
                       std::pow(r.rotor().radius_m(), 3);
  EXPECT_NEAR(n.flap_Nm(0, 5) * basis, m.flap_Nm(0, 5), 1e-12 * std::abs(m.flap_Nm(0, 5)));
}

}  // namespace
}  // namespace rotordyn::aeroelastic
