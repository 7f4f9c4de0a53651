// The indexed table lookup (IndexedGrid) against a straightforward reference written here:
// α wrapped to [-π, π), binary search (std::upper_bound) in α with the periodic seam, Mach
// clamped, bilinear (1-w) v0 + w v1 (docs/theory/airfoil.md, "Table airfoil"). The results
// must agree bit for bit on random inputs, at every node and at every node's neighbours.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "rotordyn/airfoil/table_airfoil.hpp"
#include "test_util.hpp"

namespace rotordyn::airfoil {
namespace {

const std::string kShippedC81 = std::string(ROTORDYN_SOURCE_DIR) + "/data/airfoils/naca0012.c81";

// Reference: the plain binary-search bilinear lookup of one block.
double reference_block(const C81Table& t, double alpha_rad, double mach) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  std::vector<double> x;
  for (double a : t.alpha_deg) x.push_back(deg_to_rad(a));
  const std::size_t n = x.size(), nm = t.mach.size();
  double a = wrap_angle_rad(alpha_rad);
  std::size_t i0 = 0, i1 = 0;
  double w = 0.0;
  if (n > 1) {
    if (a < x.front()) a += kTwoPi;
    if (a >= x.front() + kTwoPi) a -= kTwoPi;
    if (a > x.back()) {
      i0 = n - 1;
      i1 = 0;
      w = (a - x.back()) / (x.front() + kTwoPi - x.back());
    } else {
      std::size_t k = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), a) - x.begin());
      k = std::clamp<std::size_t>(k, 1, n - 1);
      i0 = k - 1;
      i1 = k;
      w = (a - x[i0]) / (x[i1] - x[i0]);
    }
  }
  const std::vector<double>& m = t.mach;
  std::size_t j0 = 0, j1 = 0;
  double u = 0.0;
  if (m.size() > 1 && mach > m.front()) {
    if (mach >= m.back()) {
      j0 = j1 = m.size() - 1;
    } else {
      j1 = static_cast<std::size_t>(std::upper_bound(m.begin(), m.end(), mach) - m.begin());
      j0 = j1 - 1;
      u = (mach - m[j0]) / (m[j1] - m[j0]);
    }
  }
  const auto v = [&](std::size_t i, std::size_t j) { return t.values[i * nm + j]; };
  const double r0 = (1.0 - u) * v(i0, j0) + u * v(i0, j1);
  const double r1 = (1.0 - u) * v(i1, j0) + u * v(i1, j1);
  return (1.0 - w) * r0 + w * r1;
}

// Bitwise equality (EXPECT_EQ on doubles would also accept -0 == +0).
bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

void expect_matches_reference(const C81Data& d, const TableAirfoil& foil, double alpha_rad,
                              double mach) {
  const Coefficients c = foil.evaluate(alpha_rad, mach);
  EXPECT_TRUE(same_bits(c.cl, reference_block(d.cl, alpha_rad, mach)))
      << "cl at α = " << alpha_rad << " rad, M = " << mach;
  EXPECT_TRUE(same_bits(c.cd, reference_block(d.cd, alpha_rad, mach)))
      << "cd at α = " << alpha_rad << " rad, M = " << mach;
  EXPECT_TRUE(same_bits(c.cm, reference_block(d.cm, alpha_rad, mach)))
      << "cm at α = " << alpha_rad << " rad, M = " << mach;
}

void check_table(const C81Data& d) {
  const TableAirfoil foil(d);
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> alpha_deg(-400.0, 400.0);
  std::uniform_real_distribution<double> mach(-0.1, 1.5);
  for (int k = 0; k < 200000; ++k)
    expect_matches_reference(d, foil, deg_to_rad(alpha_deg(rng)), mach(rng));
  // Every node of every block, and the next doubles on either side of it, in α and in Mach.
  for (const C81Table* t : {&d.cl, &d.cd, &d.cm}) {
    for (double a_deg : t->alpha_deg) {
      const double a = deg_to_rad(a_deg);
      for (double m : t->mach) {
        for (double aa : {std::nextafter(a, -10.0), a, std::nextafter(a, 10.0)})
          for (double mm : {std::nextafter(m, -1.0), m, std::nextafter(m, 2.0)})
            expect_matches_reference(d, foil, aa, mm);
      }
    }
  }
}

