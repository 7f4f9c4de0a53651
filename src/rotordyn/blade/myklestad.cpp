#include "rotordyn/blade/myklestad.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <type_traits>
#include <utility>

#include "rotordyn/core/error.hpp"

namespace rotordyn::blade {

namespace {

using cd = std::complex<double>;

// State rows at a station (seed 001 Eq. 31 order, then torsion): flatwise shear, moment, slope,
// deflection; edgewise shear, moment, slope, deflection; torque, twist.
enum Row : int { kSF = 0, kMF, kTF, kZ, kSE, kME, kTE, kX, kQ, kPhi };
constexpr int kRows = 10;
// Columns: the five tip unknowns θ^F, Z, θ^E, X, φ (tip shears, moments and torque are zero),
// then the load column (the affine part {α} of Eq. 31b).
constexpr int kCols = 6;
constexpr int kLoadCol = 5;
template <class S>
using StateMat = Eigen::Matrix<S, kRows, kCols>;

// Segment coefficients rotated to the Z/X frame (Eqs B4–B12) and the tension in it (Eq. 21).
struct SegmentCoeffs {
  double l = 0, t = 0;
  double vzz = 0, vzx = 0, vxx = 0, uzz = 0, uzx = 0, uxx = 0, gzz = 0, gzx = 0, gxx = 0;
  double ct = 0;  // torsional flexibility ∫ dr/GJ
};

struct Prepared {
  std::vector<SegmentCoeffs> seg;
  std::vector<double> mass, inertia, propeller, radius;
  std::vector<double> mass_cf;       // mass generating the Ω² terms
  std::vector<double> sf, se;        // c.g. first moments (inertial), s_F and s_E
  std::vector<double> sf_cf, se_cf;  // c.g. first moments generating the Ω² terms
  std::vector<double> aero_damping;  // C_n (Eq. 24), zero unless forced response sets it
  double omega = 0;
  double root_tension = 0;  // T_0 (Eq. 21 at the root station)
  bool coupled = false;     // c.g. offsets couple bending and torsion
  // Row weights that make the state rows dimensionless (force F0, length L) for the
  // orthonormalisation of the natural-mode march (docs/theory/myklestad.md, "Conditioning").
  std::array<double, kRows> row_weight{};
};

// Largest T l²/EI of a segment accepted (docs/theory/myklestad.md, "Tension parameter").
constexpr double kMaxTensionParameter = 2.0;

void require(bool ok, const std::string& expected) {
  if (!ok) throw InputError({}, expected);
}

void validate(const MyklestadBlade& b, double omega_rad_s) {
  require(std::isfinite(omega_rad_s), "a finite rotor speed");
  require(b.stations.size() >= 2 && b.segments.size() + 1 == b.stations.size(),
          "a Myklestad blade with N >= 1 segments and N + 1 stations");
  const double r_tip = b.stations.back().radius_m;
  for (std::size_t n = 0; n < b.stations.size(); ++n) {
    const MyklestadStation& s = b.stations[n];
    const std::string at = " at Myklestad station " + std::to_string(n);
    require(std::isfinite(s.radius_m) && s.radius_m >= 0.0, "a finite radius >= 0" + at);
    require(std::isfinite(s.mass_kg) && s.mass_kg >= 0.0, "a finite mass >= 0" + at);
    require(std::isfinite(s.torsion_inertia_kg_m2) && s.torsion_inertia_kg_m2 >= 0.0,
            "a finite torsional mass moment >= 0" + at);
    require(std::isfinite(s.propeller_inertia_kg_m2), "a finite propeller inertia" + at);
    require(std::isfinite(s.cg_moment_flap_kg_m) && std::isfinite(s.cg_moment_lag_kg_m),
            "finite c.g. first moments" + at);
    require(!s.centrifugal_mass_kg ||
                (std::isfinite(*s.centrifugal_mass_kg) && *s.centrifugal_mass_kg >= 0.0),
            "a finite centrifugal mass >= 0" + at);
    for (const std::optional<double>& v :
         {s.centrifugal_cg_moment_flap_kg_m, s.centrifugal_cg_moment_lag_kg_m})
      require(!v || std::isfinite(*v), "finite centrifugal c.g. first moments" + at);
  }
  for (std::size_t n = 0; n < b.segments.size(); ++n) {
    const MyklestadSegment& g = b.segments[n];
    const std::string at = " in Myklestad segment " + std::to_string(n);
    require(std::isfinite(g.length_m) && g.length_m > 0.0, "a segment length > 0" + at);
    require(std::abs(b.stations[n + 1].radius_m - b.stations[n].radius_m - g.length_m) <=
                1e-9 * std::max(1.0, r_tip),
            "station radii that differ by the segment length" + at);
    require(std::isfinite(g.outboard_length_m) && g.outboard_length_m >= 0.0 &&
                g.outboard_length_m <= g.length_m,
            "an outboard length 0 <= eta <= l" + at);
    require(std::isfinite(g.pitch_rad), "a finite pitch" + at);
    const bool inboard_used = g.outboard_length_m < g.length_m;
    const bool outboard_used = g.outboard_length_m > 0.0;
    for (double ei : {g.ei_flap_Nm2, g.ei_lag_Nm2, g.gj_Nm2})
      require(!inboard_used || (std::isfinite(ei) && ei > 0.0), "EI_flap, EI_lag, GJ > 0" + at);
    for (double ei : {g.ei_flap_outboard_Nm2, g.ei_lag_outboard_Nm2, g.gj_outboard_Nm2})
      require(!outboard_used || (std::isfinite(ei) && ei > 0.0),
              "outboard EI_flap, EI_lag, GJ > 0 where eta > 0" + at);
  }
  const MyklestadRoot& r = b.root;
  for (double k :
       {r.flap_spring_Nm_rad, r.flap_damper_Nms_rad, r.lag_spring_Nm_rad, r.lag_damper_Nms_rad,
        r.vertical_spring_N_m, r.vertical_damper_Ns_m, r.pitch_spring_Nm_rad})
    require(std::isfinite(k) && k >= 0.0, "finite root springs and dampers >= 0");
}

Prepared prepare(const MyklestadBlade& b, double omega_rad_s) {
  validate(b, omega_rad_s);
  Prepared p;
  p.omega = omega_rad_s;
  const std::size_t ns = b.stations.size();
  p.mass.resize(ns);
  p.inertia.resize(ns);
  p.propeller.resize(ns);
  p.radius.resize(ns);
  p.aero_damping.assign(ns, 0.0);
  for (std::vector<double>* v : {&p.mass_cf, &p.sf, &p.se, &p.sf_cf, &p.se_cf}) v->resize(ns);
  for (std::size_t n = 0; n < ns; ++n) {
    const MyklestadStation& st = b.stations[n];
    p.mass[n] = st.mass_kg;
    p.inertia[n] = st.torsion_inertia_kg_m2;
    p.propeller[n] = st.propeller_inertia_kg_m2;
    p.radius[n] = st.radius_m;
    p.mass_cf[n] = st.centrifugal_mass_kg.value_or(st.mass_kg);
    p.sf[n] = st.cg_moment_flap_kg_m;
    p.se[n] = st.cg_moment_lag_kg_m;
    p.sf_cf[n] = st.centrifugal_cg_moment_flap_kg_m.value_or(st.cg_moment_flap_kg_m);
    p.se_cf[n] = st.centrifugal_cg_moment_lag_kg_m.value_or(st.cg_moment_lag_kg_m);
    if (p.sf[n] != 0.0 || p.se[n] != 0.0 || p.sf_cf[n] != 0.0 || p.se_cf[n] != 0.0)
      p.coupled = true;
  }
  // Eq. 21: T_n = T_{n+1} + m_n Ω² r_n; segment n carries T_{n+1}.
  p.seg.resize(b.segments.size());
  double tension = 0.0;
  for (std::size_t n = b.segments.size(); n-- > 0;) {
    tension += p.mass_cf[n + 1] * omega_rad_s * omega_rad_s * p.radius[n + 1];
    const MyklestadSegment& g = b.segments[n];
    const SegmentFlexibility f =
        segment_flexibility(g.length_m, g.outboard_length_m, g.ei_flap_Nm2, g.ei_flap_outboard_Nm2);
    const SegmentFlexibility e =
        segment_flexibility(g.length_m, g.outboard_length_m, g.ei_lag_Nm2, g.ei_lag_outboard_Nm2);
    const double s = std::sin(g.pitch_rad), c = std::cos(g.pitch_rad);
    SegmentCoeffs k;
    k.l = g.length_m;
    k.t = tension;
    // Eqs B4–B12. X here is lag-positive; the seed's (V − v) sinβ cosβ cross terms are for X
    // toward the leading edge, so they change sign (docs/theory/myklestad.md).
    k.vzz = f.v * c * c + e.v * s * s;
    k.vxx = f.v * s * s + e.v * c * c;
    k.vzx = (f.v - e.v) * s * c;
    k.uzz = f.u * c * c + e.u * s * s;
    k.uxx = f.u * s * s + e.u * c * c;
    k.uzx = (f.u - e.u) * s * c;
    k.gzz = f.g * c * c + e.g * s * s;
    k.gxx = f.g * s * s + e.g * c * c;
    k.gzx = (f.g - e.g) * s * c;
    const double eta = g.outboard_length_m;
    k.ct = (eta > 0.0 ? eta / g.gj_outboard_Nm2 : 0.0) +
           (eta < g.length_m ? (g.length_m - eta) / g.gj_Nm2 : 0.0);
    // The seed's tension terms (Eqs 25–30) are first order in T l²/EI: beyond a few units the
    // transfer is no longer close to a self-adjoint beam and natural frequencies are lost.
    const double ei_min =
        std::min({f.v > 0 ? g.length_m / f.v : 1e300, e.v > 0 ? g.length_m / e.v : 1e300});
    if (tension * g.length_m * g.length_m / ei_min > kMaxTensionParameter)
      throw InputError({}, "Myklestad segments short enough for the centrifugal tension: segment " +
                               std::to_string(n) + " has T l^2/EI = " +
                               std::to_string(tension * g.length_m * g.length_m / ei_min) + " > " +
                               std::to_string(kMaxTensionParameter) + "; use more segments");
    p.seg[n] = k;
  }
  p.root_tension = tension + p.mass_cf[0] * omega_rad_s * omega_rad_s * p.radius[0];
  double length = 0.0, ei_max = 0.0;
  for (const MyklestadSegment& g : b.segments) {
    length += g.length_m;
    ei_max = std::max(
        {ei_max, g.ei_flap_Nm2, g.ei_lag_Nm2, g.ei_flap_outboard_Nm2, g.ei_lag_outboard_Nm2});
  }
  const double force = std::max({ei_max / (length * length), p.root_tension, 1e-300});
  for (int row : {kSF, kSE}) p.row_weight[row] = 1.0 / force;
  for (int row : {kMF, kME, kQ}) p.row_weight[row] = 1.0 / (force * length);
  for (int row : {kZ, kX}) p.row_weight[row] = 1.0 / length;
  for (int row : {kTF, kTE, kPhi}) p.row_weight[row] = 1.0;
  return p;
}

// Field segment n, outboard station n+1 → inboard station n (seed 001 Eqs 25–30). The
// tension acts through the outboard slope in the slope and deflection relations (effective
// transverse load S − Tθ_{n+1}), and exactly through the deflection difference in the moment.
template <class S>
void apply_segment(const SegmentCoeffs& g, StateMat<S>& x) {
  for (int c = 0; c < kCols; ++c) {
    const S sf = x(kSF, c), mf = x(kMF, c), tf = x(kTF, c), z = x(kZ, c);
    const S se = x(kSE, c), me = x(kME, c), te = x(kTE, c), xx = x(kX, c);
    const S tf_in = tf + g.t * (g.uzz * tf + g.uzx * te) - (g.vzz * mf + g.vzx * me) -
                    (g.uzz * sf + g.uzx * se);  // Eq. 26
    const S te_in = te + g.t * (g.uxx * te + g.uzx * tf) - (g.vxx * me + g.vzx * mf) -
                    (g.uxx * se + g.uzx * sf);  // Eq. 29
    const S z_in = z - g.l * tf_in + g.t * (g.gzz * tf + g.gzx * te) - (g.uzz * mf + g.uzx * me) -
                   (g.gzz * sf + g.gzx * se);  // Eq. 27
    const S x_in = xx - g.l * te_in + g.t * (g.gxx * te + g.gzx * tf) - (g.uxx * me + g.uzx * mf) -
                   (g.gxx * se + g.gzx * sf);       // Eq. 30
    x(kMF, c) = mf + g.l * sf - g.t * (z - z_in);   // Eq. 25
    x(kME, c) = me + g.l * se - g.t * (xx - x_in);  // Eq. 28
    x(kTF, c) = tf_in;
    x(kTE, c) = te_in;
    x(kZ, c) = z_in;
    x(kX, c) = x_in;
    x(kPhi, c) -= g.ct * x(kQ, c);  // Holzer: φ_n = φ_{n+1} − Q l/GJ
  }
}

// Station coefficients: generalised forces added to S, M and Q (conjugate to Z, X; θ^F, θ^E; φ).
template <class S>
struct StationCoeffs {
  S kf;        // m ω² − jωC (Eq. 22)
  S ke;        // m ω² + m_cf Ω² (Eq. 23)
  S kt;        // I ω² − P Ω² (torsion inertia, propeller moment)
  double zf;   // ω² s_F: c.g. inertia coupling Z–φ
  double xf;   // ω² s_E + Ω² s_E,cf: c.g. inertia and spin softening X–φ
  double mfc;  // −Ω² r s_F,cf: centrifugal force at the twisted c.g. offset, θ^F–φ
  double mec;  // −Ω² r s_E,cf: likewise θ^E–φ
};

// Station n: inertia, spin softening, aerodynamic damping (Eqs 22, 23), torsion inertia with
// the propeller moment, and the c.g.-offset couplings (docs/theory/myklestad.md); loads into the
// load column.
template <class S>
void apply_station(const StationCoeffs<S>& k, StateMat<S>& x, S f, S d, S q) {
  for (int c = 0; c < kCols; ++c) {
    const S z = x(kZ, c), xx = x(kX, c), phi = x(kPhi, c);
    x(kSF, c) += k.kf * z + k.zf * phi;
    x(kSE, c) += k.ke * xx + k.xf * phi;
    x(kMF, c) += k.mfc * phi;
    x(kME, c) += k.mec * phi;
    x(kQ, c) += k.kt * phi + k.zf * z + k.xf * xx + k.mfc * x(kTF, c) + k.mec * x(kTE, c);
  }
  x(kSF, kLoadCol) += f;
  x(kSE, kLoadCol) += d;
  x(kQ, kLoadCol) += q;
}

template <class S>
S flap_station_stiffness(const Prepared& p, std::size_t n, double w);
template <>
double flap_station_stiffness<double>(const Prepared& p, std::size_t n, double w) {
  return p.mass[n] * w * w;
}
template <>
cd flap_station_stiffness<cd>(const Prepared& p, std::size_t n, double w) {
  return cd(p.mass[n] * w * w, -p.aero_damping[n] * w);  // m ω² − jCω (Eq. 22)
}

struct LoadsView {
  const MyklestadAirloads* loads = nullptr;
  cd f(std::size_t n) const { return pick(loads ? &loads->flap_force_N : nullptr, n); }
  cd d(std::size_t n) const { return pick(loads ? &loads->lag_force_N : nullptr, n); }
  cd q(std::size_t n) const { return pick(loads ? &loads->pitch_moment_Nm : nullptr, n); }
  static cd pick(const Eigen::VectorXcd* v, std::size_t n) {
    return (v && v->size() > 0) ? (*v)(static_cast<Eigen::Index>(n)) : cd(0.0);
  }
};

template <class S>
S load_value(cd v);
template <>
double load_value<double>(cd) {
  return 0.0;
}
template <>
cd load_value<cd>(cd v) {
  return v;
}

// Orthonormalisation of the five homogeneous columns during the natural-mode march
// (Godunov's method; Conte, SIAM Review 8, 1966): at each station the weighted columns W X are
// replaced by Q of W X = Q R, i.e. X ← X R⁻¹. Without it a soft segment under tension makes
// every column grow like exp(l √(T/EI)) and the determinant is lost to cancellation (the
// Gazelle blade's element 6: e^38). The determinant is then D / Π|det R|, the same sign
// (Π|det R| > 0 is continuous in ω), so the roots are unchanged. `r_factors[n]` holds station
// n's R (root→tip); `column_sign[k]` the product of the signs of R_kk, which keeps the
// separate bending (columns 0–3) and torsion (column 4) determinants continuous.
struct Orthonormalisation {
  std::vector<Eigen::Matrix<double, 5, 5>> r_factors;
  std::array<double, 5> column_sign{1, 1, 1, 1, 1};
};

void orthonormalise(const Prepared& p, StateMat<double>& x, Eigen::Matrix<double, 5, 5>& r,
                    std::array<double, 5>& column_sign) {
  Eigen::Matrix<double, kRows, 5> a = x.leftCols<5>();
  for (int row = 0; row < kRows; ++row) a.row(row) *= p.row_weight[row];
  const Eigen::HouseholderQR<Eigen::Matrix<double, kRows, 5>> qr(a);
  r = qr.matrixQR().topRows<5>().triangularView<Eigen::Upper>();
  Eigen::Matrix<double, kRows, 5> q =
      qr.householderQ() * Eigen::Matrix<double, kRows, 5>::Identity();
  for (int row = 0; row < kRows; ++row) q.row(row) /= p.row_weight[row];
  x.leftCols<5>() = q;
  for (int k = 0; k < 5; ++k)
    if (r(k, k) < 0) column_sign[k] = -column_sign[k];
}

// Tip → root integration (seed 001 L715–731); `history`, when given, receives the state at
// each station (after its mass) indexed root→tip; `ortho` (real march only) orthonormalises
// the homogeneous columns at each station.
template <class S>
StateMat<S> march(const Prepared& p, double w, const LoadsView& loads,
                  std::vector<StateMat<S>>* history, Orthonormalisation* ortho = nullptr) {
  const std::size_t ns = p.mass.size();
  StateMat<S> x = StateMat<S>::Zero();
  x(kTF, 0) = x(kZ, 1) = x(kTE, 2) = x(kX, 3) = x(kPhi, 4) = S(1.0);
  if (history) history->assign(ns, StateMat<S>::Zero());
  const double w2 = w * w, om2 = p.omega * p.omega;
  for (std::size_t n = ns; n-- > 0;) {
    if (n + 1 < ns) apply_segment(p.seg[n], x);
    const StationCoeffs<S> k{flap_station_stiffness<S>(p, n, w),
                             S(p.mass[n] * w2 + p.mass_cf[n] * om2),
                             S(p.inertia[n] * w2 - p.propeller[n] * om2),
                             p.sf[n] * w2,
                             p.se[n] * w2 + p.se_cf[n] * om2,
                             -om2 * p.radius[n] * p.sf_cf[n],
                             -om2 * p.radius[n] * p.se_cf[n]};
    apply_station<S>(k, x, load_value<S>(loads.f(n)), load_value<S>(loads.d(n)),
                     load_value<S>(loads.q(n)));
    if constexpr (std::is_same_v<S, double>) {
      if (ortho) {
        if (ortho->r_factors.size() != ns) ortho->r_factors.resize(ns);
        orthonormalise(p, x, ortho->r_factors[n], ortho->column_sign);
      }
    }
    if (history) (*history)[n] = x;
  }
  return x;
}

// Root boundary rows on the bending state (4 × 10) and on torsion (1 × 10), seed 001 Eqs 32,
// 45–50 with M_0 = (K + iωC) θ_0, S_0 = (K + iωC) Z_0.
template <class S>
struct RootRows {
  Eigen::Matrix<S, 4, kRows> bend = Eigen::Matrix<S, 4, kRows>::Zero();
  Eigen::Matrix<S, 1, kRows> tors = Eigen::Matrix<S, 1, kRows>::Zero();
};

template <class S>
S impedance(double k, double c, double w);
template <>
double impedance<double>(double k, double, double) {
  return k;  // natural frequencies: undamped
}
template <>
cd impedance<cd>(double k, double c, double w) {
  return cd(k, c * w);
}

template <class S>
RootRows<S> root_rows(const MyklestadRoot& r, double w, double r0, double t0) {
  RootRows<S> rows;
  const S kb = impedance<S>(r.flap_spring_Nm_rad, r.flap_damper_Nms_rad, w);
  const S kz = impedance<S>(r.lag_spring_Nm_rad, r.lag_damper_Nms_rad, w);
  const S kv = impedance<S>(r.vertical_spring_N_m, r.vertical_damper_Ns_m, w);
  switch (r.type) {
    case MyklestadRootType::kCantilever:  // Eqs 45, 47
      rows.bend(0, kTF) = rows.bend(1, kZ) = rows.bend(2, kTE) = rows.bend(3, kX) = S(1.0);
      rows.tors(0, kPhi) = S(1.0);
      return rows;
    case MyklestadRootType::kArticulated:  // Eqs 32, 48
      rows.bend(0, kMF) = S(1.0);
      rows.bend(0, kTF) = -kb;
      rows.bend(1, kZ) = S(1.0);
      rows.bend(2, kME) = S(1.0);
      rows.bend(2, kTE) = -kz;
      rows.bend(3, kX) = S(1.0);
      break;
    case MyklestadRootType::kFlapHingeChordwiseClamped:  // Eqs 46, 49
      rows.bend(0, kMF) = S(1.0);
      rows.bend(0, kTF) = -kb;
      rows.bend(1, kZ) = S(1.0);
      rows.bend(2, kTE) = S(1.0);
      rows.bend(3, kX) = S(1.0);
      break;
    case MyklestadRootType::kArticulatedVerticalSpring:  // Eq. 50
      rows.bend(0, kMF) = S(1.0);
      rows.bend(0, kTF) = -kb;
      rows.bend(1, kSF) = S(1.0);
      rows.bend(1, kZ) = -kv;
      rows.bend(2, kME) = S(1.0);
      rows.bend(2, kTE) = -kz;
      rows.bend(3, kX) = S(1.0);
      break;
    case MyklestadRootType::kTeeteringTeeter:  // Eq. 46 with the rigid hub arm 0 → r_0
      rows.bend(0, kMF) = S(1.0);
      rows.bend(0, kSF) = S(r0);
      rows.bend(0, kZ) = S(-t0);
      rows.bend(0, kTF) = -kb;
      rows.bend(1, kZ) = S(1.0);
      rows.bend(1, kTF) = S(-r0);
      rows.bend(2, kTE) = S(1.0);
      rows.bend(3, kX) = S(1.0);
      break;
    case MyklestadRootType::kTeeteringCollective:  // Eq. 45
      rows.bend(0, kTF) = rows.bend(1, kZ) = rows.bend(2, kTE) = rows.bend(3, kX) = S(1.0);
      break;
  }
  rows.tors(0, kQ) = S(1.0);
  rows.tors(0, kPhi) = S(-r.pitch_spring_Nm_rad);
  return rows;
}

struct Determinants {
  double bend = 0, tors = 0;
};

template <class S>
Eigen::Matrix<S, 5, 5> coupled_matrix(const RootRows<S>& rows, const StateMat<S>& x) {
  Eigen::Matrix<S, 5, 5> a;
  a.template topRows<4>() = rows.bend * x.template leftCols<5>();
  a.template bottomRows<1>() = rows.tors * x.template leftCols<5>();
  return a;
}

// Without offsets: the 4 × 4 bending and the scalar torsion determinants. With offsets: the
// coupled 5 × 5 in `bend` and a constant `tors` (no roots of its own).
// Both are scaled by the positive Π|det R| of the orthonormalised march.
Determinants determinants(const Prepared& p, const RootRows<double>& rows, double w) {
  Orthonormalisation ortho;
  const StateMat<double> x = march<double>(p, w, LoadsView{}, nullptr, &ortho);
  const std::array<double, 5>& sg = ortho.column_sign;
  const double bend_sign = sg[0] * sg[1] * sg[2] * sg[3];
  Determinants d;
  if (p.coupled) {
    d.bend = bend_sign * sg[4] * coupled_matrix(rows, x).determinant();
    d.tors = 1.0;
    return d;
  }
  const Eigen::Matrix4d a = rows.bend * x.leftCols<4>();
  d.bend = bend_sign * a.determinant();
  d.tors = sg[4] * (rows.tors * x.col(4))(0);
  return d;
}

RootRows<double> mode_root_rows(const MyklestadRoot& root, const Prepared& p) {
  return root_rows<double>(root, 0.0, p.radius[0], p.root_tension);  // undamped: ω-free
}

// Brent's method (Brent, Algorithms for Minimization without Derivatives, 1973, ch. 4) on a
// bracket [a, b] with f(a) f(b) ≤ 0.
template <class F>
double brent_root(F&& f, double a, double b, double fa, double fb) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  double c = a, fc = fa, d = b - a, e = d;
  for (int iter = 0; iter < 200; ++iter) {
    if ((fb > 0) == (fc > 0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol = 2.0 * std::numeric_limits<double>::epsilon() * std::abs(b) + 1e-300;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0.0) return b;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      double pp, q;
      const double s = fb / fa;
      if (a == c) {
        pp = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        const double qa = fa / fc, r = fb / fc;
        pp = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (pp > 0) q = -q;
      pp = std::abs(pp);
      if (2.0 * pp < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = pp / q;
      } else {
        d = m;
        e = d;
      }
    } else {
      d = m;
      e = d;
    }
    a = b;
    fa = fb;
    b += (std::abs(d) > tol) ? d : (m > 0 ? tol : -tol);
    fb = f(b);
  }
  return b;
}

// Golden-section minimum of f on [a, b].
template <class F>
std::pair<double, double> golden_min(F&& f, double a, double b) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - r * (b - a), x2 = a + r * (b - a);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < 60 && (b - a) > 1e-13 * b; ++i) {
    if (f1 < f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - r * (b - a);
      f1 = f(x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + r * (b - a);
      f2 = f(x2);
    }
  }
  return f1 < f2 ? std::make_pair(x1, f1) : std::make_pair(x2, f2);
}

// Roots of one determinant function seen on the scan step [w0, w1] given the previous sample
// w_prev (for the local-minimum test that finds a close pair with no sign change).
struct Sample {
  double w = 0, d = 0;
};
template <class F>
void roots_in_step(F&& f, const Sample& pp, const Sample& p0, const Sample& p1,
                   std::vector<double>& out) {
  if (p0.d != 0.0 && ((p0.d > 0) != (p1.d > 0) || p1.d == 0.0)) {
    out.push_back(brent_root(f, p0.w, p1.w, p0.d, p1.d));
    return;
  }
  // |D| has a local minimum at p0 with one sign on pp, p0, p1: look for two close roots.
  if (pp.w > 0 && p0.d != 0 && (pp.d > 0) == (p0.d > 0) && (p0.d > 0) == (p1.d > 0) &&
      std::abs(p0.d) < std::abs(pp.d) && std::abs(p0.d) < std::abs(p1.d)) {
    const double sgn = p0.d > 0 ? 1.0 : -1.0;
    const auto [wm, fm] = golden_min([&](double w) { return sgn * f(w); }, pp.w, p1.w);
    if (fm < 0.0) {
      const double dm = sgn * fm;
      out.push_back(brent_root(f, pp.w, wm, pp.d, dm));
      out.push_back(brent_root(f, wm, p1.w, dm, p1.d));
    }
  }
}

double sum_sq_weighted(const std::vector<double>& wts, const Eigen::VectorXd& v) {
  double s = 0;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += wts[i] * v(i) * v(i);
  return s;
}

MyklestadMode build_mode(const Prepared& p, const RootRows<double>& rows, double w, bool torsion) {
  // Null vector c_0 in the root basis of the orthonormalised march; outboard, the columns of
  // station n+1 carry c_{n+1} = R_n⁻¹ c_n (X_n R_n is station n+1's basis carried to n).
  std::vector<StateMat<double>> hist;
  Orthonormalisation ortho;
  const StateMat<double> x = march<double>(p, w, LoadsView{}, &hist, &ortho);
  Eigen::Matrix<double, 5, 1> c = Eigen::Matrix<double, 5, 1>::Zero();
  if (p.coupled) {
    Eigen::JacobiSVD<Eigen::Matrix<double, 5, 5>> svd(coupled_matrix(rows, x), Eigen::ComputeFullV);
    c = svd.matrixV().col(4);
  } else if (torsion) {
    c(4) = 1.0;
  } else {
    const Eigen::Matrix4d a = rows.bend * x.leftCols<4>();
    Eigen::JacobiSVD<Eigen::Matrix4d> svd(a, Eigen::ComputeFullV);
    c.head<4>() = svd.matrixV().col(3);
  }
  const Eigen::Index ns = static_cast<Eigen::Index>(hist.size());
  std::vector<Eigen::Matrix<double, 5, 1>> coeff(static_cast<std::size_t>(ns));
  coeff[0] = c;
  for (Eigen::Index i = 1; i < ns; ++i)
    coeff[i] = ortho.r_factors[i - 1].triangularView<Eigen::Upper>().solve(coeff[i - 1]);
  MyklestadMode m;
  m.frequency_rad_s = w;
  m.frequency_Hz = w / (2.0 * std::numbers::pi);
  m.frequency_per_rev = p.omega > 0 ? w / p.omega : 0.0;
  Eigen::VectorXd fields[7];
  const int rows_of[7] = {kZ, kX, kPhi, kTF, kTE, kMF, kME};
  for (int k = 0; k < 7; ++k) {
    fields[k].resize(ns);
    for (Eigen::Index i = 0; i < ns; ++i)
      fields[k](i) = (hist[i].row(rows_of[k]).head<5>() * coeff[i])(0);
  }
  const double ef = sum_sq_weighted(p.mass, fields[0]);
  const double el = sum_sq_weighted(p.mass, fields[1]);
  const double et = sum_sq_weighted(p.inertia, fields[2]);
  const double total = ef + el + et;
  double scale = total > 0 ? 1.0 / std::sqrt(total) : 1.0;
  m.flap_fraction = total > 0 ? ef / total : 0.0;
  m.lag_fraction = total > 0 ? el / total : 0.0;
  m.torsion_fraction = total > 0 ? et / total : 0.0;
  // Kind: the largest kinetic-energy fraction (torsion roots of the uncoupled problem are
  // torsion by construction).
  int dominant = ef >= el ? 0 : 1;
  if (torsion || (p.coupled && et > std::max(ef, el))) dominant = 2;
  const BeamModeKind kinds[3] = {BeamModeKind::kFlap, BeamModeKind::kLag, BeamModeKind::kTorsion};
  m.kind = kinds[dominant];
  if (fields[dominant](ns - 1) < 0) scale = -scale;
  for (Eigen::VectorXd& f : fields) f *= scale;
  m.flap_m = fields[0];
  m.lag_m = fields[1];
  m.twist_rad = fields[2];
  m.flap_slope = fields[3];
  m.lag_slope = fields[4];
  m.flap_moment_Nm = fields[5];
  m.lag_moment_Nm = fields[6];
  return m;
}

}  // namespace

