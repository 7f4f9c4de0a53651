// The case-file schema (docs/case-files.md, "Sections"): reads a loaded io::CaseFile into the
// plain physics structs the analyses take. This is the only place that knows both the YAML
// keys and the physics types; io/ knows no physics and the physics modules know no YAML.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rotordyn/io/case_reader.hpp"
#include "rotordyn/rotor/rotor.hpp"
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
};

/// `airframe:` — what free-flight trim needs of the helicopter.
struct AirframeSpec {
  bool present = false;
  trim::Helicopter helicopter;
};

/// `trim:` — which trim and how.
struct TrimSpec {
  enum class Kind { kNone, kWindTunnel, kFreeFlight };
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
};

/// `output:` — which files to write besides results.json.
struct OutputSpec {
  bool histories = true;    ///< azimuth histories (blade motion, root loads, hub loads)
  bool airload_map = true;  ///< (r, ψ) airload map
  bool spanwise = true;     ///< spanwise distributions at 4 azimuths
};

/// A whole case, validated and in SI.
struct CaseSpec {
  std::string name;
  std::string description;
  std::vector<std::string> analyses;  ///< `analysis:` — "trim" or "response"
  AtmosphereSpec atmosphere;
  rotor::RotorSpec rotor;
  FlightSpec flight;
  AirframeSpec airframe;
  TrimSpec trim;
  rotor::Controls controls;         ///< `controls:` (response at fixed controls; trim start)
  rotor::ResponseOptions response;  ///< `response:`
  OutputSpec output;
  nlohmann::json understood;  ///< the case as understood, SI (rotordyn check)
};

/// Reads every section of a loaded case; throws InputError naming file, line, key and what
/// was expected. Unknown keys anywhere are errors.
CaseSpec read_case(io::CaseFile& file);

/// The airfoil described by one `airfoil:` mapping: `{table: FILE}` (C81, free-format C81 or
/// polar) or `{model: linear, lift_slope: ..., ...}`.
airfoil::AirfoilPtr read_airfoil(const io::Section& section);

}  // namespace rotordyn::spec
