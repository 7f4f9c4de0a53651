// Elastic-blade aeroelastic rotor (seed 002 §II, notes 002 §1.3–1.8; docs/theory/
// aeroelastic-rotor.md): N blades, each a rotating beam (blade/beam_modes) reduced to its own
// selected rotating modes, modal equations
//   q'' + (C/Ω) q' + 2 G q' + (ω/Ω)² q = Q_aero(q, q', ψ) / Ω²        ( )' = d/dψ
// (mass-normalised modes, G the Coriolis matrix of the modes), section airloads by the
// blade-element model of the rotor module (rotor::section_airloads: tables with Mach, reverse
// flow, tip loss, seed 002 Eq. 7 damage) at the rotor's radial stations with the local elastic
// velocities, slopes and twist, uniform momentum or Drees linear inflow. Exposed as
// periodic::PeriodicSystem per blade and for all blades.
//
// Frames and signs (docs/conventions.md): analysis frame of a counter-clockwise rotor; rotating
// blade frame x radial out, y in the direction of rotation (lead), z up; beam v is the lag
// deflection (positive back), w flap (up), φ elastic twist (leading edge up). A clockwise rotor
// (RotorSpec::rotation) is solved as its mirror image and the hub loads are mirrored back (Fy,
// Mx, Mz change sign), as rotor::RotorModel does.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "rotordyn/blade/beam_modes.hpp"
#include "rotordyn/blade/modal_analysis.hpp"
#include "rotordyn/periodic/periodic_system.hpp"
#include "rotordyn/rotor/blade_element.hpp"
#include "rotordyn/rotor/rotor.hpp"

