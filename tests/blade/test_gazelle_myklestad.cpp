// Finite elements against Myklestad transfer matrices on the SA349/2 Gazelle blade of seed 002
// (issue 4 validation: "Finite elements and Myklestad agree to 0.5% on the first five modes …
// of the Gazelle blade"; docs/theory/myklestad.md, "Gazelle blade").
//
// The Myklestad model (seed 001 Eqs 21–31) has no pitch–flap coupling δ3, so both models are
// run on the Gazelle blade with the deck's delta3_constant 0.0294 set to ZERO. Everything else
// the Gazelle blade uses is in both models: articulated root with lag and pitch springs, c.g.
// offsets (the coupled 5 × 5 determinant), radii of gyration, the very soft element 6. What
// the Myklestad model leaves out that the FE has — axial extension (EA = 50 m0Ω²R²), bending
// rotary inertia — is not switched off: the comparison measures those too. The aerodynamic-
// centre offset and the lag damper enter neither eigenproblem.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "rotordyn/blade/beam_modes.hpp"
#include "rotordyn/blade/gazelle_sa349.hpp"
#include "rotordyn/blade/myklestad.hpp"
#include "rotordyn/core/error.hpp"

namespace rotordyn::blade {
namespace {

BeamBlade gazelle_without_delta3() {
  GazelleOptions o;
  o.pitch_flap_coupling = 0.0;
  return gazelle_sa349_blade(o);
}

// Each of the 8 seed elements split into `parts` equal elements.
BeamBlade refined(const BeamBlade& b, int parts) {
  BeamBlade fine = b;
  fine.elements.clear();
  for (const BeamSection& e : b.elements) {
    BeamSection p = e;
    p.length_m = e.length_m / parts;
    for (int k = 0; k < parts; ++k) fine.elements.push_back(p);
  }
  return fine;
}

// Nondimensional blade (m0 = Ω = R = 1), so frequencies are per rev.
constexpr double kOmega = 1.0;

// First five modes (lag 0.493, flap 1.035, flap 2.666, flap 4.098, torsion 4.279 per rev with
// δ3 = 0): FE with 32 elements against Myklestad with 160 segments agree to 0.5% (measured:
// < 1e-4), and every pair has the same classification.
TEST(GazelleMyklestad, FirstFiveModesAgreeWithFiniteElement) {
  const BeamBlade blade = gazelle_without_delta3();
  const std::vector<BeamMode> fe = beam_modes(refined(blade, 4), kOmega, 5);
  const MyklestadModes my = myklestad_modes(blade, kOmega, 160, 5);
  ASSERT_EQ(fe.size(), 5u);
  ASSERT_EQ(my.modes.size(), 5u);
  const BeamModeKind expected[5] = {BeamModeKind::kLag, BeamModeKind::kFlap, BeamModeKind::kFlap,
                                    BeamModeKind::kFlap, BeamModeKind::kTorsion};
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(my.modes[k].frequency_per_rev / fe[k].frequency_per_rev, 1.0, 5e-3) << k;
    EXPECT_EQ(fe[k].kind, expected[k]) << k;
    EXPECT_EQ(my.modes[k].kind, fe[k].kind) << k;
  }
}

// Station-count convergence on the Gazelle blade: doubling 160 → 320 segments changes each of
// the five modes by < 0.05% (measured: ≤ 2.1e-4, flap 3; 640 segments move it 4.6e-5 more,
// docs/theory/myklestad.md), and both counts are within 0.5% of the FE. (80 segments are
// refused: T l²/EI = 5 > 2 in element 6.)
TEST(GazelleMyklestad, ConvergesWithStationCount) {
  const BeamBlade blade = gazelle_without_delta3();
  const MyklestadModes a = myklestad_modes(blade, kOmega, 160, 5);
  const MyklestadModes b = myklestad_modes(blade, kOmega, 320, 5);
  const std::vector<BeamMode> fe = beam_modes(refined(blade, 4), kOmega, 5);
  ASSERT_EQ(a.modes.size(), 5u);
  ASSERT_EQ(b.modes.size(), 5u);
  ASSERT_EQ(fe.size(), 5u);
  for (int k = 0; k < 5; ++k) {
    const double f0 = a.modes[k].frequency_per_rev, f1 = b.modes[k].frequency_per_rev;
    EXPECT_NEAR(f1 / f0, 1.0, 5e-4) << k;
    EXPECT_NEAR(f1 / fe[k].frequency_per_rev, 1.0, 5e-3) << k;
  }
  EXPECT_THROW(myklestad_modes(blade, kOmega, 80, 5), InputError);
}

// What leaving δ3 out costs: the FE frequencies of the Gazelle blade with the deck's δ3
// (K_Pβ = 0.0294, δ3 = 1.68°) and without. The pitch link couples w' to φ at the root only,
// through K_φ K_Pβ w'(0); measured changes: lag 1 and flap 1 < 1e-5, flap 2 −0.03%, flap 3
// +0.10%, torsion −0.08% (8 elements). They must stay below 0.2% (the δ3 = 0 comparison is then
// representative of the real blade) and be nonzero for the coupled modes (δ3 is really in
// the FE).
TEST(GazelleMyklestad, Delta3MovesFiniteElementFrequenciesLittle) {
  const BeamBlade with = refined(gazelle_sa349_blade(), 4);
  const BeamBlade without = refined(gazelle_without_delta3(), 4);
  const std::vector<BeamMode> a = beam_modes(with, kOmega, 5), b = beam_modes(without, kOmega, 5);
  ASSERT_EQ(a.size(), 5u);
  ASSERT_EQ(b.size(), 5u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(a[k].frequency_per_rev / b[k].frequency_per_rev, 1.0, 2e-3) << k;
    EXPECT_EQ(a[k].kind, b[k].kind) << k;
  }
  for (int k : {2, 3, 4})
    EXPECT_GT(std::abs(a[k].frequency_per_rev / b[k].frequency_per_rev - 1.0), 1e-4) << k;
}

// The Gazelle blade as given (δ3 ≠ 0) is refused by the Myklestad model.
TEST(GazelleMyklestad, Delta3IsRejected) {
  EXPECT_THROW(myklestad_modes(gazelle_sa349_blade(), kOmega, 160, 5), InputError);
}

}  // namespace
}  // namespace rotordyn::blade