MyklestadRootType teetering_root_type(int harmonic, int blade_count) {
  if (blade_count < 1 || harmonic < 0)
    throw InputError({}, "a harmonic >= 0 and a blade count >= 1 for a teetering rotor");
  return harmonic % blade_count == 0 ? MyklestadRootType::kTeeteringCollective
                                     : MyklestadRootType::kTeeteringTeeter;
}

SegmentFlexibility segment_flexibility(double length_m, double outboard_length_m,
                                       double ei_inboard_Nm2, double ei_outboard_Nm2) {
  const double l = length_m, eta = outboard_length_m;
  if (!(l > 0.0) || !(eta >= 0.0) || !(eta <= l))
    throw InputError({}, "a segment length > 0 and 0 <= eta <= l");
  const bool in = (eta < l);
  const bool out = (eta > 0.0);
  if ((in && !(ei_inboard_Nm2 > 0.0)) || (out && !(ei_outboard_Nm2 > 0.0)))
    throw InputError({}, "a bending stiffness EI > 0 over each part of the segment");
  SegmentFlexibility f;
  // Eqs B1–B3: (EI)_{n+1} over η next to station n+1, (EI)_n over l − η.
  const double ai = in ? 1.0 / ei_inboard_Nm2 : 0.0, ao = out ? 1.0 / ei_outboard_Nm2 : 0.0;
  f.v = eta * ao + (l - eta) * ai;
  f.u = 0.5 * (eta * eta * ao + (l * l - eta * eta) * ai);
  f.g = (eta * eta * eta * ao + (l * l * l - eta * eta * eta) * ai) / 3.0;
  return f;
}

