// ISA troposphere and lower stratosphere (docs/theory/atmosphere.md; ISO 2533 / ICAO Doc 7488).
#include "rotordyn/atmosphere/isa.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace rotordyn::atmosphere {
namespace {

// Exponent of the troposphere power law, n = g0 / (L R) = 5.25588: p/p0 = (T/T0)^n.
constexpr double kPowerLawExponent =
    kStandardGravity_m_per_s2 / (kTroposphereLapse_K_per_m * kGasConstant_J_per_kgK);
constexpr double kTropopauseTemperature_K =
    kSeaLevelTemperature_K - kTroposphereLapse_K_per_m * kTropopauseAltitude_m;  // 216.65 K
// Scale height of the isothermal layer, R T11 / g0 [m].
constexpr double kStratosphereScaleHeight_m =
    kGasConstant_J_per_kgK * kTropopauseTemperature_K / kStandardGravity_m_per_s2;

void check_altitude(double altitude_m, const char* function) {
  if (!(altitude_m >= kMinAltitude_m && altitude_m <= kMaxAltitude_m)) {
    throw std::domain_error(fmt::format(
        "rotordyn::atmosphere::{}: geopotential altitude {} m is outside the modelled ISA range "
        "[{}, {}] m (callers must validate altitudes)",
        function, altitude_m, kMinAltitude_m, kMaxAltitude_m));
  }
}

void check_temperature(double temperature_K, const char* function) {
  if (!(temperature_K > 0.0) || !std::isfinite(temperature_K)) {
    throw std::domain_error(
        fmt::format("rotordyn::atmosphere::{}: temperature {} K must be finite and positive",
                    function, temperature_K));
  }
}

// Pressure at the tropopause, p11 = p0 (T11/T0)^n = 22632.06 Pa.
double tropopause_pressure_Pa() {
  return kSeaLevelPressure_Pa *
         std::pow(kTropopauseTemperature_K / kSeaLevelTemperature_K, kPowerLawExponent);
}

double tropopause_density_kg_per_m3() {
  return tropopause_pressure_Pa() / (kGasConstant_J_per_kgK * kTropopauseTemperature_K);
}

// Relative tolerance for inverse functions at the ends of the range, so that
// density_altitude_m(standard_density_kg_per_m3(kMaxAltitude_m)) does not throw on rounding.
constexpr double kInverseRangeTolerance = 1e-12;

}  // namespace

double standard_temperature_K(double altitude_m) {
  check_altitude(altitude_m, "standard_temperature_K");
  if (altitude_m <= kTropopauseAltitude_m) {
    return kSeaLevelTemperature_K - kTroposphereLapse_K_per_m * altitude_m;
  }
  return kTropopauseTemperature_K;
}

double standard_pressure_Pa(double altitude_m) {
  check_altitude(altitude_m, "standard_pressure_Pa");
  if (altitude_m <= kTropopauseAltitude_m) {
    // dp/dH = -rho g0 with T = T0 - L H  =>  p = p0 (T/T0)^(g0/(L R)).
    const double temperature_K = kSeaLevelTemperature_K - kTroposphereLapse_K_per_m * altitude_m;
    return kSeaLevelPressure_Pa *
           std::pow(temperature_K / kSeaLevelTemperature_K, kPowerLawExponent);
  }
  // Isothermal layer: p = p11 exp(-g0 (H - H11) / (R T11)).
  return tropopause_pressure_Pa() *
         std::exp(-(altitude_m - kTropopauseAltitude_m) / kStratosphereScaleHeight_m);
}

double standard_density_kg_per_m3(double altitude_m) {
  // Gas law rho = p / (R T).
  return standard_pressure_Pa(altitude_m) /
         (kGasConstant_J_per_kgK * standard_temperature_K(altitude_m));
}

double speed_of_sound_m_per_s(double temperature_K) {
  check_temperature(temperature_K, "speed_of_sound_m_per_s");
  return std::sqrt(kHeatCapacityRatio * kGasConstant_J_per_kgK * temperature_K);
}

double sutherland_viscosity_Pa_s(double temperature_K) {
  check_temperature(temperature_K, "sutherland_viscosity_Pa_s");
  return kSutherlandBeta_kg_per_msK05 * temperature_K * std::sqrt(temperature_K) /
         (temperature_K + kSutherlandTemperature_K);
}

AirState isa(double altitude_m, double temperature_offset_K) {
  if (!(std::abs(temperature_offset_K) <= kMaxTemperatureOffset_K)) {
    throw std::domain_error(fmt::format(
        "rotordyn::atmosphere::isa: temperature offset {} K is outside [-{}, {}] K (callers "
        "must validate offsets)",
        temperature_offset_K, kMaxTemperatureOffset_K, kMaxTemperatureOffset_K));
  }
  check_altitude(altitude_m, "isa");
  AirState air;
  air.pressure_Pa = standard_pressure_Pa(altitude_m);  // pressure stays standard
  air.temperature_K = standard_temperature_K(altitude_m) + temperature_offset_K;
  air.density_kg_per_m3 = air.pressure_Pa / (kGasConstant_J_per_kgK * air.temperature_K);
  air.speed_of_sound_m_per_s = speed_of_sound_m_per_s(air.temperature_K);
  air.dynamic_viscosity_Pa_s = sutherland_viscosity_Pa_s(air.temperature_K);
  air.kinematic_viscosity_m2_per_s = air.dynamic_viscosity_Pa_s / air.density_kg_per_m3;
  return air;
}

