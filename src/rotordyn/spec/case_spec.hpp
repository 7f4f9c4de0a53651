// The case-file schema (docs/case-files.md, "Sections"): reads a loaded io::CaseFile into the
// plain physics structs the analyses take. This is the only place that knows both the YAML
// keys and the physics types; io/ knows no physics and the physics modules know no YAML.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rotordyn/blade/beam_modes.hpp"
#include "rotordyn/blade/section_modifiers.hpp"
#include "rotordyn/io/case_reader.hpp"
#include "rotordyn/rotor/rotor.hpp"
#include "rotordyn/spec/aeroelastic_spec.hpp"
#include "rotordyn/spec/vehicle_spec.hpp"
#include "rotordyn/trim/trim.hpp"

namespace rotordyn::spec {

/// `atmosphere:` — ISA with a temperature offset, or a density given directly.
struct AtmosphereSpec {
  double altitude_m = 0.0;
  double temperature_offset_K = 0.0;
  // resolved values (ISA, or the given density with the ISA speed of sound)
  double density_kg_m3 = 1.225;
  double temperature_K = 288.15;
  double speed_of_sound_m_s = 340.294;
};

/// `flight:` — the flight condition.
struct FlightSpec {
  /// Free-stream speed V. Given as `speed`, or as `mu` (wind tunnel: V = μ ΩR / cos α_s, so
  /// that μ = V cos α_s / ΩR exactly; free flight: V = μ ΩR, the trimmed μ is reported).
  double airspeed_m_s = 0.0;
  std::optional<double> mu_given;
  double alpha_shaft_rad = 0.0;  ///< wind tunnel: given shaft angle, positive forward tilt
  double phi_shaft_rad = 0.0;    ///< wind tunnel: lateral shaft tilt
  double climb_speed_m_s = 0.0;  ///< axial flight (hover/climb/descent)
  double flight_path_rad = 0.0;  ///< propulsive trim: flight-path angle θ_FP, climb positive
};

/// `airframe:` — what free-flight trim needs of the helicopter.
struct AirframeSpec {
  bool present = false;
  trim::Helicopter helicopter;
};

/// `trim:` — which trim and how.
struct TrimSpec {
  /// kPropulsive: the coupled trim of the elastic rotor and helicopter (seed 002 Eqs 2–6; its
  /// options are in AeroelasticSpec::propulsive).
  enum class Kind { kNone, kWindTunnel, kFreeFlight, kPropulsive };
  Kind kind = Kind::kNone;
  trim::ThrustTarget thrust_target = trim::ThrustTarget::kCTOverSigma;
  double thrust_value = 0.0;  ///< C_T or C_T/σ (a thrust in N is converted to C_T)
  trim::MomentTarget moment_target = trim::MomentTarget::kZeroFlapping;
  double pitch_moment_Nm = 0.0;
  double roll_moment_Nm = 0.0;
  bool lateral = true;
  trim::TrimOptions options;
  rotor::Controls initial;
  std::optional<double> initial_alpha_shaft_rad;
  /// `compare:` — wind-tunnel trim methods to run side by side from the same start (issue 5
  /// study): conventional, sequential-shooting, parallel-shooting, harmonic-balance, autopilot,
  /// newton-broyden (docs/theory/trim.md, "Comparing trim methods").
  std::vector<std::string> compare;
};

/// `output:` — which files to write besides results.json.
struct OutputSpec {
  bool histories = true;    ///< azimuth histories (blade motion, root loads, hub loads)
  bool airload_map = true;  ///< (r, ψ) airload map
  bool spanwise = true;     ///< spanwise distributions at 4 azimuths
};

/// `rotor.structure:` — the elastic blade (docs/case-files.md, "rotor.structure").
struct StructureSpec {
  bool present = false;
  bool nondimensional = false;       ///< the file gave seed 002 style numbers
  double reference_mass_kg_m = 0.0;  ///< m0 (nondimensional input only)
  blade::BeamBlade blade;            ///< the undamaged blade, root to tip, SI
  /// Modifiers per blade (index 0 = blade 1), from `damage:`; empty = identical blades.
  std::vector<std::vector<blade::SpanModifier>> modifiers;
  /// Blade k (0-based) with its modifiers applied.
  blade::BeamBlade blade_for(int k) const;
  bool blade_modified(int k) const;
};

/// `modes:` — options of the `modes` analysis.
struct ModesSpec {
  std::string method = "finite_element";  ///< "finite_element" or "myklestad"
  /// Myklestad only: number of transfer-matrix segments (stations − 1) over the blade.
  int stations = 60;
  /// Where `method` and `stations` were given (or the `modes` section), for errors the
  /// analysis finds in the blade (e.g. δ3 with method myklestad).
  SourceLocation method_location, stations_location;
  int count = 10;  ///< modes computed and reported per blade
  /// Modal-reduction selection: the lowest `select_count` modes, or those below
  /// `select_max_per_rev`, or the lowest n of each type (flap, lag, torsion, axial).
  enum class Selection { kCount, kMaxFrequency, kByType };
  Selection selection = Selection::kCount;
  int select_count = 5;
  double select_max_per_rev = 0.0;
  std::array<int, 4> select_by_type{0, 0, 0, 0};  ///< flap, lag, torsion, axial
  bool shapes = true;                             ///< mode-shape CSV files
  bool fan_plot = true;
  double fan_max_speed_ratio = 1.2;
  int fan_speeds = 25;
  /// Draw the 1..n/rev lines; 0: up to the highest mode at the top speed (at least N).
  int fan_per_rev_lines = 0;
};

/// `stability:` — options of the `stability` analysis (Floquet analysis of the blade about the
/// trimmed or given periodic response; docs/theory/floquet.md).
struct StabilitySpec {
  std::string method = "integrated";  ///< "integrated" (variational equations) or "hsu"
  int steps = 52;                     ///< Hsu: azimuth steps per revolution (seed 004: 52)
  int series_order = 4;               ///< Hsu: exp(AΔψ) series order (0: exact exponential)
  double tolerance = 1e-10;           ///< integrated: error target on Φ(2π)
};

/// A whole case, validated and in SI.
struct CaseSpec {
  std::string name;
  std::string description;
  std::vector<std::string> analyses;  ///< `analysis:` — "trim", "response", "modes", "stability"
  AtmosphereSpec atmosphere;
  rotor::RotorSpec rotor;
  FlightSpec flight;
  AirframeSpec airframe;
  TrimSpec trim;
  rotor::Controls controls;         ///< `controls:` (response at fixed controls; trim start)
  rotor::ResponseOptions response;  ///< `response:`
  OutputSpec output;
  StructureSpec structure;  ///< rotor.structure (present = false without one)
  ModesSpec modes;          ///< `modes:`
  StabilitySpec stability;  ///< `stability:`
  /// `aeroelastic:` (elastic-blade rotor, issue 6), with `damage:`, `helicopter:` and the
  /// propulsive trim options; present = false for the rigid-blade rotor.
  AeroelasticSpec aeroelastic;
  /// A flight-dynamics case (`vehicle:` section, issue 7): then only `atmosphere`, `analyses`
  /// and this are set, and the analyses are those of flight_analysis_names().
  std::optional<VehicleCaseSpec> vehicle;
  nlohmann::json understood;  ///< the case as understood, SI (rotordyn check)
};

/// The operating point of `flight:` and `atmosphere:` (wind-tunnel shaft angles; a trim that
/// solves for the attitude replaces them).
rotor::OperatingPoint operating_point(const CaseSpec& spec);

/// Reads every section of a loaded case; throws InputError naming file, line, key and what
/// was expected. Unknown keys anywhere are errors.
CaseSpec read_case(io::CaseFile& file);

/// The airfoil described by one `airfoil:` mapping: `{table: FILE}` (C81, free-format C81 or
/// polar) or `{model: linear, lift_slope: ..., ...}`.
airfoil::AirfoilPtr read_airfoil(const io::Section& section);

}  // namespace rotordyn::spec