MyklestadBlade myklestad_blade(const BeamBlade& blade, int n_segments) {
  const int ne = static_cast<int>(blade.elements.size());
  if (ne == 0) throw InputError({}, "a blade with at least one beam element");
  if (n_segments < ne)
    throw InputError({}, "a Myklestad segment count >= the number of elements (" +
                             std::to_string(ne) + "), got " + std::to_string(n_segments));
  if (!std::isfinite(blade.root_radius_m) || blade.root_radius_m < 0.0)
    throw InputError({}, "a finite blade root radius >= 0");
  // The seed 001 transfer matrices are for a straight blade in the disk plane.
  if (blade.precone_rad != 0.0 || !blade.kinks.empty())
    throw InputError({{}, 0, 0, "modes.method"},
                     "a blade without precone, sweep or droop for method myklestad (the seed 001 "
                     "transfer matrices are for a straight blade in the disk plane); use "
                     "modes.method: finite_element");
  for (int e = 0; e < ne; ++e) {
    const BeamSection& s = blade.elements[e];
    if (!(s.length_m > 0.0) || !std::isfinite(s.length_m))
      throw InputError({}, "element " + std::to_string(e) + " with a length > 0");
    if (s.tension_axis_offset_m != 0.0)
      throw InputError({}, "element " + std::to_string(e) +
                               " with zero tension-axis offset: the Myklestad flexibilities are "
                               "about the elastic axis; use the finite element for this offset");
  }
  if (blade.root.pitch_flap_coupling != 0.0)
    throw InputError({},
                     "no pitch-flap coupling (delta3) for the Myklestad model; use the "
                     "finite element");
  // Segments per element: greedy, always to the element with the longest current segment.
  std::vector<int> count(ne, 1);
  for (int k = ne; k < n_segments; ++k) {
    int best = 0;
    for (int e = 1; e < ne; ++e)
      if (blade.elements[e].length_m / count[e] > blade.elements[best].length_m / count[best])
        best = e;
    ++count[best];
  }
  // A centrifugal mass different from the inertial one anywhere: carry the centrifugal set.
  bool has_cf = false;
  for (const BeamSection& s : blade.elements) has_cf |= s.centrifugal_mass() != s.mass_kg_m;
  MyklestadBlade out;
  out.stations.assign(n_segments + 1, MyklestadStation{});
  out.segments.reserve(n_segments);
  double r = blade.root_radius_m;
  out.stations[0].radius_m = r;
  int n = 0;
  for (int e = 0; e < ne; ++e) {
    const BeamSection& s = blade.elements[e];
    const double l = s.length_m / count[e];
    const double inertia = s.mass_kg_m * (s.km1_m * s.km1_m + s.km2_m * s.km2_m) * l;
    const double m_cf = s.centrifugal_mass();
    const double prop =
        m_cf * (s.km2_m * s.km2_m - s.km1_m * s.km1_m) * std::cos(2.0 * s.pitch_rad) * l;
    const double cos_b = std::cos(s.pitch_rad), sin_b = std::sin(s.pitch_rad);
    const double first = s.mass_kg_m * s.cg_offset_m * l, first_cf = m_cf * s.cg_offset_m * l;
    for (int k = 0; k < count[e]; ++k, ++n) {
      MyklestadSegment g;
      g.length_m = l;
      g.ei_flap_Nm2 = s.ei_flap_Nm2;
      g.ei_lag_Nm2 = s.ei_lag_Nm2;
      g.gj_Nm2 = s.gj_Nm2;
      g.pitch_rad = s.pitch_rad;
      out.segments.push_back(g);
      r += l;
      out.stations[n + 1].radius_m = r;
      for (int j : {n, n + 1}) {  // half the segment to each end station
        MyklestadStation& st = out.stations[j];
        st.mass_kg += 0.5 * s.mass_kg_m * l;
        st.torsion_inertia_kg_m2 += 0.5 * inertia;
        st.propeller_inertia_kg_m2 += 0.5 * prop;
        st.cg_moment_flap_kg_m += 0.5 * first * cos_b;
        st.cg_moment_lag_kg_m += 0.5 * first * sin_b;
        if (has_cf) {
          st.centrifugal_mass_kg = st.centrifugal_mass_kg.value_or(0.0) + 0.5 * m_cf * l;
          st.centrifugal_cg_moment_flap_kg_m =
              st.centrifugal_cg_moment_flap_kg_m.value_or(0.0) + 0.5 * first_cf * cos_b;
          st.centrifugal_cg_moment_lag_kg_m =
              st.centrifugal_cg_moment_lag_kg_m.value_or(0.0) + 0.5 * first_cf * sin_b;
        }
      }
    }
  }
  // Re-anchor the radii on the summed lengths exactly (no drift from repeated additions).
  for (int j = 0; j < n_segments; ++j)
    out.stations[j + 1].radius_m = out.stations[j].radius_m + out.segments[j].length_m;
  switch (blade.root.type) {
    case BeamRootType::kHingeless:
      out.root.type = MyklestadRootType::kCantilever;
      break;
    case BeamRootType::kArticulated:
      out.root.type = MyklestadRootType::kArticulated;
      out.root.lag_spring_Nm_rad = blade.root.lag_spring_Nm_rad;
      out.root.lag_damper_Nms_rad = blade.root.lag_damper_Nms_rad;
      break;
    case BeamRootType::kTeetering:
      out.root.type = MyklestadRootType::kTeeteringTeeter;
      break;
  }
  out.root.flap_spring_Nm_rad = blade.root.flap_spring_Nm_rad;
  out.root.pitch_spring_Nm_rad = blade.root.pitch_spring_Nm_rad;
  return out;
}