namespace rotordyn::aeroelastic {

/// Structure of one blade: the beam in SI units (modifiers already applied, e.g. with
/// blade::apply_modifiers), its root, and which rotating modes form the modal basis.
struct BladeStructureSpec {
  blade::BeamBlade beam;
  blade::ModeSelectionRule modes;    ///< default: the lowest 5 modes
  double modal_damping_ratio = 0.0;  ///< structural damping ζ_s added to every selected mode
  /// Aerodynamic damage of this blade (seed 002 Eq. 7, Table 3; docs/theory/aeroelastic-rotor.md,
  /// "Aerodynamic damage"): none when empty.
  std::optional<rotor::AeroDamage> aero_damage;
};

/// The elastic rotor: the rotor description supplies geometry (R, N, Ω, chord, twist, root
/// cut-out, rotation), aerodynamics (airfoils, AeroOptions) and the inflow model; the
/// structure and inertia fields of RotorSpec (hinge offset, springs, mass, δ3, blade_model) are
/// NOT used: the beams carry them. `blades` holds one entry (all blades identical) or
/// num_blades entries (blade k at azimuth ψ + 2πk/N, k = 0..N−1).
/// How the root moments of an articulated blade are formed (forces are always the span
/// integral of the aerodynamic and inertial loads).
enum class RootMoments {
  /// Span integral of the moments of all loads about the rotor centre (force summation). Exactly
  /// consistent with the modal equations' energy (mean Ω M_z = aerodynamic + damper power).
  kIntegrated,
  /// Articulated roots: about each hinge axis whose rotation the modal basis carries (a flap,
  /// lag or torsion mode is selected), the hinge transmits only its spring and damper moment
  /// (the rigid rotor's rule, rotor/response.cpp root_loads); the other components are the
  /// span integral; transferred to the centre with e r̂ × F. Hingeless roots: as kIntegrated.
  kHingeReaction,
};

struct ElasticRotorSpec {
  rotor::RotorSpec rotor;
  std::vector<BladeStructureSpec> blades;
  RootMoments root_moments = RootMoments::kIntegrated;
  /// Moderate-deflection foreshortening of the bent axis, u_F = −½∫(w_r² + v_r²) dρ (Hodges–
  /// Dowell; beam-element.md, Kinematics): in the c.g. positions of the inertial hub loads and in
  /// the Coriolis generalized forces (the flap–lag coupling 2Ωββ' of rigid blades). false: the
  /// linear model (the rigid rotor's small-angle kinematics have no foreshortening).
  bool foreshortening = true;
  int structural_gauss_points = 4;  ///< per beam element, for the inertial integrals (≥ 2)
  /// Inertial forcing of the undeformed blade in the modal equations: the propeller moment
  /// −Ω²(I_η − I_ζ) sin θ cos θ at the total pitch θ = θ_s + θ_c and the pitch inertia
  /// −I_cg Ω² θ_c'' on the twist of each mode (Eq. A10a), θ_c in the same terms of the inertial
  /// hub loads; and the centrifugal loads of the chordwise c.g. offset with the radial c.g.
  /// motion of the section rotation by the slopes in the c.g. kinematics (Eq. A10b). false: the
  /// modes are forced by the airloads only (the model before 2026-12-23).
  bool inertial_forcing = true;
};

/// One blade reduced to its modes: matrices of the modal equations (nondimensional by Ω, time
/// ψ) and the mode shapes sampled where the loads are integrated.
struct ModalBlade {
  std::vector<blade::BeamMode> modes;  ///< the selected modes (mass-normalised shapes)
  Eigen::VectorXd frequency_per_rev;   ///< ν_k = ω_k/Ω
  Eigen::MatrixXd stiffness;           ///< diag(ν_k²)
  Eigen::MatrixXd damping;             ///< (lag damper + structural) / Ω, symmetric
  Eigen::MatrixXd coriolis;  ///< G_kl = ∫ m P_k·(ẑ × P_l) dr (skew); enters as 2G q'
  double root_radius_m = 0.0;
  /// Articulated root: springs and damper of the beam root, root DOF shapes (per mode), and
  /// which hinge axes the selected modes carry (a mode of that kind is selected).
  blade::BeamRoot root;
  Eigen::VectorXd root_flap_slope, root_lag_slope, root_twist;  ///< w'(r0), v'(r0), φ(r0)
  bool carries_flap = false, carries_lag = false, carries_pitch = false;
  std::optional<rotor::AeroDamage> aero_damage;  ///< BladeStructureSpec::aero_damage (validated)
  std::vector<double> aero_damage_fraction;  ///< per station (rotor::damaged_fractions), if damaged
  // Aerodynamic stations (the rotor's, Nr): elastic-axis shapes per mode [m or rad per unit q].
  Eigen::MatrixXd u, v, w, dv, dw, phi;  ///< Nr × n_modes (v lag-positive; slopes d/dr)
  Eigen::VectorXd ac_offset_m;           ///< e_d at the station (ahead of the elastic axis)
  // Structural Gauss points (Ng): c.g. displacement per mode in the rotating frame.
  Eigen::VectorXd g_radius_m, g_weight_m, g_mass_kg_m, g_cg_lead_m, g_cg_up_m, g_pitch_rad;
  Eigen::VectorXd g_inertia_cg_kg_m;  ///< I_η + I_ζ about the c.g. (torsional rotary inertia)
  Eigen::VectorXd g_propeller_kg_m;   ///< I_η − I_ζ about the c.g. (propeller moment)
  Eigen::MatrixXd g_px, g_py, g_pz, g_phi;  ///< Ng × n_modes
  /// Part of g_px from the section's rotation by the bending slopes, e_lead v' − e_up w'
  /// (ElasticRotorSpec::inertial_forcing; zero without it), Ng × n_modes.
  Eigen::MatrixXd g_pr;
  /// Modal mass I + ΔM, ΔM = Σ m (u p_rᵀ + p_r uᵀ + p_r p_rᵀ) of the radial c.g. motion the beam
  /// mass matrix leaves out, and its inverse (identity without inertial_forcing).
  Eigen::MatrixXd mass, mass_inverse;
  /// Centrifugal forcing of the undeformed c.g. offset / Ω², Σ m (r p_r,k + e_lead P_y,k) (Eq.
  /// A10b; zero without inertial_forcing).
  Eigen::VectorXd offset_forcing;
  /// Eq. A10a span integrals ∫ (I_η − I_ζ) ½ sin 2θ_s φ_k, ∫ (I_η − I_ζ) ½ cos 2θ_s φ_k and
  /// ∫ I_cg φ_k dr [kg m²] (undeformed_inertial_forcing).
  Eigen::VectorXd propeller_forcing_sin, propeller_forcing_cos, pitch_inertia;
  /// Foreshortening tensor at each Gauss point: S_lm(r) = ∫_{r0}^{r} (w_l' w_m' + v_l' v_m') dρ,
  /// u_F = −½ qᵀ S q (n_modes × n_modes each).
  std::vector<Eigen::MatrixXd> g_foreshortening;
  int mode_count() const { return static_cast<int>(modes.size()); }
};

/// Immutable model: the rotor's aerodynamic stations plus one ModalBlade per distinct blade.
class ElasticRotor {
 public:
  /// Validates (InputError naming what is expected), computes and selects the modes.
  explicit ElasticRotor(ElasticRotorSpec spec);
  const ElasticRotorSpec& spec() const { return spec_; }
  const rotor::RotorModel& rotor() const { return rotor_; }
  int num_blades() const { return rotor_.num_blades(); }
  /// True when one structure is shared by all blades (spec.blades.size() == 1).
  bool identical_blades() const { return blades_.size() == 1; }
  /// Modal data of blade k (0 ≤ k < N); identical blades share one.
  const ModalBlade& blade(int k) const;
  /// Reference mass per unit length m0 for nondimensional loads (set by the caller;
  /// default: mass of blade 0 / its length).
  double reference_mass_kg_m() const { return m0_; }
  void set_reference_mass_kg_m(double m0);

