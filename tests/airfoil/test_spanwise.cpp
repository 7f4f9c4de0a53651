// SpanwiseAirfoils: linear blending in r/R between stations, nearest airfoil outside.
#include <gtest/gtest.h>

#include "rotordyn/airfoil/linear_airfoil.hpp"
#include "rotordyn/core/error.hpp"

namespace rotordyn::airfoil {
namespace {

AirfoilPtr linear(double slope, double cd0) {
  LinearAirfoilParams p;
  p.lift_slope_per_rad = slope;
  p.cd0 = cd0;
  return std::make_shared<LinearAirfoil>(p);
}

TEST(SpanwiseAirfoils, BlendsLinearlyAndClampsOutside) {
  const SpanwiseAirfoils s(
      {{0.2, linear(5.0, 0.01)}, {0.8, linear(6.0, 0.02)}, {0.9, linear(7.0, 0.03)}});
  const double a = 0.1;
  EXPECT_NEAR(s.evaluate(0.5, a, 0.3).cl, 5.5 * a, 1e-15);  // halfway
  EXPECT_NEAR(s.evaluate(0.35, a, 0.3).cd, 0.0125, 1e-15);  // quarter: 0.75 .01 + 0.25 .02
  EXPECT_NEAR(s.evaluate(0.85, a, 0.3).cl, 6.5 * a, 1e-15);
  EXPECT_EQ(s.evaluate(0.1, a, 0.3).cl, 5.0 * a);  // inboard of the first
  EXPECT_EQ(s.evaluate(1.0, a, 0.3).cl, 7.0 * a);  // outboard of the last
  EXPECT_EQ(s.evaluate(0.8, a, 0.3).cl, 6.0 * a);  // at a station
  EXPECT_NEAR(s.lift_slope_per_rad(0.5, 0.0), 5.5, 1e-15);
  const SpanwiseAirfoils one(linear(5.7, 0.0));
  EXPECT_EQ(one.lift_slope_per_rad(0.3, 0.0), 5.7);
}

TEST(SpanwiseAirfoils, RejectsUnsortedStations) {
  EXPECT_THROW(SpanwiseAirfoils({{0.8, linear(5, 0)}, {0.2, linear(6, 0)}}), InputError);
  EXPECT_THROW(SpanwiseAirfoils({{0.2, nullptr}}), InputError);
  EXPECT_THROW(SpanwiseAirfoils(std::vector<SpanwiseAirfoils::Station>{}), InputError);
  EXPECT_THROW(SpanwiseAirfoils{}.evaluate(0.5, 0.0, 0.0), InputError);
}

}  // namespace
}  // namespace rotordyn::airfoil
