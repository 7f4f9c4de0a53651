// What the `modes` analysis does with the rotating beam modes (beam_modes.hpp): selection of a
// modal basis for reduction (seed 002 notes §1.3 step 3: the lowest n of each type, as UMARC's
// flap/lag/torsion "mode_seq", or by count or frequency) and the fan plot — natural
// frequencies against rotor speed with the 1, 2, … /rev excitation lines.
#pragma once

#include <array>
#include <vector>

#include "rotordyn/blade/beam_modes.hpp"

namespace rotordyn::blade {

struct ModeSelectionRule {
  enum class Kind { kCount, kMaxFrequency, kByType };
  Kind kind = Kind::kCount;
  int count = 5;                            ///< kCount: the lowest n modes
  double max_frequency_per_rev = 0.0;       ///< kMaxFrequency: ω/Ω ≤ this
  std::array<int, 4> per_type{0, 0, 0, 0};  ///< kByType: lowest n flap, lag, torsion, axial
};

/// Flags of the selected modes (same order as `modes`, which beam_modes sorts by frequency).
std::vector<bool> select_modes(const std::vector<BeamMode>& modes, const ModeSelectionRule& rule);

/// Frequencies against rotor speed. Modes are numbered by frequency order at each speed (no
/// tracking through crossings); `kind` gives each one's classification at that speed.
struct FanPlot {
  std::vector<double> speed_ratio;  ///< Ω/Ω_nominal
  std::vector<double> rotor_speed_rad_s;
  std::vector<std::vector<double>> frequency_Hz;  ///< [speed][mode]
  std::vector<std::vector<BeamModeKind>> kind;    ///< [speed][mode]
};

/// `speeds` equally spaced rotor speeds from 0 to max_speed_ratio Ω_nominal (25 speeds to
/// 120%: steps of 5%), the lowest `mode_count` modes at each. Throws InputError for
/// speeds < 2, a non-positive ratio or mode count.
FanPlot fan_plot(const BeamBlade& blade, double nominal_omega_rad_s, double max_speed_ratio,
                 int speeds, int mode_count);

}  // namespace rotordyn::blade
