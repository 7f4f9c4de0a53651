// Extended Myklestad transfer-matrix method for a rotating, twisted blade (seed 001 Eqs 21–31,
// Appendix B; notes 001 §1.9–1.10; docs/theory/myklestad.md): lumped masses at stations,
// massless field segments whose flatwise/edgewise flexibilities are rotated by the local pitch,
// centrifugal tension from the outboard masses, plus a Holzer torsion transfer with the
// propeller-moment stiffening. Natural frequencies by a determinant root search in ω, complex
// forced response at nΩ with the flatwise aerodynamic damping of Eq. 24, and the root
// boundary conditions of seed 001 Eqs 32 and 45–50.
//
// Frame and signs (docs/conventions.md): Z = w flatwise deflection, up; X = v edgewise
// deflection, positive lagging (against the rotation); φ elastic twist, leading edge up;
// pitch β leading edge up. Slopes are d/dr. Moments M = EI·(deflection)'' and shears
// S = −dM/dr (the transverse force on the part outboard of a section, external and D'Alembert
// forces included). SI units; radii from the rotor centre.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <optional>
#include <vector>

#include "rotordyn/blade/beam_modes.hpp"

namespace rotordyn::blade {

/// Lumped station n (0 = root … N = tip).
struct MyklestadStation {
  double radius_m = 0.0;
  double mass_kg = 0.0;                ///< m_n (seed 001 Eqs 21–23)
  double torsion_inertia_kg_m2 = 0.0;  ///< I_n = Σ m k_m² l, polar mass moment about the e.a.
  /// Propeller-moment inertia P_n = Σ m (k_m2² − k_m1²) cos 2β l: centrifugal torsion stiffness
  /// P_n Ω² (Bielawa, Rotary Wing Structural Dynamics and Aeroelasticity, §4).
  double propeller_inertia_kg_m2 = 0.0;
  /// First moments of the c.g. offset e_g (ahead of the elastic axis) at pitch β:
  /// s_F = Σ m e_g cosβ l couples Z and φ, s_E = Σ m e_g sinβ l couples X and φ (the c.g. moves
  /// by (Z + e_g cosβ φ, X + e_g sinβ φ) in (up, lag)). Zero in seed 001 (e.a. = c.g.).
  double cg_moment_flap_kg_m = 0.0;
  double cg_moment_lag_kg_m = 0.0;
  /// Mass and first moments that generate the centrifugal (Ω²) terms — tension (Eq. 21), spin
  /// softening, c.g.-offset terms — when they differ from the inertial ones (the FE option
  /// BeamSection::centrifugal_mass_kg_m of seed 002's damage study). Unset: the inertial values.
  std::optional<double> centrifugal_mass_kg;
  std::optional<double> centrifugal_cg_moment_flap_kg_m;
  std::optional<double> centrifugal_cg_moment_lag_kg_m;
};

/// Massless field segment between stations n (inboard) and n+1 (outboard). Stiffness is
/// (EI)_n over the inboard length l − η and (EI)_{n+1} over the length η next to station n+1,
/// the one discontinuity of seed 001 Appendix B (Eqs B1–B3); η = 0 is a uniform segment.
struct MyklestadSegment {
  double length_m = 0.0;              ///< l_{n,n+1}
  double outboard_length_m = 0.0;     ///< η_{n,n+1}, 0 ≤ η ≤ l
  double ei_flap_Nm2 = 0.0;           ///< (EI_y)_n, flatwise principal axis (normal to the chord)
  double ei_lag_Nm2 = 0.0;            ///< (EI_z)_n, chordwise principal axis
  double gj_Nm2 = 0.0;                ///< (GJ)_n
  double ei_flap_outboard_Nm2 = 0.0;  ///< (EI_y)_{n+1} over η (used only when η > 0)
  double ei_lag_outboard_Nm2 = 0.0;   ///< (EI_z)_{n+1} over η
  double gj_outboard_Nm2 = 0.0;       ///< (GJ)_{n+1} over η
  double pitch_rad = 0.0;             ///< β: pretwist + collective, leading edge up (Appendix B)
};

/// Root boundary-condition sets of seed 001 for infinite hub impedance (Eqs 32, 45–50). The
/// root state is taken just inboard of station 0 (its mass included). Springs K and dampers C
/// act as M_0 = (K + iωC) θ_0 and S_0 = (K + iωC) Z_0; all default to zero, which gives the
/// seed's equations literally. Natural frequencies use the springs and drop the dampers.
enum class MyklestadRootType {
  /// Eq. 47 rigid (hingeless) rotor, = Eq. 45 teetering rotor at harmonics 0, b, 2b, …:
  /// θ^F = Z = θ^E = X = 0; torsion clamped, φ_0 = 0.
  kCantilever,
  /// Eq. 32 articulated with lag damper, Eq. 48 with centering (lag) spring, plus a flap
  /// spring: M^F = (K_β + iωC_β) θ^F, Z = 0, M^E = (K_ζ + iωC_ζ) θ^E, X = 0.
  kArticulated,
  /// Eq. 49 freely flapping blade with chordwise restraint, = Eq. 46 teetering rotor at the
  /// other harmonics: M^F = (K_β + iωC_β) θ^F, Z = 0, θ^E = 0, X = 0.
  kFlapHingeChordwiseClamped,
  /// Eq. 50 articulated blade with vertical spring and damper at the hinge:
  /// M^F = (K_β + iωC_β) θ^F, S^F = (K_v + iωC_v) Z, M^E = (K_ζ + iωC_ζ) θ^E, X = 0.
  kArticulatedVerticalSpring,
  /// Teetering rotor, antisymmetric (teeter) motion: Eq. 46 with the teeter hinge at the rotor
  /// centre and a rigid massless hub arm out to station 0 (radius r_0):
  /// Z = r_0 θ^F, M^F + r_0 S^F − T_0 Z = (K_β + iωC_β) θ^F (moment about the teeter hinge,
  /// Eq. 25 over the arm), θ^E = X = 0; torsion Q_0 = K_φ φ_0. r_0 = 0 gives Eq. 46 literally.
  kTeeteringTeeter,
  /// Teetering rotor, symmetric (collective) motion, Eq. 45: θ^F = Z = θ^E = X = 0; torsion
  /// on the pitch spring Q_0 = K_φ φ_0 (unlike kCantilever).
  kTeeteringCollective,
};

struct MyklestadRoot {
  MyklestadRootType type = MyklestadRootType::kCantilever;
  double flap_spring_Nm_rad = 0.0, flap_damper_Nms_rad = 0.0;  ///< K_β, C_β
  double lag_spring_Nm_rad = 0.0, lag_damper_Nms_rad = 0.0;    ///< K_ζ (K_s Eq. 48), C_D (Eq. 32)
  double vertical_spring_N_m = 0.0, vertical_damper_Ns_m = 0.0;  ///< K_v, C_d (Eq. 50)
  /// Torsion for every type but kCantilever: Q_0 = K_φ φ_0 (pitch-link stiffness).
  double pitch_spring_Nm_rad = 0.0;
};

/// Root condition of a teetering rotor with `blade_count` blades at harmonic n (seed 001
/// Eqs 45, 46): kTeeteringCollective for n = 0, b, 2b, …, kTeeteringTeeter otherwise.
MyklestadRootType teetering_root_type(int harmonic, int blade_count);

/// N + 1 stations root→tip and the N segments between them.
struct MyklestadBlade {
  std::vector<MyklestadStation> stations;
  std::vector<MyklestadSegment> segments;  ///< segments[n] joins stations n and n+1
  MyklestadRoot root;
};

/// Lumps a finite-element blade (piecewise-constant elements root→tip) into `n_segments`
/// uniform-stiffness segments that subdivide the elements (each element gets at least one,
/// in proportion to its length, equal lengths inside it); each segment's mass, m k_m² and
/// propeller inertia and c.g. first moments go half to each end station (centrifugal mass
/// likewise). Root: kHingeless → kCantilever; kArticulated → kArticulated with the same flap,
/// lag and pitch springs and the lag damper; kTeetering → kTeeteringTeeter (myklestad_modes on a
/// BeamBlade adds the kTeeteringCollective family itself).
/// Throws InputError when n_segments < number of elements, for a tension-axis offset (the
/// bending stiffness must be about the elastic axis) or a pitch–flap coupling δ3 (not modelled).
/// The aerodynamic-centre offset does not enter the structure and is ignored.
MyklestadBlade myklestad_blade(const BeamBlade& blade, int n_segments);

/// Slope per unit moment v, slope per unit load u (= deflection per unit moment) and deflection
/// per unit load g of one segment in one principal plane (seed 001 Eqs B1–B3).
struct SegmentFlexibility {
  double v = 0.0, u = 0.0, g = 0.0;
};
SegmentFlexibility segment_flexibility(double length_m, double outboard_length_m,
                                       double ei_inboard_Nm2, double ei_outboard_Nm2);

/// One natural mode. Shapes at the stations root→tip, normalised to unit modal mass
/// Σ m (Z² + X²) + I φ² = 1, signed so that the dominant field is ≥ 0 at the tip.
struct MyklestadMode {
  BeamModeSymmetry symmetry = BeamModeSymmetry::kSingleBlade;  ///< teeter/collective family
  double frequency_rad_s = 0.0;
  double frequency_Hz = 0.0;
  double frequency_per_rev = 0.0;           ///< ω/Ω (0 when Ω = 0)
  BeamModeKind kind = BeamModeKind::kFlap;  ///< kFlap, kLag or kTorsion (never kAxial)
  /// Kinetic-energy fractions Σ m Z², Σ m X², Σ I φ² over their sum.
  double flap_fraction = 0.0, lag_fraction = 0.0, torsion_fraction = 0.0;
  Eigen::VectorXd flap_m, lag_m, twist_rad;  ///< Z, X, φ at the stations
  Eigen::VectorXd flap_slope, lag_slope;     ///< θ^F, θ^E
  Eigen::VectorXd flap_moment_Nm, lag_moment_Nm;
};

struct MyklestadModes {
  double omega_rad_s = 0.0;
  Eigen::VectorXd radius_m;          ///< station radii, root→tip
  std::vector<MyklestadMode> modes;  ///< increasing frequency
};

/// Lowest natural modes (at most max_modes ≥ 1) at rotor speed Ω: the bending determinant
/// (4 × 4, twist-coupled flatwise/edgewise) and the torsion determinant — one 5 × 5
/// determinant when c.g. offsets couple them — are scanned in ω (tip columns orthonormalised
/// at every station, docs/theory/myklestad.md "Conditioning") and their sign changes refined
/// by Brent's method (seed 001 L1321–1333, method of its Ref. 7).
/// Undamped: dampers and aerodynamic damping are left out. Modes at ω ≤ 0 (rigid-body or
/// divergent) are not reported. Throws InputError for bad blade data.
MyklestadModes myklestad_modes(const MyklestadBlade& blade, double omega_rad_s, int max_modes);
/// Same, on the finite-element blade lumped by myklestad_blade(blade, n_segments); a teetering
/// root gives both the teeter and the collective families, merged in frequency order.
MyklestadModes myklestad_modes(const BeamBlade& blade, double omega_rad_s, int n_segments,
                               int max_modes);

/// Boundary determinant D(ω) of the bending (4 × 4) or torsion (1 × 1) problem (without c.g.
/// offsets; with them the coupled 5 × 5 one is returned by both): real and finite for every ω
/// (D / Π|det R| of the orthonormalised march: the roots of D, no poles). Exposed for tests.
double myklestad_bending_determinant(const MyklestadBlade& blade, double omega_rad_s,
                                     double frequency_rad_s);
double myklestad_torsion_determinant(const MyklestadBlade& blade, double omega_rad_s,
                                     double frequency_rad_s);

/// Harmonic airloads at one frequency, complex amplitudes per station (root→tip), in the
/// project convention x(t) = Re(X e^{iωt}), X = x_c − i x_s (docs/conventions.md; seed 001's
/// A + jB ↔ A sin + B cos is X = B − iA). Empty vectors mean zero load.
struct MyklestadAirloads {
  Eigen::VectorXcd flap_force_N;     ///< F_n + j f_n of Eq. 22, up
  Eigen::VectorXcd lag_force_N;      ///< D_n + j d_n of Eq. 23, in the lag (+X) direction
  Eigen::VectorXcd pitch_moment_Nm;  ///< nose-up moment about the elastic axis
  /// Eq. 24 flatwise aerodynamic damping C_n = a c_n l_n (ρ/2) Ω r_n, l_n the station's
  /// tributary span. Empty chord: no aerodynamic damping.
  Eigen::VectorXd chord_m;
  double air_density_kg_m3 = 0.0;
  double lift_slope_per_rad = 5.73;  ///< seed 001 L664
};

struct MyklestadForcedResponse {
  double frequency_rad_s = 0.0;
  Eigen::VectorXd radius_m;
  /// Complex amplitudes at the stations (shears and torque just inboard of each station).
  Eigen::VectorXcd flap_m, lag_m, flap_slope, lag_slope, twist_rad;
  Eigen::VectorXcd flap_moment_Nm, lag_moment_Nm, flap_shear_N, lag_shear_N, torque_Nm;
  /// Root loads (element 0 of the arrays above): what the hub applies to hold the blade is
  /// their negative.
  std::complex<double> root_flap_shear_N, root_lag_shear_N, root_flap_moment_Nm, root_lag_moment_Nm,
      root_torque_Nm;
  double root_tension_N = 0.0;  ///< steady centrifugal tension T_0 (Eq. 21)
};

/// Forced response at harmonic n (ω = nΩ, n ≥ 0) to the given airloads (seed 001 Eqs 21–31 in
/// complex form, root conditions with their dampers, solved for the four tip unknowns).
/// Throws InputError for bad input and ConvergenceError when ω is a natural frequency of the
/// undamped system (singular boundary matrix).
MyklestadForcedResponse myklestad_forced_response(const MyklestadBlade& blade, double omega_rad_s,
                                                  int harmonic, const MyklestadAirloads& loads);

}  // namespace rotordyn::blade