double myklestad_bending_determinant(const MyklestadBlade& blade, double omega_rad_s,
                                     double frequency_rad_s) {
  const Prepared p = prepare(blade, omega_rad_s);
  return determinants(p, mode_root_rows(blade.root, p), frequency_rad_s).bend;
}

double myklestad_torsion_determinant(const MyklestadBlade& blade, double omega_rad_s,
                                     double frequency_rad_s) {
  const Prepared p = prepare(blade, omega_rad_s);
  const Determinants d = determinants(p, mode_root_rows(blade.root, p), frequency_rad_s);
  return p.coupled ? d.bend : d.tors;
}

MyklestadModes myklestad_modes(const MyklestadBlade& blade, double omega_rad_s, int max_modes) {
  if (max_modes < 1) throw InputError({}, "a number of modes >= 1");
  const Prepared p = prepare(blade, omega_rad_s);
  const RootRows<double> rows = mode_root_rows(blade.root, p);
  // Frequency scales: lowest (start of the scan) and an upper bound of the lumped system's
  // spectrum (end of the scan), from the stiffest segment on the lightest station.
  double length = 0, mass = 0, inertia = 0, ei_min = 1e300, ei_max = 0, gj_min = 1e300, gj_max = 0,
         l_min = 1e300, m_min = 1e300, i_min = 1e300;
  for (const MyklestadSegment& g : blade.segments) {
    length += g.length_m;
    l_min = std::min(l_min, g.length_m);
    for (double ei : {g.ei_flap_Nm2, g.ei_lag_Nm2, g.ei_flap_outboard_Nm2, g.ei_lag_outboard_Nm2})
      if (ei > 0) ei_min = std::min(ei_min, ei), ei_max = std::max(ei_max, ei);
    for (double gj : {g.gj_Nm2, g.gj_outboard_Nm2})
      if (gj > 0) gj_min = std::min(gj_min, gj), gj_max = std::max(gj_max, gj);
  }
  for (std::size_t n = 0; n < p.mass.size(); ++n) {
    mass += p.mass[n];
    inertia += p.inertia[n];
    if (p.mass[n] > 0) m_min = std::min(m_min, p.mass[n]);
    if (p.inertia[n] > 0) i_min = std::min(i_min, p.inertia[n]);
  }
  if (!(mass > 0.0)) throw InputError({}, "a Myklestad blade with some mass > 0");
  const bool has_torsion = inertia > 0.0 && !p.coupled;  // coupled: one 5 × 5 determinant
  const double om2 = omega_rad_s * omega_rad_s;
  double w_low = std::sqrt(ei_min * length / mass) / (length * length);
  if (omega_rad_s > 0) w_low = std::min(w_low, std::abs(omega_rad_s));
  if (inertia > 0.0) w_low = std::min(w_low, std::sqrt(gj_min / (inertia * length)));
  double w_cap2 =
      (24.0 * ei_max / (l_min * l_min * l_min) + 4.0 * p.seg.front().t / l_min) / m_min + om2;
  if (inertia > 0.0) {
    double p_max = 0;
    for (double pr : p.propeller) p_max = std::max(p_max, std::abs(pr));
    w_cap2 = std::max(w_cap2, (4.0 * gj_max / l_min + p_max * om2) / i_min);
  }
  const double w_cap = 10.0 * std::sqrt(w_cap2);
  // Scan steps: 10% in ω below 0.1 ω_low (roots sparse there), then 2%; a close pair inside one
  // step (no sign change) is caught by the local-minimum test of roots_in_step.
  auto next = [&](double wv) { return wv * (wv < 0.1 * w_low ? 1.10 : 1.02); };
  auto fb = [&](double w) { return determinants(p, rows, w).bend; };
  auto ft = [&](double w) { return determinants(p, rows, w).tors; };
  std::vector<double> bend_roots, tors_roots;
  Sample bp{0, 0}, tp{0, 0};
  double w = 1e-4 * w_low;
  Determinants d0 = determinants(p, rows, w);
  Sample b0{w, d0.bend}, t0{w, d0.tors};
  while (static_cast<int>(bend_roots.size() + tors_roots.size()) < max_modes && w < w_cap) {
    w = next(w);
    const Determinants d1 = determinants(p, rows, w);
    const Sample b1{w, d1.bend}, t1{w, d1.tors};
    roots_in_step(fb, bp, b0, b1, bend_roots);
    if (has_torsion) roots_in_step(ft, tp, t0, t1, tors_roots);
    bp = b0;
    b0 = b1;
    tp = t0;
    t0 = t1;
  }
  std::vector<std::pair<double, bool>> all;
  for (double r : bend_roots) all.emplace_back(r, false);
  for (double r : tors_roots) all.emplace_back(r, true);
  std::sort(all.begin(), all.end());
  if (static_cast<int>(all.size()) > max_modes) all.resize(max_modes);
  MyklestadModes out;
  out.omega_rad_s = omega_rad_s;
  out.radius_m.resize(static_cast<Eigen::Index>(p.radius.size()));
  for (std::size_t n = 0; n < p.radius.size(); ++n) out.radius_m(n) = p.radius[n];
  for (const auto& [wr, tors] : all) out.modes.push_back(build_mode(p, rows, wr, tors));
  return out;
}

