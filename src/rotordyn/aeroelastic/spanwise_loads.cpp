// Spanwise moments by force summation (docs/theory/aeroelastic-rotor.md, "Spanwise moments",
// Eqs S1–S3): the loads of (A4)–(A5) integrated over the part of the blade outboard of each
// station, about the deflected elastic axis there.
#include "rotordyn/aeroelastic/spanwise_loads.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "rotordyn/aeroelastic/vec3.hpp"
#include "rotordyn/blade/beam_element.hpp"
#include "rotordyn/blade/beam_modes.hpp"
#include "rotordyn/blade/quadrature.hpp"
#include "rotordyn/core/error.hpp"

namespace rotordyn::aeroelastic {

namespace {

[[noreturn]] void bad(const std::string& key, const std::string& expected) {
  throw InputError({{}, 0, 0, key}, expected);
}

// Inertial quadrature point outboard of a station: c.g. displacement per mode, rotating frame
// (as ModalBlade's Gauss points, elastic_rotor.cpp).
struct InertialPoint {
  double radius_m = 0, weight_m = 0, mass_kg_m = 0, cg_lead_m = 0, cg_up_m = 0, pitch_rad = 0;
  double inertia_cg_kg_m = 0, propeller_kg_m = 0;
  Eigen::RowVectorXd px, py, pz, phi;
  Eigen::MatrixXd S;  // foreshortening tensor at the point
};
// Part of the aerodynamic strip of station i outboard of the cut, its length and arm radius.
struct AeroStrip {
  int station = 0;
  double length_m = 0, radius_m = 0;
};
struct Cut {
  double r_m = 0;
  Eigen::RowVectorXd u, v, w, dv, dw;  // elastic-axis shapes at the cut
  Eigen::MatrixXd S;
  std::vector<InertialPoint> points;
  std::vector<AeroStrip> strips;
};

using detail::cross;
using detail::dot;
using detail::Vec3;

std::vector<Cut> make_cuts(const ElasticRotor& rotor, int k, const std::vector<double>& xs_cut) {
  const rotor::RotorModel& rm = rotor.rotor();
  const double R = rm.radius_m();
  const ModalBlade& B = rotor.blade(k);
  const blade::BeamBlade& beam =
      rotor.spec().blades[rotor.identical_blades() ? 0 : static_cast<std::size_t>(k)].beam;
  const int ne = static_cast<int>(beam.elements.size()), nm = B.mode_count();
  const int ng = rotor.spec().structural_gauss_points;
  std::vector<double> r_in(static_cast<std::size_t>(ne));
  std::vector<Eigen::MatrixXd> L(static_cast<std::size_t>(ne));
  double r = beam.root_radius_m;
  for (int e = 0; e < ne; ++e) {
    r_in[static_cast<std::size_t>(e)] = r;
    r += beam.elements[static_cast<std::size_t>(e)].length_m;
    L[static_cast<std::size_t>(e)] = modal_element_shapes(B.modes, ne, e);
  }
  // Foreshortening S(r) = ∫_{r0}^{r} (w_l' w_m' + v_l' v_m') dρ (4-point Gauss, exact).
  const blade::Quadrature q4 = blade::gauss_legendre(4, 0.0, 1.0);
  auto slope_products = [&](int e, double a, double b) {
    const double l = beam.elements[static_cast<std::size_t>(e)].length_m;
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(nm, nm);
    for (int i = 0; i < 4; ++i) {
      const double s = a + (b - a) * q4.nodes[static_cast<std::size_t>(i)];
      const blade::BeamShapeRows rows = blade::beam_shape_rows(s, l);
      const Eigen::RowVectorXd dw = rows.dw * L[static_cast<std::size_t>(e)],
                               dv = rows.dv * L[static_cast<std::size_t>(e)];
      out += q4.weights[static_cast<std::size_t>(i)] * (b - a) * l *
             (dw.transpose() * dw + dv.transpose() * dv);
    }
    return out;
  };
  std::vector<Eigen::MatrixXd> cum(static_cast<std::size_t>(ne) + 1, Eigen::MatrixXd::Zero(nm, nm));
  for (int e = 0; e < ne; ++e)
    cum[static_cast<std::size_t>(e) + 1] =
        cum[static_cast<std::size_t>(e)] + slope_products(e, 0, 1);
  auto point = [&](int e, double s, double weight_m) {
    const blade::BeamSection& sec = beam.elements[static_cast<std::size_t>(e)];
    const Eigen::MatrixXd& Le = L[static_cast<std::size_t>(e)];
    const blade::BeamShapeRows rows = blade::beam_shape_rows(s, sec.length_m);
    const double th = sec.pitch_rad, eg = sec.cg_offset_m;
    InertialPoint p;
    p.radius_m = r_in[static_cast<std::size_t>(e)] + s * sec.length_m;
    p.weight_m = weight_m;
    p.mass_kg_m = sec.mass_kg_m;
    p.cg_lead_m = eg * std::cos(th);
    p.cg_up_m = eg * std::sin(th);
    p.pitch_rad = th;
    const double i_eta = sec.mass_kg_m * (sec.km2_m * sec.km2_m - eg * eg);
    const double i_zeta = sec.mass_kg_m * sec.km1_m * sec.km1_m;
    p.inertia_cg_kg_m = i_eta + i_zeta;
    p.propeller_kg_m = i_eta - i_zeta;
    const Eigen::RowVectorXd ph = rows.phi * Le;
    p.px = rows.u * Le;
    if (rotor.spec().inertial_forcing)  // Eq. A10b: radial c.g. motion of the section rotation
      p.px += eg * std::cos(th) * (rows.dv * Le) - eg * std::sin(th) * (rows.dw * Le);
    p.py = -(rows.v * Le) - eg * std::sin(th) * ph;
    p.pz = rows.w * Le + eg * std::cos(th) * ph;
    p.phi = ph;
    p.S = cum[static_cast<std::size_t>(e)] + slope_products(e, 0.0, s);
    return p;
  };

  const blade::Quadrature gq = blade::gauss_legendre(ng, 0.0, 1.0);
  const auto& xs = rm.station_r_over_R();
  const auto& ws = rm.station_weight();
  std::vector<Cut> cuts;
  for (double x : xs_cut) {
    Cut c;
    c.r_m = std::clamp(x * R, beam.root_radius_m, R);
    int ec = ne - 1;
    for (int e = 0; e < ne; ++e)
      if (c.r_m <=
          r_in[static_cast<std::size_t>(e)] + beam.elements[static_cast<std::size_t>(e)].length_m) {
        ec = e;
        break;
      }
    const double l = beam.elements[static_cast<std::size_t>(ec)].length_m;
    const double sc = std::clamp((c.r_m - r_in[static_cast<std::size_t>(ec)]) / l, 0.0, 1.0);
    const blade::BeamShapeRows rows = blade::beam_shape_rows(sc, l);
    const Eigen::MatrixXd& Le = L[static_cast<std::size_t>(ec)];
    c.u = rows.u * Le;
    c.v = rows.v * Le;
    c.w = rows.w * Le;
    c.dv = rows.dv * Le;
    c.dw = rows.dw * Le;
    c.S = cum[static_cast<std::size_t>(ec)] + slope_products(ec, 0.0, sc);
    // Inertial points: Gauss on the outboard part [sc, 1] of the cut element, then whole elements
    // (sc = 0 at the beam root: exactly ModalBlade's Gauss points).
    for (int e = ec; e < ne; ++e) {
      const double a = e == ec ? sc : 0.0;
      if (a >= 1.0) continue;
      const double le = beam.elements[static_cast<std::size_t>(e)].length_m;
      for (int g = 0; g < ng; ++g)
        c.points.push_back(point(e, a + (1.0 - a) * gq.nodes[static_cast<std::size_t>(g)],
                                 (1.0 - a) * le * gq.weights[static_cast<std::size_t>(g)]));
    }
    // Aerodynamic strips: station i carries [lo_i, lo_i + w_i], lo_0 = root cut-out (the edges
    // of rotor_model.cpp: Gauss weights or halfway between user stations). A whole strip acts
    // at its station (as the root loads), a cut strip at the middle of its outboard part.
    double lo = rotor.spec().rotor.root_cutout_m;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const double hi = lo + ws[i] * R;
      if (hi > c.r_m) {
        if (lo >= c.r_m)
          c.strips.push_back({static_cast<int>(i), ws[i] * R, xs[i] * R});
        else
          c.strips.push_back({static_cast<int>(i), hi - c.r_m, 0.5 * (c.r_m + hi)});
      }
      lo = hi;
    }
    cuts.push_back(std::move(c));
  }
  return cuts;
}

}  // namespace

