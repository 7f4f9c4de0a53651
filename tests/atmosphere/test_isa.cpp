// Validation of the ISA model against published tables.
// Sources: ISO 2533:1975 / ICAO Doc 7488/3 (Manual of the ICAO Standard Atmosphere), tables
// by geopotential altitude H; U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562), Table I by
// geometric altitude Z (identical to ISO 2533 below 32 km).
#include "rotordyn/atmosphere/isa.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

namespace ra = rotordyn::atmosphere;

namespace {
// Relative comparison to the printed digits of a table (6 significant figures -> 5e-6).
void expect_rel(double actual, double expected, double rel_tol) {
  EXPECT_NEAR(actual, expected, std::abs(expected) * rel_tol) << "expected " << expected;
}
}  // namespace

// Issue 2: sea level rho = 1.22500 kg/m^3, a = 340.294 m/s (ICAO Doc 7488 table at H = 0).
TEST(Isa, SeaLevel) {
  const ra::AirState air = ra::isa(0.0);
  expect_rel(air.density_kg_per_m3, 1.22500, 5e-6);
  expect_rel(air.speed_of_sound_m_per_s, 340.294, 2e-6);
  EXPECT_DOUBLE_EQ(air.pressure_Pa, 101325.0);
  EXPECT_DOUBLE_EQ(air.temperature_K, 288.15);
  // ISO 2533 sea level: mu = 1.7894e-5 Pa s, nu = 1.4607e-5 m^2/s.
  expect_rel(air.dynamic_viscosity_Pa_s, 1.7894e-5, 5e-5);
  expect_rel(air.kinematic_viscosity_m2_per_s, 1.4607e-5, 5e-5);
}

// Seed 001 (L1278) uses sea-level rho = 0.002378 slug/ft^3; the standard value is
// 0.0023769 slug/ft^3 (1 slug/ft^3 = 515.3788 kg/m^3).
TEST(Isa, SeaLevelInSlugsPerCubicFootMatchesSeed001) {
  const double rho_slug_ft3 = ra::isa(0.0).density_kg_per_m3 / 515.3788184;
  expect_rel(rho_slug_ft3, 0.0023769, 5e-5);
  expect_rel(rho_slug_ft3, 0.002378, 1e-3);  // the seed's rounded value
}

// Issue 2: 3000 m rho = 0.909122 kg/m^3 (ICAO Doc 7488, H = 3000 m).
TEST(Isa, ThreeKilometres) {
  const ra::AirState air = ra::isa(3000.0);
  expect_rel(air.density_kg_per_m3, 0.909122, 5e-6);
  EXPECT_NEAR(air.temperature_K, 268.65, 1e-9);
  expect_rel(air.pressure_Pa, 70108.5, 5e-6);
}

// ICAO Doc 7488, H = 5000 m: T = 255.65 K, p = 54019.9 Pa, rho = 0.736116 kg/m^3.
TEST(Isa, FiveKilometres) {
  const ra::AirState air = ra::isa(5000.0);
  EXPECT_NEAR(air.temperature_K, 255.65, 1e-9);
  expect_rel(air.pressure_Pa, 54019.9, 5e-6);
  expect_rel(air.density_kg_per_m3, 0.736116, 5e-6);
  expect_rel(air.speed_of_sound_m_per_s, 320.529, 5e-6);
}

// Issue 2: 11 km T = 216.65 K. ISO 2533 tropopause: p = 22632.1 Pa, rho = 0.363918 kg/m^3,
// a = 295.070 m/s, mu = 1.4216e-5 Pa s.
TEST(Isa, Tropopause) {
  const ra::AirState air = ra::isa(11000.0);
  EXPECT_NEAR(air.temperature_K, 216.65, 1e-9);
  expect_rel(air.pressure_Pa, 22632.1, 5e-6);
  expect_rel(air.density_kg_per_m3, 0.363918, 5e-6);
  expect_rel(air.speed_of_sound_m_per_s, 295.070, 5e-6);
  expect_rel(air.dynamic_viscosity_Pa_s, 1.4216e-5, 5e-5);
  // Continuity across the layer boundary.
  const ra::AirState above = ra::isa(11000.0 + 1e-6);
  expect_rel(above.pressure_Pa, air.pressure_Pa, 1e-9);
  expect_rel(above.density_kg_per_m3, air.density_kg_per_m3, 1e-9);
}

