// Rigid-blade properties and quadrature.
#include <gtest/gtest.h>

#include <cmath>

#include "rotordyn/blade/quadrature.hpp"
#include "rotordyn/blade/rigid_blade.hpp"
#include "rotordyn/core/error.hpp"

namespace rotordyn::blade {
namespace {

// Gauss–Legendre with n points integrates polynomials of degree ≤ 2n − 1 exactly
// (Abramowitz & Stegun 25.4.29); n = 3 on [−1, 1]: nodes 0, ±√(3/5), weights 8/9, 5/9.
TEST(GaussLegendre, ThreePointRuleAndExactness) {
  const Quadrature q = gauss_legendre(3, -1.0, 1.0);
  EXPECT_NEAR(q.nodes[0], -std::sqrt(0.6), 1e-15);
  EXPECT_NEAR(q.nodes[1], 0.0, 1e-15);
  EXPECT_NEAR(q.weights[1], 8.0 / 9.0, 1e-15);
  EXPECT_NEAR(q.weights[2], 5.0 / 9.0, 1e-15);
  const Quadrature g = gauss_legendre(24, 0.2, 1.0);
  for (int k = 0; k <= 47; ++k) {
    double s = 0.0;
    for (std::size_t i = 0; i < g.nodes.size(); ++i) s += g.weights[i] * std::pow(g.nodes[i], k);
    EXPECT_NEAR(s, (1.0 - std::pow(0.2, k + 1)) / (k + 1), 1e-14) << "degree " << k;
  }
}

// Uniform blade about an offset hinge: M_b = m(R−e), S_b = m(R−e)²/2, I_b = m(R−e)³/3
// (seed 004 notes §1.2); the table integration must reproduce them and a linear law.
TEST(HingeInertia, UniformAndTabulatedMass) {
  const HingeInertia u = uniform_hinge_inertia(8.0, 6.0, 0.3);
  EXPECT_DOUBLE_EQ(u.mass_kg, 8.0 * 5.7);
  EXPECT_NEAR(u.flap_inertia_kg_m2, 8.0 * std::pow(5.7, 3) / 3.0, 1e-10);
  RadialTable t{{0.0, 1.0}, {8.0, 8.0}};
  const HingeInertia v = hinge_inertia(t, 6.0, 0.3);
  EXPECT_NEAR(v.first_moment_kg_m, u.first_moment_kg_m, 1e-10);
  EXPECT_NEAR(v.flap_inertia_kg_m2, u.flap_inertia_kg_m2, 1e-10);
  // m(r) = 10 (1 − r/R) linear, e = 0, R = 2: I = ∫ 10 (1 − r/2) r² dr = 10 (8/3 − 2) = 20/3.
  RadialTable lin{{0.0, 1.0}, {10.0, 0.0}};
  EXPECT_NEAR(hinge_inertia(lin, 2.0, 0.0).flap_inertia_kg_m2, 20.0 / 3.0, 1e-12);
  // A knee inside the span (piecewise linear) is integrated exactly.
  RadialTable knee{{0.0, 0.5, 1.0}, {4.0, 4.0, 0.0}};  // R = 2: m = 4 on [0,1], 4(2 − r) on [1,2]
  // M = 4 + 2 = 6; I = 4/3 + ∫_1^2 4 (2 − r) r² dr = 4/3 + 4 (14/3 − 15/4) = 4/3 + 11/3 = 5
  EXPECT_NEAR(hinge_inertia(knee, 2.0, 0.0).mass_kg, 6.0, 1e-12);
  EXPECT_NEAR(hinge_inertia(knee, 2.0, 0.0).flap_inertia_kg_m2, 5.0, 1e-12);
}

// Seed 004 notes §1.2 [RECON]: ν_β² = 1 + eS_b/I_b + K_β/(I_bΩ²); the baseline ν_β = 1.1 with
// e = 0 means K_β/(I_bΩ²) = 0.21. Offset hinge, uniform blade: eS_b/I_b = 3ē/(2(1 − ē))
// (seed 003 notes §1.5 [R]).
TEST(RigidBladeFrequencies, FlapLagTorsion) {
  const HingeInertia h0 = uniform_hinge_inertia(10.0, 5.0, 0.0);
  const double Om = 30.0;
  const double K = flap_spring_for_frequency(h0, 0.0, 1.1, Om);
  EXPECT_NEAR(K / (h0.flap_inertia_kg_m2 * Om * Om), 0.21, 1e-12);
  const HingeInertia h = uniform_hinge_inertia(10.0, 5.0, 0.25);
  const double eb = 0.05;
  EXPECT_NEAR(flap_frequency_per_rev(h, 0.25, 0.0, Om), std::sqrt(1.0 + 1.5 * eb / (1.0 - eb)),
              1e-12);
  EXPECT_NEAR(lag_frequency_per_rev(h, 0.25, 0.0, Om), std::sqrt(1.5 * eb / (1.0 - eb)), 1e-12);
  EXPECT_NEAR(pitch_frequency_per_rev(0.4, pitch_spring_for_frequency(0.4, 4.0, Om), Om), 4.0,
              1e-12);
  EXPECT_THROW(flap_spring_for_frequency(h, 0.25, 1.0, Om), InputError);
  EXPECT_THROW(pitch_spring_for_frequency(0.4, 0.5, Om), InputError);
  RadialTable bad{{0.5, 0.2}, {1.0, 1.0}};
  EXPECT_THROW(bad.validate("mass_table"), InputError);
}

}  // namespace
}  // namespace rotordyn::blade