 private:
  ElasticRotorSpec spec_;
  rotor::RotorModel rotor_;
  std::vector<ModalBlade> blades_;
  double m0_ = 0.0;
};

/// Flow and controls fixed during one periodic solve (nondimensional by ΩR).
struct FlowState {
  double mu = 0.0, lambda_c = 0.0;  ///< from the operating point (rotor conventions)
  double lambda_i = 0.0;            ///< mean induced inflow
  double kx = 0.0, ky = 0.0;        ///< Drees gradients (0: uniform)
  double density_kg_m3 = 1.225, speed_of_sound_m_s = 340.294;
  rotor::Controls controls;
};
/// μ and λ_c of an operating point, with λ_i and, for InflowModel::kDrees, Drees's gradients.
FlowState make_flow_state(const ElasticRotor& rotor, const rotor::OperatingPoint& op,
                          const rotor::Controls& controls, double lambda_i);

/// Loads of one blade at one azimuth from its modal state (time ψ), rotating frame.
struct BladeAzimuthLoads {
  Eigen::VectorXd generalized_force;  ///< Q_k / Ω² (per unit nondimensional time²)
  rotor::BladeRootLoads root;         ///< loads the blade exerts on the hub at the rotor centre
  double aerodynamic_power_W = 0.0;   ///< power of the airloads on the moving blade (inertial)
  double thrust_N = 0.0;              ///< Σ F_z dr (blade-element thrust of this blade)
  /// Noncirculatory airloads on (AeroOptions::noncirculatory): the modal apparent mass
  /// M_a = −∂(Q/Ω²)/∂q'' (n × n); the modal equations are (I + M_a) q'' = rhs
  /// (docs/theory/aeroelastic-rotor.md, "Noncirculatory (apparent-mass) airloads"). Empty when
  /// off.
  Eigen::MatrixXd apparent_mass;
};

/// Airloads (and, when qdd is given, inertial loads for `root`) of blade k at its own
/// azimuth psi_blade_rad. q, qd: modal displacements and d/dψ; qdd: d²/dψ² or nullptr (then
/// only generalized_force, aerodynamic_power_W and thrust_N are filled). With noncirculatory
/// airloads the loads hold the apparent-mass part −M_a q'' of the qdd given or, for nullptr,
/// of the q'' of the modal equations (modal_accelerations).
/// `airloads` (optional) receives per station {F_z, F_x, F_r, M_ea} [N/m, N m/m] in the
/// section axes (blade_element conventions), Nr × 4 (noncirculatory terms included).
BladeAzimuthLoads blade_azimuth_loads(const ElasticRotor& rotor, int k, const FlowState& flow,
                                      double psi_blade_rad, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& qd, const Eigen::VectorXd* qdd,
                                      Eigen::MatrixXd* airloads = nullptr);

/// q'' of blade k's modal equations at its own azimuth psi_blade_rad (what ElasticBladeSystem
/// derivative() returns as the second half of x'): (I + M_a) q'' = Q/Ω² − (C/Ω) q' − 2G q' −
/// ν² q (+ foreshortening Coriolis), M_a = 0 without noncirculatory airloads.
Eigen::VectorXd modal_accelerations(const ElasticRotor& rotor, int k, const FlowState& flow,
                                    double psi_blade_rad, const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& qd);

/// Eq. A10 / Ω²: generalized forces of the inertial pitch moments of the undeformed blade `blade`
/// at its own azimuth psi_blade_rad, every section at the pitch θ = θ_s(r) + θ_c(ψ) (θ_s: the beam
/// element's pitch; θ_c = θ0 + θ1c cos ψ + θ1s sin ψ): −Ω²[(I_η − I_ζ) sin θ cos θ + I_cg θ_c'']
/// on the twist φ_k of each mode.
Eigen::VectorXd undeformed_inertial_forcing(const ModalBlade& blade,
                                            const rotor::Controls& controls, double psi_blade_rad);

/// Generalized Coriolis force of the foreshortening (ElasticRotorSpec::foreshortening) / Ω²,
/// added to q'' in the modal equations (docs/theory/aeroelastic-rotor.md, Eq. A1b).
Eigen::VectorXd foreshortening_coriolis(const ModalBlade& blade, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& qd);

/// Blade k as a PeriodicSystem in the reference azimuth ψ (blade k sits at ψ + 2πk/N).
/// States [q; q'] of its n_k modes. The rotor must outlive it.
class ElasticBladeSystem : public periodic::PeriodicSystem {
 public:
  ElasticBladeSystem(const ElasticRotor& rotor, int blade, const FlowState& flow);
  int state_dimension() const override;
  void derivative(double psi_rad, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xdot) const override;
  double blade_azimuth_offset_rad() const { return offset_; }

