// LinearAirfoil closed forms: cl = a (α - α0), cd = Cd0 + Cd1 α + Cd2 α², Prandtl–Glauert.
// Drag polar of NACA 0012: cd = 0.0087 - 0.0216 α + 0.400 α² (Bailey, as quoted by Gessow &
// Myers, "Aerodynamics of the Helicopter", 1952); a = 5.73 per rad. Hand values from python.
#include <gtest/gtest.h>

#include <cmath>

#include "rotordyn/airfoil/linear_airfoil.hpp"
#include "rotordyn/core/error.hpp"

namespace rotordyn::airfoil {
namespace {

LinearAirfoilParams bailey() {
  LinearAirfoilParams p;
  p.name = "NACA 0012 linear";
  p.lift_slope_per_rad = 5.73;
  p.cd0 = 0.0087;
  p.cd1_per_rad = -0.0216;
  p.cd2_per_rad2 = 0.400;
  return p;
}

TEST(LinearAirfoil, ClosedForms) {
  const LinearAirfoil foil(bailey());
  const Coefficients c = foil.evaluate(deg_to_rad(5.0), 0.5);
  EXPECT_NEAR(c.cl, 0.5000368306963754, 1e-14);
  EXPECT_NEAR(c.cd, 0.009861218605713208, 1e-15);
  EXPECT_EQ(c.cm, 0.0);
  EXPECT_EQ(foil.lift_slope_per_rad(0.7), 5.73);  // no compressibility unless asked
  // Stall limits off: lift stays linear at 30 deg.
  EXPECT_NEAR(foil.evaluate(deg_to_rad(30.0), 0.0).cl, 5.73 * std::numbers::pi / 6, 1e-13);
  EXPECT_EQ(foil.name(), "NACA 0012 linear");
}

TEST(LinearAirfoil, ZeroLiftAngleAndMoment) {
  LinearAirfoilParams p = bailey();
  p.alpha0_rad = deg_to_rad(-2.0);
  p.cm0 = -0.02;
  const LinearAirfoil foil(p);
  EXPECT_NEAR(foil.evaluate(deg_to_rad(-2.0), 0.0).cl, 0.0, 1e-15);
  EXPECT_NEAR(foil.evaluate(deg_to_rad(3.0), 0.0).cl, 5.73 * deg_to_rad(5.0), 1e-14);
  EXPECT_EQ(foil.evaluate(deg_to_rad(3.0), 0.0).cm, -0.02);
}

TEST(LinearAirfoil, PrandtlGlauert) {
  LinearAirfoilParams p = bailey();
  p.prandtl_glauert = true;
  const LinearAirfoil foil(p);
  // M = 0.6: sqrt(1 - 0.36) = 0.8.
  EXPECT_NEAR(foil.lift_slope_per_rad(0.6), 5.73 / 0.8, 1e-14);
  EXPECT_NEAR(foil.evaluate(deg_to_rad(5.0), 0.6).cl, 0.6250460383704692, 1e-14);
  // Above the Mach limit (0.95) the slope is held.
  EXPECT_NEAR(foil.lift_slope_per_rad(1.5), 5.73 / std::sqrt(1 - 0.95 * 0.95), 1e-12);
}

TEST(LinearAirfoil, StallHoldAndFlatPlate) {
  LinearAirfoilParams p = bailey();
  p.stall = true;
  p.alpha_stall_pos_rad = deg_to_rad(12.0);
  p.alpha_stall_neg_rad = deg_to_rad(-12.0);
  const LinearAirfoil hold(p);
  EXPECT_NEAR(hold.evaluate(deg_to_rad(20.0), 0.0).cl, 1.2000883936713012, 1e-13);
  EXPECT_NEAR(hold.evaluate(deg_to_rad(-20.0), 0.0).cl, -1.2000883936713012, 1e-13);
  EXPECT_NEAR(hold.evaluate(deg_to_rad(11.0), 0.0).cl, 5.73 * deg_to_rad(11.0), 1e-14);
  p.post_stall = PostStall::kFlatPlate;
  const LinearAirfoil plate(p);
  // 45 deg: cl = 1.98 sin cos = 0.99, cd = 0.0087 + 1.98 / 2.
  const Coefficients c = plate.evaluate(deg_to_rad(45.0), 0.0);
  EXPECT_NEAR(c.cl, 0.99, 1e-14);
  EXPECT_NEAR(c.cd, 0.0087 + 0.99, 1e-14);
  EXPECT_NEAR(plate.evaluate(deg_to_rad(90.0), 0.0).cd, 0.0087 + 1.98, 1e-14);
}

TEST(LinearAirfoil, ReverseFlow) {
  LinearAirfoilParams p = bailey();
  p.cm0 = 0.01;
  const LinearAirfoil foil(p);
  // 170 deg is -10 deg trailing edge first; cm = -Cm0 + cl/2: near 180 deg the normal
  // force is cn = cl cos(alpha) = -cl, acting at the 3/4 chord: cm = -(0.75 - 0.25) cn = cl/2.
  const Coefficients c = foil.evaluate(deg_to_rad(170.0), 0.0);
  const double a_r = deg_to_rad(-10.0);
  EXPECT_NEAR(c.cl, 5.73 * a_r, 1e-13);
  EXPECT_NEAR(c.cd, 0.0087 - 0.0216 * a_r + 0.4 * a_r * a_r, 1e-14);
  EXPECT_NEAR(c.cm, -0.01 + 0.5 * 5.73 * a_r, 1e-13);
  // -170 deg -> +10 deg; 190 deg wraps to -170 deg.
  EXPECT_NEAR(foil.evaluate(deg_to_rad(-170.0), 0.0).cl, 5.73 * deg_to_rad(10.0), 1e-13);
  EXPECT_NEAR(foil.evaluate(deg_to_rad(190.0), 0.0).cl, 5.73 * deg_to_rad(10.0), 1e-13);
}

TEST(LinearAirfoil, RejectsBadParameters) {
  LinearAirfoilParams p = bailey();
  p.lift_slope_per_rad = std::nan("");
  EXPECT_THROW(LinearAirfoil{p}, InputError);
  p = bailey();
  p.stall = true;
  p.alpha_stall_pos_rad = deg_to_rad(-1.0);
  EXPECT_THROW(LinearAirfoil{p}, InputError);
}

}  // namespace
}  // namespace rotordyn::airfoil
