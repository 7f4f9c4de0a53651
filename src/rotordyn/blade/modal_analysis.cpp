#include "rotordyn/blade/modal_analysis.hpp"

#include <cmath>

#include "rotordyn/core/error.hpp"

namespace rotordyn::blade {

std::vector<bool> select_modes(const std::vector<BeamMode>& modes, const ModeSelectionRule& rule) {
  std::vector<bool> chosen(modes.size(), false);
  std::array<int, 4> taken{0, 0, 0, 0};
  for (std::size_t j = 0; j < modes.size(); ++j) {
    switch (rule.kind) {
      case ModeSelectionRule::Kind::kCount:
        chosen[j] = static_cast<int>(j) < rule.count;
        break;
      case ModeSelectionRule::Kind::kMaxFrequency:
        chosen[j] = modes[j].frequency_per_rev <= rule.max_frequency_per_rev;
        break;
      case ModeSelectionRule::Kind::kByType: {
        const int k = static_cast<int>(modes[j].kind);
        if (taken[k] < rule.per_type[k]) {
          chosen[j] = true;
          ++taken[k];
        }
        break;
      }
    }
  }
  return chosen;
}

FanPlot fan_plot(const BeamBlade& blade, double nominal_omega_rad_s, double max_speed_ratio,
                 int speeds, int mode_count) {
  if (speeds < 2 || !(max_speed_ratio > 0.0) || mode_count < 1 ||
      !std::isfinite(nominal_omega_rad_s))
    throw InputError({}, "a fan plot with >= 2 speeds, a speed ratio > 0 and >= 1 mode");
  FanPlot fan;
  fan.speed_ratio.reserve(speeds);
  for (int i = 0; i < speeds; ++i) {
    const double ratio = max_speed_ratio * i / (speeds - 1);
    const double omega = ratio * nominal_omega_rad_s;
    const std::vector<BeamMode> modes = beam_modes(blade, omega, mode_count);
    std::vector<double> hz;
    std::vector<BeamModeKind> kinds;
    for (const BeamMode& m : modes) {
      hz.push_back(m.frequency_Hz);
      kinds.push_back(m.kind);
    }
    fan.speed_ratio.push_back(ratio);
    fan.rotor_speed_rad_s.push_back(omega);
    fan.frequency_Hz.push_back(std::move(hz));
    fan.kind.push_back(std::move(kinds));
  }
  return fan;
}

}  // namespace rotordyn::blade