 private:
  const ElasticRotor* rotor_;
  int blade_;
  FlowState flow_;
  double offset_;
};

/// All N blades in one PeriodicSystem (dissimilar blades; multi-blade formulation, seed 002
/// §IV line 245): state [blade 0 [q; q'], blade 1 [q; q'], …] in the reference azimuth ψ.
class ElasticRotorSystem : public periodic::PeriodicSystem {
 public:
  ElasticRotorSystem(const ElasticRotor& rotor, const FlowState& flow);
  int state_dimension() const override { return dimension_; }
  void derivative(double psi_rad, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xdot) const override;
  int blade_offset(int k) const { return offsets_[static_cast<std::size_t>(k)]; }

 private:
  std::vector<ElasticBladeSystem> blades_;
  std::vector<int> offsets_;
  int dimension_ = 0;
};

/// Element e's 15 local DOFs (beam_element.hpp order) of every mode, 15 × modes.size(), from the
/// modes' global shape vectors of a beam with n_elements elements.
Eigen::Matrix<double, blade::kBeamElementDofs, Eigen::Dynamic> modal_element_shapes(
    const std::vector<blade::BeamMode>& modes, int n_elements, int e);

/// A beam given in seed 002's nondimensional units (m0 = Ω = R = 1) in SI: lengths × R, mass ×
/// m0, bending/torsion stiffness × m0Ω²R⁴, EA × m0Ω²R², root springs × m0Ω²R³, lag damper ×
/// m0ΩR³.
blade::BeamBlade dimensional_beam(const blade::BeamBlade& nondimensional, double m0_kg_m,
                                  double omega_rad_s, double radius_m);

}  // namespace rotordyn::aeroelastic
