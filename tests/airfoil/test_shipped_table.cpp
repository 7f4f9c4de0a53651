// The shipped data/airfoils/naca0012.c81 (tools/make_naca0012_c81.py,
// data/airfoils/naca0012.README.md): measured points of Ladson (1988, NASA TM-4074,
// M = 0.15, Re = 6e6, 80-grit trip) and the Viterna–Corrigan (1982) extension.
#include <gtest/gtest.h>

#include <cmath>

#include "rotordyn/airfoil/table_airfoil.hpp"

namespace rotordyn::airfoil {
namespace {

const std::string kShipped = std::string(ROTORDYN_SOURCE_DIR) + "/data/airfoils/naca0012.c81";

TEST(ShippedNaca0012, ReadsAndMatchesTheSources) {
  const C81Data d = read_c81_file(kShipped);
  EXPECT_EQ(d.name, "NACA 0012 LADSON+VITERNA");
  EXPECT_EQ(d.cl.mach, std::vector<double>{0.15});
  EXPECT_EQ(d.cl.alpha_deg.front(), -180.0);
  EXPECT_EQ(d.cl.alpha_deg.back(), 180.0);
  const TableAirfoil foil(d);
  // Ladson (1988) 80-grit points: 10.12 deg cl 1.0707 cd .01201; 17.13 deg cl 1.6116.
  EXPECT_EQ(foil.evaluate(deg_to_rad(10.12), 0.15).cl, 1.0707);
  EXPECT_EQ(foil.evaluate(deg_to_rad(10.12), 0.15).cd, 0.01201);
  EXPECT_EQ(foil.evaluate(deg_to_rad(-10.12), 0.6).cl, -1.0707);  // symmetry, Mach clamped
  EXPECT_EQ(foil.evaluate(deg_to_rad(17.13), 0.15).cl, 1.6116);
  // The "-177.95" row runs into its value (".2125", reflected 2.05 deg point): cl = -(-.2125).
  EXPECT_EQ(foil.evaluate(deg_to_rad(-177.95), 0.15).cl, 0.2125);
  // Viterna at 45 deg anchored at (19.08 deg, cl 1.1358, cd .27292), Cd_max 1.98:
  // cl = Cd_max/2 + A2 cos²45/sin45, A2 = (cl_s - Cd_max sin cos) sin / cos².
  const double s = deg_to_rad(19.08);
  const double a2 =
      (1.1358 - 1.98 * std::sin(s) * std::cos(s)) * std::sin(s) / (std::cos(s) * std::cos(s));
  EXPECT_NEAR(foil.evaluate(deg_to_rad(45.0), 0.15).cl, 0.99 + a2 * 0.5 / std::sqrt(0.5), 5e-5);
  EXPECT_EQ(foil.evaluate(deg_to_rad(90.0), 0.15).cd, 1.98);  // Hoerner 2-D flat plate
  // Flat plate at 90 deg: normal force at mid-chord, cm = -1.98 * 0.25.
  EXPECT_NEAR(foil.evaluate(deg_to_rad(90.0), 0.15).cm, -0.495, 1e-12);
  // Slope between -2 and 2 deg, interpolated between the 0 and ±2.05 deg rows: .2125/2.05 per deg.
  EXPECT_NEAR(foil.lift_slope_per_rad(0.15), 0.2125 / 2.05 / deg_to_rad(1.0), 1e-12);
}

}  // namespace
}  // namespace rotordyn::airfoil