TEST(TableLookup, MbdynTableMatchesBinarySearchBitForBit) {
  // Three different grids (CL 39 x 11, CD 65 x 11, CM 47 x 9): no bracket is shared.
  check_table(read_c81_file(testing::kMbdynC81));
}

TEST(TableLookup, ShippedTableMatchesBinarySearchBitForBit) {
  // One grid shared by CL, CD and CM: the CL bracket is reused for CD and CM.
  check_table(read_c81_file(kShippedC81));
}

TEST(TableLookup, IrregularGridsMatchBinarySearchBitForBit) {
  // Spacing from 1e-3 deg to 100 deg (more cells than IndexedGrid::kMaxCells would be needed
  // for one node per cell), a lone Mach column in CM, CD not reaching ±180 deg.
  C81Data d;
  d.name = "IRREGULAR";
  d.cl.mach = {0.0, 0.001, 0.5, 0.9};
  d.cl.alpha_deg = {-180.0, -80.0, -1e-3, 0.0, 1e-3, 2e-3, 20.0, 179.0};
  d.cd.mach = {0.3, 0.31};
  d.cd.alpha_deg = {-150.0, -10.0, 0.0, 10.0, 150.0};
  d.cm.mach = {0.4};
  d.cm.alpha_deg = {-90.0, 90.0};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> value(-2.0, 2.0);
  for (C81Table* t : {&d.cl, &d.cd, &d.cm}) {
    t->values.resize(t->alpha_deg.size() * t->mach.size());
    for (double& v : t->values) v = value(rng);
  }
  check_table(d);
}

TEST(TableLookup, IndexedGridFindsTheLowerNode) {
  // lower_node(v) = the last i <= n-2 with x_i <= v, clamped to 0 below the grid.
  const IndexedGrid g({-1.0, 0.0, 0.25, 3.0});
  EXPECT_EQ(g.lower_node(-1.0), 0u);
  EXPECT_EQ(g.lower_node(-0.5), 0u);
  EXPECT_EQ(g.lower_node(0.0), 1u);
  EXPECT_EQ(g.lower_node(std::nextafter(0.25, 0.0)), 1u);
  EXPECT_EQ(g.lower_node(0.25), 2u);
  EXPECT_EQ(g.lower_node(3.0), 2u);
  EXPECT_EQ(g.lower_node(-7.0), 0u);
  EXPECT_EQ(g.lower_node(7.0), 2u);
  EXPECT_EQ(g.lower_node(std::numeric_limits<double>::quiet_NaN()), 2u);
}

TEST(TableLookup, NonFiniteInputsGiveNaN) {
  const TableAirfoil foil(read_c81_file(testing::kMbdynC81));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(foil.evaluate(nan, 0.3).cl));
  EXPECT_TRUE(std::isnan(foil.evaluate(std::numeric_limits<double>::infinity(), 0.3).cd));
  // A NaN Mach number is clamped to the first column, as before.
  EXPECT_FALSE(std::isnan(foil.evaluate(0.1, nan).cl));
}

TEST(TableLookup, SingleStationSpanwiseIsTheAirfoil) {
  const auto foil = std::make_shared<TableAirfoil>(read_c81_file(testing::kMbdynC81));
  const SpanwiseAirfoils span(foil);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> alpha(-7.0, 7.0), mach(0.0, 1.0), r(-0.5, 1.5);
  for (int k = 0; k < 1000; ++k) {
    const double a = alpha(rng), m = mach(rng);
    const Coefficients s = span.evaluate(r(rng), a, m), c = foil->evaluate(a, m);
    EXPECT_TRUE(same_bits(s.cl, c.cl) && same_bits(s.cd, c.cd) && same_bits(s.cm, c.cm));
  }
}

}  // namespace
}  // namespace rotordyn::airfoil