// ICAO Doc 7488, H = 15000 m (isothermal layer): T = 216.65 K, p = 12044.6 Pa,
// rho = 0.193674 kg/m^3. Note: the brief quoted rho = 0.194755, which is the density at
// 15 km GEOMETRIC altitude (US Std. Atm. 1976 Table I: 0.19476); it is inconsistent with the
// quoted p and T by the gas law (12044.6 / (287.05287 * 216.65) = 0.193674). Both are tested.
TEST(Isa, FifteenKilometresGeopotential) {
  const ra::AirState air = ra::isa(15000.0);
  EXPECT_NEAR(air.temperature_K, 216.65, 1e-9);
  expect_rel(air.pressure_Pa, 12044.6, 5e-6);
  expect_rel(air.density_kg_per_m3, 0.193674, 5e-6);
}

// US Std. Atm. 1976 Table I, Z = 15 km geometric: p = 1.2111e4 Pa, rho = 1.9476e-1 kg/m^3;
// Z = 5 km: p = 5.4048e4 Pa, rho = 7.3643e-1 kg/m^3, T = 255.676 K.
TEST(Isa, GeometricAltitudeTables) {
  const ra::AirState air15 = ra::isa(ra::geopotential_from_geometric_m(15000.0));
  expect_rel(air15.density_kg_per_m3, 0.194755, 1e-5);
  expect_rel(air15.pressure_Pa, 12111.0, 1e-4);
  const ra::AirState air5 = ra::isa(ra::geopotential_from_geometric_m(5000.0));
  expect_rel(air5.density_kg_per_m3, 0.73643, 1e-5);
  expect_rel(air5.pressure_Pa, 54048.0, 1e-5);
  EXPECT_NEAR(air5.temperature_K, 255.676, 1e-3);
  // Z = 15 km <-> H = 14964.7 m (US Std. Atm. 1976 Table I).
  EXPECT_NEAR(ra::geopotential_from_geometric_m(15000.0), 14964.7, 0.05);
  EXPECT_NEAR(ra::geometric_from_geopotential_m(ra::geopotential_from_geometric_m(12345.0)),
              12345.0, 1e-8);
}

// ISO 2533 H = 20000 m: p = 5474.89 Pa, rho = 0.0880349 kg/m^3; H = -2000 m:
// T = 301.15 K, p = 127774 Pa, rho = 1.47808 kg/m^3 (ends of the modelled range).
TEST(Isa, EndsOfRange) {
  expect_rel(ra::isa(20000.0).pressure_Pa, 5474.89, 5e-6);
  expect_rel(ra::isa(20000.0).density_kg_per_m3, 0.0880349, 5e-6);
  EXPECT_NEAR(ra::isa(-2000.0).temperature_K, 301.15, 1e-9);
  expect_rel(ra::isa(-2000.0).pressure_Pa, 127774.0, 5e-6);
  expect_rel(ra::isa(-2000.0).density_kg_per_m3, 1.47808, 5e-6);
}

// Hydrostatic balance dp/dH = -rho g0, checked by central differences in both layers: an
// independent check of the pressure laws.
TEST(Isa, HydrostaticEquationHolds) {
  for (double altitude_m : {-1500.0, 0.0, 2500.0, 8000.0, 12000.0, 18000.0}) {
    const double dh = 0.5;
    const double dpdh =
        (ra::standard_pressure_Pa(altitude_m + dh) - ra::standard_pressure_Pa(altitude_m - dh)) /
        (2.0 * dh);
    expect_rel(dpdh, -ra::standard_density_kg_per_m3(altitude_m) * 9.80665, 1e-7);
  }
}

