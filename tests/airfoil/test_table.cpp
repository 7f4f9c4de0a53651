// TableAirfoil: bilinear interpolation, exact nodes, Mach clamping, α wrapping and the seam.
#include <gtest/gtest.h>

#include "rotordyn/airfoil/table_airfoil.hpp"
#include "rotordyn/core/error.hpp"
#include "test_util.hpp"

namespace rotordyn::airfoil {
namespace {

// A hand-made table: CL on Mach {0.3, 0.6} x α {-180, -10, 0, 10, 180}; CD on its own grid.
C81Data hand_table() {
  C81Data d;
  d.name = "HAND";
  d.cl.mach = {0.3, 0.6};
  d.cl.alpha_deg = {-180, -10, 0, 10, 180};
  d.cl.values = {0.0, 0.0, -1.0, -1.2, 0.0, 0.0, 1.0, 1.2, 0.0, 0.0};
  d.cd.mach = {0.5};
  d.cd.alpha_deg = {-170, 0, 170};
  d.cd.values = {0.4, 0.01, 0.2};
  d.cm.mach = {0.0};
  d.cm.alpha_deg = {-180, 180};
  d.cm.values = {0.0, 0.0};
  return d;
}

TEST(TableAirfoil, ReproducesNodesExactly) {
  const C81Data d = read_c81_file(testing::kMbdynC81);
  const TableAirfoil foil(d);
  for (std::size_t i = 0; i < d.cl.alpha_deg.size(); ++i) {
    if (d.cl.alpha_deg[i] == 180.0) continue;  // 180 deg is the same angle as -180 deg
    for (std::size_t j = 0; j < d.cl.mach.size(); ++j)
      EXPECT_EQ(foil.evaluate(deg_to_rad(d.cl.alpha_deg[i]), d.cl.mach[j]).cl, d.cl.value(i, j))
          << d.cl.alpha_deg[i] << " " << d.cl.mach[j];
  }
  for (std::size_t i = 0; i + 1 < d.cd.alpha_deg.size(); ++i)
    for (std::size_t j = 0; j < d.cd.mach.size(); ++j)
      EXPECT_EQ(foil.evaluate(deg_to_rad(d.cd.alpha_deg[i]), d.cd.mach[j]).cd, d.cd.value(i, j));
  for (std::size_t i = 0; i + 1 < d.cm.alpha_deg.size(); ++i)
    for (std::size_t j = 0; j < d.cm.mach.size(); ++j)
      EXPECT_EQ(foil.evaluate(deg_to_rad(d.cm.alpha_deg[i]), d.cm.mach[j]).cm, d.cm.value(i, j));
}

TEST(TableAirfoil, LinearBetweenNodes) {
  const TableAirfoil foil(hand_table());
  // Midpoint in α at a node Mach: (0 + 1)/2.
  EXPECT_DOUBLE_EQ(foil.evaluate(deg_to_rad(5.0), 0.3).cl, 0.5);
  // Midpoint in Mach at a node α: (1.0 + 1.2)/2.
  EXPECT_DOUBLE_EQ(foil.evaluate(deg_to_rad(10.0), 0.45).cl, 1.1);
  // Cell centre: mean of the four corners (0, 0, 1.0, 1.2)/4 = 0.55.
  EXPECT_DOUBLE_EQ(foil.evaluate(deg_to_rad(5.0), 0.45).cl, 0.55);
  // Quarter point: α = 2.5 deg, M = 0.375 -> 0.25 * (0.75 * 1.0 + 0.25 * 1.2) = 0.2625.
  EXPECT_NEAR(foil.evaluate(deg_to_rad(2.5), 0.375).cl, 0.2625, 1e-15);
  // Between -10 and -180 deg: α = -95 deg is halfway -> -0.5 at M = 0.3.
  EXPECT_NEAR(foil.evaluate(deg_to_rad(-95.0), 0.3).cl, -0.5, 1e-15);
}

TEST(TableAirfoil, ClampsMachOutsideTheRange) {
  const TableAirfoil foil(hand_table());
  EXPECT_EQ(foil.evaluate(deg_to_rad(10.0), 0.0).cl, 1.0);
  EXPECT_EQ(foil.evaluate(deg_to_rad(10.0), 0.95).cl, 1.2);
  EXPECT_EQ(foil.evaluate(deg_to_rad(10.0), 5.0).cl, 1.2);
}

TEST(TableAirfoil, WrapsAlphaThroughPlusMinus180) {
  const TableAirfoil foil(read_c81_file(testing::kMbdynC81));
  for (double m : {0.0, 0.45, 0.9}) {
    const Coefficients a = foil.evaluate(deg_to_rad(179.0), m);
    const Coefficients b = foil.evaluate(deg_to_rad(-181.0), m);
    const Coefficients c = foil.evaluate(deg_to_rad(539.0), m);
    EXPECT_NEAR(a.cl, b.cl, 1e-12);
    EXPECT_NEAR(a.cd, b.cd, 1e-12);
    EXPECT_NEAR(a.cm, b.cm, 1e-12);
    EXPECT_NEAR(a.cl, c.cl, 1e-12);
  }
  // MBDyn CL rows 172.5 (-.78) and 180 (0): at 179 deg cl = -.78 * 1/7.5 (linear).
  EXPECT_NEAR(foil.evaluate(deg_to_rad(179.0), 0.3).cl, -0.78 / 7.5, 1e-12);
  // Rows -180 (0) and -172.5 (.78): at -179 deg cl = .78 / 7.5; -179 = 181 deg wrapped.
  EXPECT_NEAR(foil.evaluate(deg_to_rad(181.0), 0.3).cl, 0.78 / 7.5, 1e-12);
  // 180 deg is evaluated as -180 deg.
  EXPECT_EQ(foil.evaluate(deg_to_rad(180.0), 0.3).cd, 0.022);
}

TEST(TableAirfoil, InterpolatesAcrossTheSeam) {
  // CD rows at -170 (0.4) and 170 (0.2): the seam runs from 170 deg to 190 deg = -170 deg.
  const TableAirfoil foil(hand_table());
  EXPECT_NEAR(foil.evaluate(deg_to_rad(180.0), 0.5).cd, 0.3, 1e-15);
  EXPECT_NEAR(foil.evaluate(deg_to_rad(-180.0), 0.5).cd, 0.3, 1e-15);
  EXPECT_NEAR(foil.evaluate(deg_to_rad(175.0), 0.5).cd, 0.75 * 0.2 + 0.25 * 0.4, 1e-15);
  EXPECT_NEAR(foil.evaluate(deg_to_rad(-175.0), 0.5).cd, 0.25 * 0.2 + 0.75 * 0.4, 1e-15);
  EXPECT_EQ(foil.evaluate(deg_to_rad(170.0), 0.5).cd, 0.2);
  EXPECT_EQ(foil.evaluate(deg_to_rad(-170.0), 0.5).cd, 0.4);
}

TEST(TableAirfoil, LiftSlopeFromTheTable) {
  // MBDyn CL at M = 0: ±.211 at ±2 deg -> slope .422 / 4 deg = 6.0447 per rad.
  const TableAirfoil foil(read_c81_file(testing::kMbdynC81));
  EXPECT_NEAR(foil.lift_slope_per_rad(0.0), 6.044704738630185, 1e-12);
  // M = .8: ±.395 at ±2 deg -> .79 / 4 deg.
  EXPECT_NEAR(foil.lift_slope_per_rad(0.8), 0.79 / deg_to_rad(4.0), 1e-12);
  EXPECT_EQ(foil.name(), "PROFILO NACA 0012");
}

TEST(TableAirfoil, RejectsBadTables) {
  C81Data d = hand_table();
  d.cd.alpha_deg = {-170, 0, -10};
  EXPECT_THROW(TableAirfoil{d}, InputError);
  d = hand_table();
  d.cl.values.pop_back();
  EXPECT_THROW(TableAirfoil{d}, InputError);
  d = hand_table();
  d.cm.alpha_deg = {-180, 190};
  EXPECT_THROW(TableAirfoil{d}, InputError);
}

}  // namespace
}  // namespace rotordyn::airfoil
