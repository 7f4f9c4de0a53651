// International Standard Atmosphere, troposphere and lower stratosphere
// (docs/theory/atmosphere.md).
//
// Source: ISO 2533:1975 "Standard Atmosphere" = ICAO Doc 7488/3 (identical below 32 km).
// Altitudes are geopotential (H) unless a name says `geometric`. Valid range: H from
// kMinAltitude_m (-2 km, the lower end of ISO 2533's tables) to kMaxAltitude_m (20 km, the
// top of the isothermal layer); temperature offsets within +-kMaxTemperatureOffset_K.
//
// Error policy: these functions do not know where their arguments came from, so they do not
// raise rotordyn::InputError. Callers that read altitudes or offsets from a case file check
// them against the documented range (io::Range::closed(kMinAltitude_m, kMaxAltitude_m)) and
// report the key. An argument outside the range, or NaN, is a programming error and throws
// std::domain_error (exit status 3 in the command line), never a silently extrapolated value.
#pragma once

namespace rotordyn::atmosphere {

// ---- constants of ISO 2533 / ICAO Doc 7488 (section 2 of both) ---------------------------
inline constexpr double kGasConstant_J_per_kgK = 287.05287;   ///< specific gas constant of air R
inline constexpr double kStandardGravity_m_per_s2 = 9.80665;  ///< g0
inline constexpr double kHeatCapacityRatio = 1.4;             ///< gamma = cp/cv
inline constexpr double kSeaLevelTemperature_K = 288.15;      ///< T0
inline constexpr double kSeaLevelPressure_Pa = 101325.0;      ///< p0
inline constexpr double kEarthRadius_m = 6356766.0;           ///< r0, for geopotential altitude
inline constexpr double kSutherlandBeta_kg_per_msK05 = 1.458e-6;  ///< beta_s in Sutherland's law
inline constexpr double kSutherlandTemperature_K = 110.4;         ///< S in Sutherland's law

/// Temperature gradient of the troposphere, dT/dH = -6.5 K/km (written as the positive lapse).
inline constexpr double kTroposphereLapse_K_per_m = 0.0065;
/// Tropopause (base of the isothermal layer) and top of the modelled range.
inline constexpr double kTropopauseAltitude_m = 11000.0;
inline constexpr double kMinAltitude_m = -2000.0;
inline constexpr double kMaxAltitude_m = 20000.0;
/// Largest |Delta T| accepted for hot/cold days (keeps T > 100 K everywhere in range).
inline constexpr double kMaxTemperatureOffset_K = 100.0;

/// State of the air at one altitude. All SI.
struct AirState {
  double temperature_K = 0.0;
  double pressure_Pa = 0.0;
  double density_kg_per_m3 = 0.0;
  double speed_of_sound_m_per_s = 0.0;
  double dynamic_viscosity_Pa_s = 0.0;
  double kinematic_viscosity_m2_per_s = 0.0;
};

/// ISA at geopotential altitude `altitude_m`, optionally on a non-standard day.
///
/// Temperature offset (hot/cold day, `temperature_offset_K` = Delta T): the pressure is the
/// standard pressure at that geopotential altitude (the usual "ISA + Delta T" convention of
/// performance manuals, which keeps pressure altitude = geopotential altitude), the
/// temperature is T_ISA(H) + Delta T, and the density follows from the gas law
/// rho = p / (R T). Speed of sound and viscosity use the offset temperature.
AirState isa(double altitude_m, double temperature_offset_K = 0.0);

/// Standard temperature T(H) [K]: T0 - L H below 11 km, 216.65 K above (ISO 2533).
double standard_temperature_K(double altitude_m);
/// Standard pressure p(H) [Pa]: hydrostatic equation integrated with the gas law, power law
/// in the troposphere, exponential in the isothermal layer (ISO 2533).
double standard_pressure_Pa(double altitude_m);
/// Standard density rho(H) [kg/m^3] = p(H) / (R T(H)).
double standard_density_kg_per_m3(double altitude_m);

/// Speed of sound a = sqrt(gamma R T) [m/s] at any temperature > 0 K.
double speed_of_sound_m_per_s(double temperature_K);
/// Dynamic viscosity by Sutherland's law, mu = beta_s T^1.5 / (T + S) [Pa s] (ISO 2533).
double sutherland_viscosity_Pa_s(double temperature_K);

/// Density altitude: the geopotential altitude of the standard atmosphere whose density is
/// `density_kg_per_m3` (closed-form inverse of standard_density_kg_per_m3). The density must
/// lie between the standard densities at kMaxAltitude_m and kMinAltitude_m.
double density_altitude_m(double density_kg_per_m3);
/// Pressure altitude: the geopotential altitude of the standard atmosphere with that pressure.
double pressure_altitude_m(double pressure_Pa);

/// Geopotential altitude H = r0 h / (r0 + h) from geometric altitude h (ISO 2533).
double geopotential_from_geometric_m(double geometric_altitude_m);
/// Geometric altitude h = r0 H / (r0 - H) from geopotential altitude H (ISO 2533).
double geometric_from_geopotential_m(double geopotential_altitude_m);

}  // namespace rotordyn::atmosphere