// Density altitude is the inverse of the standard density, in both layers and at the ends.
TEST(Isa, DensityAltitudeRoundTrip) {
  for (double altitude_m :
       {-2000.0, -610.0, 0.0, 1000.0, 3000.0, 10999.0, 11000.0, 11001.0, 15000.0, 20000.0}) {
    EXPECT_NEAR(ra::density_altitude_m(ra::standard_density_kg_per_m3(altitude_m)), altitude_m,
                1e-6)
        << altitude_m;
    EXPECT_NEAR(ra::pressure_altitude_m(ra::standard_pressure_Pa(altitude_m)), altitude_m, 1e-6)
        << altitude_m;
  }
  // Published point: rho = 0.909122 kg/m^3 is the ICAO density at 3000 m.
  EXPECT_NEAR(ra::density_altitude_m(0.909122), 3000.0, 0.05);
  EXPECT_NEAR(ra::density_altitude_m(1.225), 0.0, 0.01);
}

// Hot/cold day: pressure stays standard, T is offset, rho from the gas law.
TEST(Isa, TemperatureOffset) {
  const double altitude_m = 1500.0;
  const ra::AirState standard = ra::isa(altitude_m);
  const ra::AirState hot = ra::isa(altitude_m, 20.0);
  const ra::AirState cold = ra::isa(altitude_m, -15.0);
  EXPECT_DOUBLE_EQ(hot.pressure_Pa, standard.pressure_Pa);
  EXPECT_DOUBLE_EQ(cold.pressure_Pa, standard.pressure_Pa);
  EXPECT_NEAR(hot.temperature_K, 298.40, 1e-9);  // 288.15 - 9.75 + 20
  // Gas law at constant pressure: rho_hot / rho_std = T_std / T_hot.
  expect_rel(hot.density_kg_per_m3 / standard.density_kg_per_m3, 278.40 / 298.40, 1e-12);
  EXPECT_GT(cold.density_kg_per_m3, standard.density_kg_per_m3);
  // a ~ sqrt(T): ISA+20 at sea level, a = sqrt(1.4 * 287.05287 * 308.15) = 351.906 m/s.
  expect_rel(ra::isa(0.0, 20.0).speed_of_sound_m_per_s, 351.906, 5e-6);
  // Hot day raises density altitude; ISA+20 C at sea level: rho = 101325/(R*308.15) =
  // 1.145493 kg/m^3; its standard altitude is found independently by bisection below
  // (693.5 m = 2275 ft).
  const double rho_hot_sl = ra::isa(0.0, 20.0).density_kg_per_m3;
  expect_rel(rho_hot_sl, 1.145493, 2e-6);
  double lo = 0.0, hi = 3000.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (ra::standard_density_kg_per_m3(mid) > rho_hot_sl ? lo : hi) = mid;
  }
  EXPECT_NEAR(ra::density_altitude_m(rho_hot_sl), 0.5 * (lo + hi), 1e-6);
  // Rule of thumb (FAA Pilot's Handbook of Aeronautical Knowledge): about 120 ft per deg C
  // of ISA deviation near sea level -> ~2400 ft = 730 m; the exact value is a little lower.
  EXPECT_NEAR(ra::density_altitude_m(rho_hot_sl), 730.0, 60.0);
}

TEST(Isa, OutOfRangeIsADomainError) {
  EXPECT_THROW(ra::isa(20000.1), std::domain_error);
  EXPECT_THROW(ra::isa(-2000.1), std::domain_error);
  EXPECT_THROW(ra::isa(std::numeric_limits<double>::quiet_NaN()), std::domain_error);
  EXPECT_THROW(ra::isa(0.0, 150.0), std::domain_error);
  EXPECT_THROW(ra::isa(0.0, std::numeric_limits<double>::infinity()), std::domain_error);
  EXPECT_THROW(ra::density_altitude_m(2.0), std::domain_error);
  EXPECT_THROW(ra::density_altitude_m(0.01), std::domain_error);
  EXPECT_THROW(ra::density_altitude_m(std::numeric_limits<double>::quiet_NaN()), std::domain_error);
  EXPECT_THROW(ra::pressure_altitude_m(-1.0), std::domain_error);
  EXPECT_THROW(ra::speed_of_sound_m_per_s(0.0), std::domain_error);
  EXPECT_THROW(ra::sutherland_viscosity_Pa_s(-5.0), std::domain_error);
  try {
    ra::isa(25000.0);
    FAIL() << "no exception";
  } catch (const std::domain_error& e) {
    EXPECT_NE(std::string(e.what()).find("25000 m is outside"), std::string::npos) << e.what();
  }
}
