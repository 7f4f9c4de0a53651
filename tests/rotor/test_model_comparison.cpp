// Textbook first-harmonic closed form against the full rigid-blade model for the seed 004 rotor
// (γ = 12, ν_β = 1.1, σ = 0.1, a = 2π, C_d0 = 0.0079) at μ = 0.1, 0.2, 0.3: the numbers of the
// table in docs/theory/rigid-blade.md. Same controls and the same total inflow λ in both (the
// full model's momentum λ, then held fixed), α = 3°·μ/0.1 forward tilt.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "rotor_test_util.hpp"

namespace rotordyn::rotor {
namespace {

TEST(RotorModelComparison, FullModelDepartsFromFirstHarmonicClosedFormAsMuGrows) {
  const double d2r = std::numbers::pi / 180.0;
  const Controls c{8.0 * d2r, 1.5 * d2r, -4.0 * d2r};
  double previous = 0.0;
  std::printf(
      "| μ | quantity | closed form | full, H = 1 | full, H = 17 |\n|---|---|---|---|---|\n");
  for (double mu : {0.1, 0.2, 0.3}) {
    const double alpha = 3.0 * d2r * mu / 0.1;
    RotorSpec full = test::seed004_spec(false);
    const RotorModel mf(full);
    Workspace wf(mf);
    const OperatingPoint op = test::flight(mf, mu, alpha);
    const RotorResponse rf = solve_response(mf, op, c, {}, wf);
    ASSERT_TRUE(rf.converged);
    // Same λ, H = 1 with the full aerodynamics.
    full.inflow_model = InflowModel::kPrescribed;
    full.prescribed_lambda_i = rf.lambda_i;
    const RotorModel m1(full);
    Workspace w1(m1);
    ResponseOptions o1;
    o1.harmonics = 1;
    const RotorResponse r1 = solve_response(m1, op, c, o1, w1);
    ASSERT_TRUE(r1.converged);
    const auto fh = first_harmonic_flapping(12.0, 1.1, rf.mu, rf.lambda, c.theta0_rad, 0.0,
                                            c.theta1c_rad, c.theta1s_rad);
    const double ct =
        0.2 * std::numbers::pi *
        (c.theta0_rad / 6 * (1 + 1.5 * mu * mu) + mu * c.theta1s_rad / 4 - rf.lambda / 4);
    const char* names[4] = {"β0 [deg]", "β1c [deg]", "β1s [deg]", "C_T"};
    const double cf[4] = {fh[0] / d2r, fh[1] / d2r, fh[2] / d2r, ct};
    const double h1[4] = {r1.beta0_rad / d2r, r1.beta1c_rad / d2r, r1.beta1s_rad / d2r, r1.CT};
    const double hf[4] = {rf.beta0_rad / d2r, rf.beta1c_rad / d2r, rf.beta1s_rad / d2r, rf.CT};
    for (int k = 0; k < 4; ++k)
      std::printf("| %.1f | %s | %.5f | %.5f | %.5f |\n", mu, names[k], cf[k], h1[k], hf[k]);
    std::printf("| %.1f | λ | %.5f | | |\n", mu, rf.lambda);
    // The full model is close to the closed form (small-angle, linear theory is a good
    // approximation) but not equal, and the departure in 1/rev flapping grows with μ.
    const double dev = std::hypot(hf[1] - cf[1], hf[2] - cf[2]);
    EXPECT_LT(dev, 1.0);  // degrees
    EXPECT_GT(dev, previous);
    previous = dev;
    // The 2/rev flapping (absent from the first-harmonic closed form) grows with μ.
    const auto& b2 = rf.dof_harmonics[0][2];
    std::printf("| %.1f | \\|β2\\| [deg] | 0 | 0 | %.5f |\n", mu, std::hypot(b2.cos, b2.sin) / d2r);
  }
}

}  // namespace
}  // namespace rotordyn::rotor