double density_altitude_m(double density_kg_per_m3) {
  const double rho_max = standard_density_kg_per_m3(kMinAltitude_m);
  const double rho_min = standard_density_kg_per_m3(kMaxAltitude_m);
  if (!(density_kg_per_m3 >= rho_min * (1.0 - kInverseRangeTolerance) &&
        density_kg_per_m3 <= rho_max * (1.0 + kInverseRangeTolerance))) {
    throw std::domain_error(fmt::format(
        "rotordyn::atmosphere::density_altitude_m: density {} kg/m^3 is outside the standard "
        "densities [{}, {}] kg/m^3 of the modelled range",
        density_kg_per_m3, rho_min, rho_max));
  }
  const double rho11 = tropopause_density_kg_per_m3();
  double altitude_m = 0.0;
  if (density_kg_per_m3 >= rho11) {
    // rho/rho0 = (T/T0)^(n-1)  =>  T = T0 (rho/rho0)^(1/(n-1)),  H = (T0 - T)/L.
    const double rho0 = kSeaLevelPressure_Pa / (kGasConstant_J_per_kgK * kSeaLevelTemperature_K);
    const double temperature_K = kSeaLevelTemperature_K * std::pow(density_kg_per_m3 / rho0,
                                                                   1.0 / (kPowerLawExponent - 1.0));
    altitude_m = (kSeaLevelTemperature_K - temperature_K) / kTroposphereLapse_K_per_m;
  } else {
    // rho = rho11 exp(-(H - H11)/Hs)  =>  H = H11 - Hs ln(rho/rho11).
    altitude_m =
        kTropopauseAltitude_m - kStratosphereScaleHeight_m * std::log(density_kg_per_m3 / rho11);
  }
  return std::min(std::max(altitude_m, kMinAltitude_m), kMaxAltitude_m);
}

double pressure_altitude_m(double pressure_Pa) {
  const double p_max = standard_pressure_Pa(kMinAltitude_m);
  const double p_min = standard_pressure_Pa(kMaxAltitude_m);
  if (!(pressure_Pa >= p_min * (1.0 - kInverseRangeTolerance) &&
        pressure_Pa <= p_max * (1.0 + kInverseRangeTolerance))) {
    throw std::domain_error(fmt::format(
        "rotordyn::atmosphere::pressure_altitude_m: pressure {} Pa is outside the standard "
        "pressures [{}, {}] Pa of the modelled range",
        pressure_Pa, p_min, p_max));
  }
  const double p11 = tropopause_pressure_Pa();
  double altitude_m = 0.0;
  if (pressure_Pa >= p11) {
    // p/p0 = (T/T0)^n  =>  T = T0 (p/p0)^(1/n),  H = (T0 - T)/L.
    const double temperature_K =
        kSeaLevelTemperature_K *
        std::pow(pressure_Pa / kSeaLevelPressure_Pa, 1.0 / kPowerLawExponent);
    altitude_m = (kSeaLevelTemperature_K - temperature_K) / kTroposphereLapse_K_per_m;
  } else {
    altitude_m = kTropopauseAltitude_m - kStratosphereScaleHeight_m * std::log(pressure_Pa / p11);
  }
  return std::min(std::max(altitude_m, kMinAltitude_m), kMaxAltitude_m);
}

double geopotential_from_geometric_m(double geometric_altitude_m) {
  if (!std::isfinite(geometric_altitude_m) || geometric_altitude_m <= -kEarthRadius_m) {
    throw std::domain_error(fmt::format(
        "rotordyn::atmosphere::geopotential_from_geometric_m: geometric altitude {} m must be "
        "finite and above the centre of the earth",
        geometric_altitude_m));
  }
  return kEarthRadius_m * geometric_altitude_m / (kEarthRadius_m + geometric_altitude_m);
}

double geometric_from_geopotential_m(double geopotential_altitude_m) {
  if (!std::isfinite(geopotential_altitude_m) || geopotential_altitude_m >= kEarthRadius_m) {
    throw std::domain_error(fmt::format(
        "rotordyn::atmosphere::geometric_from_geopotential_m: geopotential altitude {} m must "
        "be finite and below the earth radius r0 = {} m",
        geopotential_altitude_m, kEarthRadius_m));
  }
  return kEarthRadius_m * geopotential_altitude_m / (kEarthRadius_m - geopotential_altitude_m);
}

}  // namespace rotordyn::atmosphere
