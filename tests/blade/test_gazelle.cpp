// Gazelle SA349/2 blade (seed 002 Table 2, Appendix B): rotating frequencies against seed 002
// Table 4, the reading of the seed's data, sensitivity to the choices the seed leaves open,
// damage cases and convergence (docs/theory/beam-element.md, "Gazelle SA349/2").
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "rotordyn/blade/beam_modes.hpp"
#include "rotordyn/blade/gazelle_sa349.hpp"
#include "rotordyn/blade/section_modifiers.hpp"
#include "rotordyn/core/error.hpp"

namespace rotordyn::blade {
namespace {

// The five modes of seed 002 Table 4, in its order: lag 1, flap 1, flap 2, torsion 1, lag 2.
struct Table4 {
  std::array<double, 5> per_rev{};
};
constexpr Table4 kBaseline{{0.492, 1.016, 2.694, 4.289, 4.611}};
constexpr Table4 kDamage1{{0.575, 1.048, 2.783, 4.460, 4.768}};
constexpr Table4 kDamage2{{0.856, 1.181, 2.923, 4.438, 5.056}};
const char* kNames[5] = {"lag 1", "flap 1", "flap 2", "torsion 1", "lag 2"};

// Picks Table 4's modes by classification from modes sorted by frequency.
std::array<double, 5> table4_modes(const std::vector<BeamMode>& modes) {
  std::array<double, 5> out{-1, -1, -1, -1, -1};
  int lag = 0, flap = 0, torsion = 0;
  for (const BeamMode& m : modes) {
    if (m.kind == BeamModeKind::kLag) {
      if (lag == 0) out[0] = m.frequency_per_rev;
      if (lag == 1) out[4] = m.frequency_per_rev;
      ++lag;
    } else if (m.kind == BeamModeKind::kFlap) {
      if (flap < 2) out[1 + flap] = m.frequency_per_rev;
      ++flap;
    } else if (m.kind == BeamModeKind::kTorsion) {
      if (torsion == 0) out[3] = m.frequency_per_rev;
      ++torsion;
    }
  }
  for (double f : out) EXPECT_GT(f, 0.0) << "a Table 4 mode type is missing";
  return out;
}

std::array<double, 5> frequencies(const BeamBlade& b) {
  return table4_modes(beam_modes(b, 1.0, 10));  // nondimensional: Ω = 1, so ω is per rev
}

BeamBlade damaged(double outboard, CentrifugalMass cf) {
  return apply_modifiers(gazelle_sa349_blade(), {seed002_damage(1.0, outboard, cf)});
}

// Seed 002 Table 4 baseline: lag 0.492, flap 1.016, flap 2.694, torsion 4.289, lag 4.611 per
// rev, with the chosen hinge offset 0.044R and pitch restraint 0.15 m0Ω²R³: flap within 3%,
// lag and torsion within 5% (issue 4 validation list).
TEST(Gazelle, BaselineMatchesSeed002Table4) {
  const auto f = frequencies(gazelle_sa349_blade());
  const double tol[5] = {0.05, 0.03, 0.03, 0.05, 0.05};
  for (int k = 0; k < 5; ++k)
    EXPECT_NEAR(f[k] / kBaseline.per_rev[k], 1.0, tol[k]) << kNames[k] << ": " << f[k];
}

// The seed's k_m2² (0.000249 R² in element 6) is smaller than e_g² = 0.056² R² if the offsets
// are fractions of R: no mass distribution has that (Cauchy–Schwarz), so that reading is
// rejected; read as fractions of the chord the data are consistent.
TEST(Gazelle, OffsetsAsFractionsOfRadiusAreInconsistent) {
  GazelleOptions literal;
  literal.offsets_in_chord = false;
  EXPECT_THROW(beam_modes(gazelle_sa349_blade(literal), 1.0, 5), InputError);
  EXPECT_NO_THROW(beam_modes(gazelle_sa349_blade(), 1.0, 5));
}

// The seed's own values read literally (hinge where the element lengths end, r = 0.021R, and
// the deck's pitch spring 0.0150) miss Table 4: the first lag mode by > 5% and the torsion by
// > 5% (issue 4: "the seed's data read literally do not get there").
TEST(Gazelle, LiteralHingeAndPitchSpringMissTable4) {
  GazelleOptions o;
  o.hinge_offset_r = 0.021;
  o.pitch_spring = 0.0150;
  const auto f = frequencies(gazelle_sa349_blade(o));
  EXPECT_LT(f[0] / kBaseline.per_rev[0], 0.95) << f[0];
  EXPECT_LT(f[3] / kBaseline.per_rev[3], 0.95) << f[3];
}

// Sensitivity to the two choices the seed leaves open (printed as the Markdown table of
// docs/theory/beam-element.md). Physical trends: the hinge offset raises the lag frequency
// (ν_ζ² ≈ (e S + K_ζ/Ω²)/I) and the flap frequency (ν_β² ≈ 1 + e S/I); the pitch spring raises
// the torsion frequency, which saturates at its rigid-control value.
TEST(Gazelle, SensitivityToHingeOffsetAndPitchSpring) {
  std::printf("| e/R | K_φ | lag 1 | flap 1 | flap 2 | torsion 1 | lag 2 |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  std::printf("| seed 002 Table 4 | | 0.492 | 1.016 | 2.694 | 4.289 | 4.611 |\n");
  const double offsets[] = {0.021, 0.030, 0.040, 0.044, 0.050, 0.060};
  const double springs[] = {0.0150, 0.05, 0.15, 1.0, 10.0};
  std::array<double, 5> previous{};
  for (double e : offsets) {
    GazelleOptions o;
    o.hinge_offset_r = e;
    const auto f = frequencies(gazelle_sa349_blade(o));
    std::printf("| %.3f | 0.15 | %.3f | %.3f | %.3f | %.3f | %.3f |\n", e, f[0], f[1], f[2], f[3],
                f[4]);
    if (e > offsets[0]) {
      EXPECT_GT(f[0], previous[0]) << "lag 1 rises with e";
      EXPECT_GT(f[1], previous[1]) << "flap 1 rises with e";
      EXPECT_GT(f[4], previous[4]) << "lag 2 rises with e";
    }
    previous = f;
  }
  double torsion_previous = 0.0;
  for (double k : springs) {
    GazelleOptions o;
    o.pitch_spring = k;
    const auto f = frequencies(gazelle_sa349_blade(o));
    std::printf("| 0.044 | %.4g | %.3f | %.3f | %.3f | %.3f | %.3f |\n", k, f[0], f[1], f[2], f[3],
                f[4]);
    EXPECT_GT(f[3], torsion_previous) << "torsion rises with K_φ";
    torsion_previous = f[3];
  }
  // Saturation: from K_φ = 0.15 to 10 the torsion moves < 1%, from 0.015 to 0.15 by > 5%.
  GazelleOptions lo, mid, hi;
  lo.pitch_spring = 0.015;
  mid.pitch_spring = 0.15;
  hi.pitch_spring = 10.0;
  const double t_lo = frequencies(gazelle_sa349_blade(lo))[3];
  const double t_mid = frequencies(gazelle_sa349_blade(mid))[3];
  const double t_hi = frequencies(gazelle_sa349_blade(hi))[3];
  EXPECT_LT(t_hi / t_mid - 1.0, 0.01);
  EXPECT_GT(t_mid / t_lo - 1.0, 0.05);
}

// Seed 002 damage (line 219: EI_y, EI_z, GJ and mass halved on the outboard 10%, 20%). The
// seed's conclusions (line 243, 253): every mode moves and the first lag frequency rises with
// the damage size. The default model (consistent: the halved mass also halves its centrifugal
// tension) must show both.
TEST(Gazelle, DamageMovesEveryModeAndRaisesFirstLag) {
  const auto f0 = frequencies(gazelle_sa349_blade());
  const auto f1 = frequencies(damaged(0.1, CentrifugalMass::kModified));
  const auto f2 = frequencies(damaged(0.2, CentrifugalMass::kModified));
  EXPECT_GT(f1[0], f0[0] * 1.01);
  EXPECT_GT(f2[0], f1[0] * 1.01);
  for (int k = 0; k < 5; ++k) {
    EXPECT_GT(std::abs(f1[k] / f0[k] - 1.0), 1e-3) << kNames[k] << " moves with Damage 1";
    EXPECT_GT(std::abs(f2[k] / f0[k] - 1.0), 1e-3) << kNames[k] << " moves with Damage 2";
  }
  std::printf(
      "| model | case | lag 1 | flap 1 | flap 2 | torsion 1 | lag 2 "
      "|\n|---|---|---|---|---|---|---|\n");
  auto row = [](const char* model, const char* c, const std::array<double, 5>& f) {
    std::printf("| %s | %s | %.3f | %.3f | %.3f | %.3f | %.3f |\n", model, c, f[0], f[1], f[2],
                f[3], f[4]);
  };
  row("seed 002 Table 4", "baseline", kBaseline.per_rev);
  row("seed 002 Table 4", "Damage 1", kDamage1.per_rev);
  row("seed 002 Table 4", "Damage 2", kDamage2.per_rev);
  row("consistent (default)", "baseline", f0);
  row("consistent (default)", "Damage 1", f1);
  row("consistent (default)", "Damage 2", f2);
  row("centrifugal_mass: undamaged", "Damage 1",
      frequencies(damaged(0.1, CentrifugalMass::kUndamaged)));
  row("centrifugal_mass: undamaged", "Damage 2",
      frequencies(damaged(0.2, CentrifugalMass::kUndamaged)));
}

// Where the consistent model departs from the seed: Table 4 has every flap frequency rising
// with damage (Damage 2: flap 1 +16%, flap 2 +8.5%). Halving mass and stiffness together keeps
// the local EI/m, and halving the tip mass also halves its centrifugal stiffening, so the
// consistent model's flap 1 hardly moves (< 1%) and flap 2 falls. Taking the centrifugal
// (Ω²) terms with the UNDAMAGED mass (the named option) reproduces the seed's flap and second
// lag numbers within 4%: the seed's model must have kept the centrifugal loads of the
// undamaged blade. Its first lag (0.856 at Damage 2) is reproduced by neither (0.57, 0.59).
TEST(Gazelle, SeedDamageTrendsNeedUndamagedCentrifugalMass) {
  const auto c2 = frequencies(damaged(0.2, CentrifugalMass::kModified));
  EXPECT_LT(std::abs(c2[1] / kBaseline.per_rev[1] - 1.0), 0.03);  // near baseline flap 1
  EXPECT_LT(c2[2], frequencies(gazelle_sa349_blade())[2]);        // flap 2 falls
  for (const auto& [fraction, seed] : {std::pair{0.1, kDamage1}, std::pair{0.2, kDamage2}}) {
    const auto u = frequencies(damaged(fraction, CentrifugalMass::kUndamaged));
    for (int k : {1, 2, 4})
      EXPECT_NEAR(u[k] / seed.per_rev[k], 1.0, 0.04) << kNames[k] << " outboard " << fraction;
    EXPECT_LT(u[0] / seed.per_rev[0], 0.95) << "first lag: the seed's rise is not reproduced";
  }
}

// Convergence with element count: each seed element split into 1, 2, 4 equal parts. The
// Table 4 modes change by < 0.5% from 8 to 32 elements, and the change at least halves with
// the refinement (h⁴ convergence for the bending modes, h² for torsion).
TEST(Gazelle, ConvergenceWithElementCount) {
  std::vector<std::array<double, 5>> f;
  for (int parts : {1, 2, 4}) {
    BeamBlade b = gazelle_sa349_blade(), fine = b;
    fine.elements.clear();
    for (const BeamSection& e : b.elements) {
      BeamSection p = e;
      p.length_m = e.length_m / parts;
      for (int k = 0; k < parts; ++k) fine.elements.push_back(p);
    }
    f.push_back(frequencies(fine));
  }
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(f[0][k] / f[2][k], 1.0, 5e-3) << kNames[k];
    const double d1 = std::abs(f[1][k] - f[0][k]), d2 = std::abs(f[2][k] - f[1][k]);
    EXPECT_LT(d2, 0.5 * d1 + 1e-9) << kNames[k];
  }
}

}  // namespace
}  // namespace rotordyn::blade
