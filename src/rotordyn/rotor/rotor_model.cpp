// RotorModel construction and validation (docs/theory/rigid-blade.md, blade-element.md).
#include <cmath>
#include <numbers>
#include <string>

#include "rotordyn/blade/quadrature.hpp"
#include "rotordyn/core/error.hpp"
#include "rotordyn/inflow/inflow.hpp"
#include "rotordyn/rotor/rotor.hpp"
#include "rotordyn/rotor/workspace_impl.hpp"

namespace rotordyn::rotor {

namespace {
[[noreturn]] void bad(const std::string& key, const std::string& expected) {
  throw InputError({{}, 0, 0, "rotor." + key}, expected);
}
void require(bool ok, const std::string& key, const std::string& expected) {
  if (!ok) bad(key, expected);
}
bool finite_pos(double v) {
  return std::isfinite(v) && v > 0.0;
}
}  // namespace

RotorModel::RotorModel(RotorSpec spec) : spec_(std::move(spec)) {
  const RotorSpec& s = spec_;
  require(s.num_blades >= 1, "num_blades", "at least one blade");
  require(finite_pos(s.radius_m), "radius_m", "a positive radius");
  require(std::isfinite(s.root_cutout_m) && s.root_cutout_m >= 0.0 && s.root_cutout_m < s.radius_m,
          "root_cutout_m", "a root cut-out in [0, R)");
  require(finite_pos(s.rotor_speed_rad_s), "rotor_speed_rad_s", "a positive rotor speed");
  require(
      std::isfinite(s.hinge_offset_m) && s.hinge_offset_m >= 0.0 && s.hinge_offset_m < s.radius_m,
      "hinge_offset_m", "a hinge offset in [0, R)");
  require(!s.airfoils.empty(), "airfoils", "at least one airfoil along the span");
  require(std::isfinite(s.precone_rad) && std::abs(s.precone_rad) < 0.5, "precone_rad",
          "a precone angle below 0.5 rad");
  require(std::isfinite(s.delta3_rad) && std::abs(s.delta3_rad) < 1.4, "delta3_rad",
          "a pitch-flap coupling angle |δ3| < 1.4 rad");
  for (double k : {s.flap_spring_Nm_rad, s.lag_spring_Nm_rad, s.pitch_spring_Nm_rad,
                   s.flap_damper_Nms_rad, s.lag_damper_Nms_rad, s.pitch_damper_Nms_rad})
    require(std::isfinite(k) && k >= 0.0, "springs_and_dampers",
            "non-negative root spring and damper constants");
  require(s.aero.azimuth_steps >= 4, "aero.azimuth_steps", "at least 4 azimuth steps");
  const double R = s.radius_m, xc = s.root_cutout_m / R;

  // ---- stations and weights
  if (s.aero.user_stations_r_over_R.empty()) {
    require(s.aero.radial_stations >= 1, "aero.radial_stations", "at least one radial station");
    const blade::Quadrature q = blade::gauss_legendre(s.aero.radial_stations, xc, 1.0);
    x_ = q.nodes;
    w_ = q.weights;
  } else {
    const auto& u = s.aero.user_stations_r_over_R;
    for (std::size_t i = 0; i < u.size(); ++i)
      require(std::isfinite(u[i]) && u[i] > xc && u[i] <= 1.0 && (i == 0 || u[i] > u[i - 1]),
              "aero.user_stations_r_over_R",
              "strictly increasing stations r/R inside (root cut-out/R, 1]");
    x_ = u;
    w_.resize(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) {  // strip edges halfway between stations
      const double lo = i == 0 ? xc : 0.5 * (u[i - 1] + u[i]);
      const double hi = i + 1 == u.size() ? 1.0 : 0.5 * (u[i] + u[i + 1]);
      w_[i] = hi - lo;
    }
  }
  const std::size_t Nr = x_.size();

  // ---- chord and twist laws
  if (!s.chord_table.empty()) s.chord_table.validate("rotor.chord_table");
  if (!s.twist_table.empty()) s.twist_table.validate("rotor.twist_table");
  if (s.chord_table.empty()) {
    require(finite_pos(s.chord_root_m), "chord_root_m", "a positive root chord");
    require(finite_pos(s.taper_ratio), "taper_ratio", "a positive taper ratio (tip/root chord)");
  }
  auto chord_at = [&](double x) {
    if (!s.chord_table.empty()) return s.chord_table(x);
    return s.chord_root_m * (1.0 + (s.taper_ratio - 1.0) * (x - xc) / (1.0 - xc));
  };
  auto twist_at = [&](double x) {
    if (!s.twist_table.empty()) return s.twist_table(x) - s.twist_table(0.75);
    return s.linear_twist_rad * (x - 0.75);
  };
  chord_.resize(Nr);
  twist_.resize(Nr);
  fade_.resize(Nr);
  linear_.resize(Nr);
  for (std::size_t i = 0; i < Nr; ++i) {
    chord_[i] = chord_at(x_[i]);
    require(finite_pos(chord_[i]), "chord", "a positive chord at every station");
    twist_[i] = twist_at(x_[i]);
    fade_[i] = s.aero.tip_loss == TipLoss::kLiftFade
                   ? inflow::lift_fade(x_[i], s.aero.lift_fade_start_r_over_R)
                   : 1.0;
    const airfoil::Coefficients c0 = s.airfoils.evaluate(x_[i], 0.0, 0.0);
    linear_[i] = {c0.cl, s.airfoils.lift_slope_per_rad(x_[i], 0.0), c0.cd, c0.cm};
  }
  solidity_ = s.num_blades * chord_at(0.75) / (std::numbers::pi * R);
  tan_delta3_ = std::tan(s.delta3_rad);

  // ---- inertia
  const double e = s.hinge_offset_m;
  switch (s.mass_input) {
    case MassInput::kMassPerLength:
      if (s.mass_table.empty()) {
        require(finite_pos(s.mass_per_length_kg_m), "mass_per_length_kg_m",
                "a positive mass per unit length");
        inertia_ = blade::uniform_hinge_inertia(s.mass_per_length_kg_m, R, e);
      } else {
        inertia_ = blade::hinge_inertia(s.mass_table, R, e);
      }
      break;
    case MassInput::kFlapInertia:
      require(finite_pos(s.flap_inertia_kg_m2), "flap_inertia_kg_m2",
              "a positive flap moment of inertia");
      inertia_ =
          blade::uniform_hinge_inertia(3.0 * s.flap_inertia_kg_m2 / std::pow(R - e, 3), R, e);
      break;
    case MassInput::kLockNumber: {
      require(finite_pos(s.lock_number), "lock_number", "a positive Lock number");
      require(finite_pos(s.lock_density_kg_m3), "lock_density_kg_m3", "a positive air density");
      const double a = s.airfoils.lift_slope_per_rad(0.75, 0.0);
      require(finite_pos(a), "airfoils", "a positive lift slope at 0.75R to use the Lock number");
      const double Ib = s.lock_density_kg_m3 * a * chord_at(0.75) * std::pow(R, 4) / s.lock_number;
      inertia_ = blade::uniform_hinge_inertia(3.0 * Ib / std::pow(R - e, 3), R, e);
      break;
    }
  }
  num_dofs_ = s.blade_model == BladeModel::kRigidFlap ? 1 : 3;
  require(std::isfinite(s.pitch_inertia_kg_m2) && s.pitch_inertia_kg_m2 >= 0.0,
          "pitch_inertia_kg_m2", "a non-negative feathering inertia");
  if (num_dofs_ == 3)
    require(s.pitch_inertia_kg_m2 > 0.0, "pitch_inertia_kg_m2",
            "a positive feathering inertia for the flap-lag-torsion blade");
  pitch_inertia_ = s.pitch_inertia_kg_m2;

  const double Om = s.rotor_speed_rad_s;
  k_flap_ = s.flap_frequency_per_rev
                ? blade::flap_spring_for_frequency(inertia_, e, *s.flap_frequency_per_rev, Om)
                : s.flap_spring_Nm_rad;
  k_lag_ = s.lag_frequency_per_rev
               ? blade::lag_spring_for_frequency(inertia_, e, *s.lag_frequency_per_rev, Om)
               : s.lag_spring_Nm_rad;
  if (s.pitch_frequency_per_rev) {
    require(pitch_inertia_ > 0.0, "pitch_inertia_kg_m2",
            "a positive feathering inertia to use pitch_frequency_per_rev");
    k_pitch_ = blade::pitch_spring_for_frequency(pitch_inertia_, *s.pitch_frequency_per_rev, Om);
  } else {
    k_pitch_ = s.pitch_spring_Nm_rad;
  }
  if (num_dofs_ == 3)
    require(k_lag_ > 0.0 || e > 0.0, "lag_spring_Nm_rad",
            "a lag spring or a hinge offset (otherwise the lag DOF has no stiffness)");
}

double RotorModel::disk_area_m2() const {
  return std::numbers::pi * spec_.radius_m * spec_.radius_m;
}

double RotorModel::flap_frequency_per_rev() const {
  return blade::flap_frequency_per_rev(inertia_, spec_.hinge_offset_m, k_flap_,
                                       spec_.rotor_speed_rad_s);
}
double RotorModel::lag_frequency_per_rev() const {
  return blade::lag_frequency_per_rev(inertia_, spec_.hinge_offset_m, k_lag_,
                                      spec_.rotor_speed_rad_s);
}
double RotorModel::pitch_frequency_per_rev() const {
  if (num_dofs_ < 3) return 0.0;
  return blade::pitch_frequency_per_rev(pitch_inertia_, k_pitch_, spec_.rotor_speed_rad_s);
}
double RotorModel::lock_number(double rho) const {
  const double a = spec_.airfoils.lift_slope_per_rad(0.75, 0.0);
  const double R = spec_.radius_m, xc = spec_.root_cutout_m / R;
  const double c =
      spec_.chord_table.empty()
          ? spec_.chord_root_m * (1.0 + (spec_.taper_ratio - 1.0) * (0.75 - xc) / (1.0 - xc))
          : spec_.chord_table(0.75);
  return rho * a * c * std::pow(R, 4) / inertia_.flap_inertia_kg_m2;
}

Workspace::Workspace(const RotorModel& model) : impl_(std::make_unique<Impl>()) {
  impl_->model = &model;
}
Workspace::~Workspace() = default;
Workspace::Workspace(Workspace&&) noexcept = default;
Workspace& Workspace::operator=(Workspace&&) noexcept = default;
long Workspace::azimuth_evaluations() const {
  return impl_->azimuth_evaluations;
}
void Workspace::reset() {
  impl_->warm_valid = false;
  impl_->hb_cache.valid = false;
  impl_->sensitivity.resize(0, 6);
}

}  // namespace rotordyn::rotor