MyklestadModes myklestad_modes(const BeamBlade& blade, double omega_rad_s, int n_segments,
                               int max_modes) {
  MyklestadBlade mb = myklestad_blade(blade, n_segments);
  if (blade.root.type != BeamRootType::kTeetering)
    return myklestad_modes(mb, omega_rad_s, max_modes);
  // Teetering: antisymmetric (Eq. 46, teeter hinge) and symmetric (Eq. 45) families.
  MyklestadModes out = myklestad_modes(mb, omega_rad_s, max_modes);
  for (MyklestadMode& m : out.modes) m.symmetry = BeamModeSymmetry::kTeeter;
  mb.root.type = MyklestadRootType::kTeeteringCollective;
  for (MyklestadMode& m : myklestad_modes(mb, omega_rad_s, max_modes).modes) {
    m.symmetry = BeamModeSymmetry::kCollective;
    out.modes.push_back(std::move(m));
  }
  std::stable_sort(out.modes.begin(), out.modes.end(),
                   [](const MyklestadMode& a, const MyklestadMode& b) {
                     return a.frequency_rad_s < b.frequency_rad_s;
                   });
  if (static_cast<int>(out.modes.size()) > max_modes) out.modes.resize(max_modes);
  return out;
}

MyklestadForcedResponse myklestad_forced_response(const MyklestadBlade& blade, double omega_rad_s,
                                                  int harmonic, const MyklestadAirloads& loads) {
  if (harmonic < 0) throw InputError({}, "a harmonic number >= 0");
  Prepared p = prepare(blade, omega_rad_s);
  const Eigen::Index ns = static_cast<Eigen::Index>(p.mass.size());
  for (const Eigen::VectorXcd* v :
       {&loads.flap_force_N, &loads.lag_force_N, &loads.pitch_moment_Nm}) {
    if (v->size() != 0 && v->size() != ns)
      throw InputError(
          {}, "airload vectors with one entry per station (" + std::to_string(ns) + ") or empty");
    if (!v->allFinite()) throw InputError({}, "finite airload amplitudes");
  }
  if (loads.chord_m.size() != 0) {
    if (loads.chord_m.size() != ns)
      throw InputError({}, "a chord per station (" + std::to_string(ns) + ") or none");
    if (!std::isfinite(loads.air_density_kg_m3) || loads.air_density_kg_m3 < 0.0 ||
        !std::isfinite(loads.lift_slope_per_rad) || loads.lift_slope_per_rad < 0.0 ||
        !loads.chord_m.allFinite() || (loads.chord_m.array() < 0.0).any())
      throw InputError({}, "chords, air density and lift slope finite and >= 0");
    // Eq. 24: C_n = a c_n l_n (ρ/2)(Ω r_n), l_n the tributary span of station n.
    for (Eigen::Index n = 0; n < ns; ++n) {
      double l_n = 0.0;
      if (n > 0) l_n += 0.5 * p.seg[n - 1].l;
      if (n + 1 < ns) l_n += 0.5 * p.seg[n].l;
      p.aero_damping[n] = loads.lift_slope_per_rad * loads.chord_m(n) * l_n * 0.5 *
                          loads.air_density_kg_m3 * omega_rad_s * p.radius[n];
    }
  }
  const double w = harmonic * omega_rad_s;
  const LoadsView lv{&loads};
  const RootRows<cd> rows = root_rows<cd>(blade.root, w, p.radius[0], p.root_tension);
  const StateMat<cd> x = march<cd>(p, w, lv, nullptr);
  // Eq. 31 with the root conditions: B (A y + α) = 0 for the tip unknowns y.
  const Eigen::Matrix4cd a = rows.bend * x.leftCols<4>();
  const Eigen::Vector4cd rhs = -(rows.bend * x.col(kLoadCol));
  Eigen::JacobiSVD<Eigen::Matrix4cd> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& sv = svd.singularValues();
  const cd at = (rows.tors * x.col(4))(0);
  const cd bt = -(rows.tors * x.col(kLoadCol))(0);
  if (!p.coupled && (!(sv(3) > 1e-13 * sv(0)) || (std::abs(at) == 0.0 && std::abs(bt) != 0.0)))
    throw ConvergenceError("Myklestad forced response: the forcing frequency " + std::to_string(w) +
                           " rad/s is a natural frequency of the undamped blade");
  Eigen::Matrix<cd, 6, 1> tip;
  if (p.coupled) {  // c.g. offsets: bending and torsion rows solved together (5 × 5)
    Eigen::Matrix<cd, 5, 1> rhs5;
    rhs5.head<4>() = rhs;
    rhs5(4) = bt;
    // Dynamic size: g++ 12 -O2/-O3 reports a false -Wmaybe-uninitialized in the fixed-size
    // 5 × 5 complex JacobiSVD.
    const Eigen::MatrixXcd a5 = coupled_matrix(rows, x);
    Eigen::JacobiSVD<Eigen::MatrixXcd> svd5(a5, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::VectorXd sv5 = svd5.singularValues();
    if (!(sv5(4) > 1e-13 * sv5(0)))
      throw ConvergenceError("Myklestad forced response: the forcing frequency " +
                             std::to_string(w) +
                             " rad/s is a natural frequency of the undamped blade");
    tip.head<5>() = svd5.solve(Eigen::VectorXcd(rhs5));
  } else {
    tip.head<4>() = svd.solve(rhs);
    tip(4) = std::abs(at) == 0.0 ? cd(0.0) : bt / at;
  }
  tip(5) = 1.0;
  std::vector<StateMat<cd>> hist;
  march<cd>(p, w, lv, &hist);
  MyklestadForcedResponse r;
  r.frequency_rad_s = w;
  r.radius_m.resize(ns);
  Eigen::VectorXcd* fields[10] = {&r.flap_shear_N, &r.flap_moment_Nm, &r.flap_slope, &r.flap_m,
                                  &r.lag_shear_N,  &r.lag_moment_Nm,  &r.lag_slope,  &r.lag_m,
                                  &r.torque_Nm,    &r.twist_rad};
  for (int k = 0; k < kRows; ++k) fields[k]->resize(ns);
  for (Eigen::Index n = 0; n < ns; ++n) {
    r.radius_m(n) = p.radius[n];
    const Eigen::Matrix<cd, kRows, 1> s = hist[n] * tip;
    for (int k = 0; k < kRows; ++k) (*fields[k])(n) = s(k);
  }
  r.root_flap_shear_N = r.flap_shear_N(0);
  r.root_lag_shear_N = r.lag_shear_N(0);
  r.root_flap_moment_Nm = r.flap_moment_Nm(0);
  r.root_lag_moment_Nm = r.lag_moment_Nm(0);
  r.root_torque_Nm = r.torque_Nm(0);
  r.root_tension_N = p.root_tension;
  return r;
}

}  // namespace rotordyn::blade