SpanwiseMoments spanwise_moments(const ElasticRotor& rotor, const rotor::OperatingPoint& op,
                                 const rotor::Controls& controls,
                                 const ElasticRotorResponse& response, int blade,
                                 const std::vector<double>& r_over_R,
                                 const SpanwiseOptions& options) {
  const int N = rotor.num_blades();
  if (blade < 0 || blade >= N) bad("blade", "a blade index 0.." + std::to_string(N - 1));
  if (!response.converged)
    bad("response", "a converged elastic response (" + response.message + ")");
  const int M = static_cast<int>(response.psi_rad.size());
  if (M == 0 || response.blades.size() != static_cast<std::size_t>(N))
    bad("response", "a response with azimuth samples and one entry per blade (" +
                        std::to_string(N) + ") of this rotor");
  const ModalBlade& B = rotor.blade(blade);
  const int nm = B.mode_count();
  const ElasticBladeResponse& br = response.blades[static_cast<std::size_t>(blade)];
  if (br.q.rows() != nm || br.q.cols() != M || br.qd.rows() != nm || br.qd.cols() != M ||
      br.qdd.rows() != nm || br.qdd.cols() != M)
    bad("response", "modal states of blade " + std::to_string(blade) + " with " +
                        std::to_string(nm) + " modes at " + std::to_string(M) + " azimuths");
  const double R = rotor.rotor().radius_m(), Om = rotor.rotor().omega_rad_s(), Om2 = Om * Om;
  const double x_root = B.root_radius_m / R;
  if (r_over_R.empty()) bad("r_over_R", "at least one station");
  for (double x : r_over_R)
    if (!std::isfinite(x) || x < x_root - 1e-12 || x > 1.0 + 1e-12)
      bad("r_over_R", "stations r/R in [beam root " + std::to_string(x_root) + ", 1]");

  const FlowState flow = make_flow_state(rotor, op, controls, response.lambda_i);
  const std::vector<Cut> cuts = make_cuts(rotor, blade, r_over_R);
  const bool lin = options.kinematics == SpanwiseKinematics::kLinear;
  const bool fs = rotor.spec().foreshortening;
  const int S = static_cast<int>(r_over_R.size());
  SpanwiseMoments out;
  out.r_over_R = r_over_R;
  out.psi_rad = response.psi_rad;
  out.blade_azimuth_offset_rad = 2.0 * std::numbers::pi * blade / N;
  out.flap_Nm.resize(S, M);
  out.lag_Nm.resize(S, M);
  out.torsion_Nm.resize(S, M);
  const auto& xs = rotor.rotor().station_r_over_R();
  const int Nr = static_cast<int>(xs.size());
  std::vector<Vec3> f_aero(static_cast<std::size_t>(Nr)), p_aero(f_aero), s_aero(f_aero);
  Eigen::MatrixXd air;
  for (int j = 0; j < M; ++j) {
    const Eigen::VectorXd q = br.q.col(j), qd = br.qd.col(j), qdd = br.qdd.col(j);
    // Control pitch θ_c and θ_c'' in the propeller moment and pitch inertia (Eq. A10), as the
    // root loads and the modal equations.
    double th_c = 0.0, th_c2 = 0.0;
    if (rotor.spec().inertial_forcing) {
      const double pb =
          response.psi_rad[static_cast<std::size_t>(j)] + out.blade_azimuth_offset_rad;
      const rotor::Controls& cc = flow.controls;
      th_c = cc.theta0_rad + cc.theta1c_rad * std::cos(pb) + cc.theta1s_rad * std::sin(pb);
      th_c2 = -(cc.theta1c_rad * std::cos(pb) + cc.theta1s_rad * std::sin(pb));
    }
    // Airloads {F_z, F_x, F_r, M_ea} at the stations (the response's own section model; the
    // apparent-mass part, when on, with the response's q'').
    (void)blade_azimuth_loads(
        rotor, blade, flow,
        response.psi_rad[static_cast<std::size_t>(j)] + out.blade_azimuth_offset_rad, q, qd, &qdd,
        &air);
    const Eigen::VectorXd u = B.u * q, v = B.v * q, w = B.w * q, dv = B.dv * q, dw = B.dw * q;
    for (int i = 0; i < Nr; ++i) {
      const auto is = static_cast<std::size_t>(i);
      const double fz = air(i, 0), fx = air(i, 1), fr = air(i, 2);
      // (A4): f = F_z n̂ − F_x ĉ + F_r ŝ on the station's first-order triad.
      f_aero[is] = {-fz * dw(i) - fx * dv(i) + fr, -fx - fr * dv(i), fz + fr * dw(i)};
      p_aero[is] = {u(i), -v(i), w(i)};  // + radius of the strip's arm
      s_aero[is] = {1.0, -dv(i), dw(i)};
    }
    for (int m = 0; m < S; ++m) {
      const Cut& c = cuts[static_cast<std::size_t>(m)];
      // Elastic axis at the cut: undeformed (r, 0, 0), deflection d_c = (u, −v, w) (+ u_F).
      const Vec3 dc{c.u.dot(q) + (fs && !lin ? -0.5 * q.dot(c.S * q) : 0.0), -c.v.dot(q),
                    c.w.dot(q)};
      // (S2) kLinear: Σ (p0 − r x̂) × f + (d − d_c) × f0; kRootLoads: Σ (p0 + d − r x̂ − d_c) × f.
      Vec3 Mc, M0;  // M0: zeroth-order moment (centrifugal loads of the undeformed blade)
      for (const AeroStrip& st : c.strips) {  // aerodynamic part (f0 = 0 in the linear ordering)
        const auto is = static_cast<std::size_t>(st.station);
        const Vec3& f = f_aero[is];
        const Vec3 arm = lin ? Vec3{st.radius_m - c.r_m, 0.0, 0.0}
                             : Vec3{st.radius_m + p_aero[is].x - c.r_m - dc.x, p_aero[is].y - dc.y,
                                    p_aero[is].z - dc.z};
        const Vec3 af = cross(arm, f);
        const double mea = air(st.station, 3);
        const Vec3 sh = lin ? Vec3{1.0, 0.0, 0.0} : s_aero[is];
        Mc.x += st.length_m * (af.x + mea * sh.x);
        Mc.y += st.length_m * (af.y + mea * sh.y);
        Mc.z += st.length_m * (af.z + mea * sh.z);
      }
      for (const InertialPoint& g : c.points) {  // inertial part, the loads of (A5)
        double uf = 0.0, ufd = 0.0, ufa = 0.0;
        if (fs) {
          const Eigen::VectorXd Sq = g.S * q;
          uf = -0.5 * q.dot(Sq);
          ufd = -Sq.dot(qd);
          ufa = -Sq.dot(qdd) - qd.dot(g.S * qd);
        }
        const Vec3 p0{g.radius_m, g.cg_lead_m, g.cg_up_m};
        const Vec3 d{g.px.dot(q) + uf, g.py.dot(q), g.pz.dot(q)};
        const Vec3 a{Om2 * (g.px.dot(qdd) + ufa - 2.0 * g.py.dot(qd) - p0.x - d.x),
                     Om2 * (g.py.dot(qdd) + 2.0 * (g.px.dot(qd) + ufd) - p0.y - d.y),
                     Om2 * g.pz.dot(qdd)};
        const double mdr = g.mass_kg_m * g.weight_m;
        const Vec3 f{-mdr * a.x, -mdr * a.y, -mdr * a.z};
        Vec3 af;
        if (lin) {
          // f0: the radial and lead loads whose moment through the deflection the modal
          // equations keep: centrifugal force of the undeformed c.g., mΩ²(r, e_g cos θ, 0) dr
          // (the tension of K), and with foreshortening the radial Coriolis force 2mΩ²p_y'
          // (its work on δu_F, Eq. A1b).
          const Vec3 f0{mdr * Om2 * (p0.x + (fs ? 2.0 * g.py.dot(qd) : 0.0)), mdr * Om2 * p0.y,
                        0.0};
          const Vec3 m0 =
              cross({p0.x - c.r_m, p0.y, p0.z}, {mdr * Om2 * p0.x, mdr * Om2 * p0.y, 0.0});
          M0.x += m0.x - g.weight_m * Om2 *
                             (g.propeller_kg_m * std::sin(g.pitch_rad + th_c) *
                                  std::cos(g.pitch_rad + th_c) +
                              g.inertia_cg_kg_m * th_c2);
          M0.y += m0.y;
          M0.z += m0.z;
          const Vec3 a1 = cross({p0.x - c.r_m, p0.y, p0.z}, f);
          const Vec3 a2 = cross({d.x - uf - dc.x, d.y - dc.y, d.z - dc.z}, f0);
          af = {a1.x + a2.x, a1.y + a2.y, a1.z + a2.z};
        } else {
          af = cross({p0.x + d.x - c.r_m - dc.x, p0.y + d.y - dc.y, p0.z + d.z - dc.z}, f);
        }
        const double al = g.pitch_rad + th_c + g.phi.dot(q);
        const double mx = -g.weight_m * Om2 *
                          (g.inertia_cg_kg_m * (g.phi.dot(qdd) + th_c2) +
                           g.propeller_kg_m * std::sin(al) * std::cos(al));
        Mc.x += af.x + mx;
        Mc.y += af.y;
        Mc.z += af.z;
      }
      // (S3) on the deflected first-order triad ŝ = (1, −v_r, w_r), ĉ = (v_r, 1, 0),
      // n̂ = (−w_r, 0, 1). kLinear: the slopes multiply only the zeroth-order moment M0.
      const double vr = c.dv.dot(q), wr = c.dw.dot(q);
      const Vec3& Mt = lin ? M0 : Mc;
      out.torsion_Nm(m, j) = Mc.x + dot(Mt, {0.0, -vr, wr});
      out.flap_Nm(m, j) = Mc.y + dot(Mt, {vr, 0.0, 0.0});
      out.lag_Nm(m, j) = Mc.z + dot(Mt, {-wr, 0.0, 0.0});
    }
  }
  return out;
}

SpanwiseMoments nondimensional_spanwise_moments(const ElasticRotor& rotor,
                                                const SpanwiseMoments& moments) {
  const double Om = rotor.rotor().omega_rad_s(), R = rotor.rotor().radius_m();
  const double basis = rotor.reference_mass_kg_m() * Om * Om * R * R * R;  // m0Ω²R³ [N m]
  SpanwiseMoments out = moments;
  out.flap_Nm /= basis;
  out.lag_Nm /= basis;
  out.torsion_Nm /= basis;
  return out;
}

}  // namespace rotordyn::aeroelastic
