// Section aerodynamic coefficients of an airfoil as functions of angle of attack and Mach
// number (docs/theory/airfoil.md). Angles in radians, any value: models wrap α to
// [-π, π) themselves, so reverse flow (|α| > π/2) is handled by the table or the model.
#pragma once

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace rotordyn::airfoil {

/// Degrees to radians. Table nodes are converted with exactly this function, so
/// evaluate(deg_to_rad(node_deg), node_mach) reproduces a table node bit for bit.
inline double deg_to_rad(double angle_deg) {
  if (angle_deg == 180.0) return std::numbers::pi;
  if (angle_deg == -180.0) return -std::numbers::pi;
  return angle_deg * (std::numbers::pi / 180.0);
}
inline double rad_to_deg(double angle_rad) {
  return angle_rad * (180.0 / std::numbers::pi);
}

/// Wraps an angle to [-π, π). Angles already in range are returned unchanged (bit for bit).
inline double wrap_angle_rad(double angle_rad) {
  constexpr double kPi = std::numbers::pi;
  if (angle_rad >= -kPi && angle_rad < kPi) return angle_rad;
  if (!std::isfinite(angle_rad)) return angle_rad;
  double a = angle_rad - 2.0 * kPi * std::floor((angle_rad + kPi) / (2.0 * kPi));
  if (a >= kPi) a -= 2.0 * kPi;
  if (a < -kPi) a = -kPi;
  return a;
}

/// Lift, drag and quarter-chord pitching moment coefficients (moment positive nose up).
struct Coefficients {
  double cl = 0.0;
  double cd = 0.0;
  double cm = 0.0;
};

/// Interface of every airfoil model. Implementations are immutable and thread-safe.
class Airfoil {
 public:
  virtual ~Airfoil() = default;
  /// Coefficients at angle of attack `alpha_rad` (any real value) and Mach number `mach` (>= 0).
  virtual Coefficients evaluate(double alpha_rad, double mach) const = 0;
  /// Lift-curve slope at small α near the given Mach number [1/rad], for start-up estimates.
  virtual double lift_slope_per_rad(double mach) const = 0;
  virtual std::string name() const = 0;
};

using AirfoilPtr = std::shared_ptr<const Airfoil>;

/// Several airfoils along the span, blended linearly in r/R between stations
/// (docs/theory/airfoil.md, "Radial blending"). Outside the first/last station the
/// nearest airfoil is used.
class SpanwiseAirfoils {
 public:
  struct Station {
    double r_over_R;
    AirfoilPtr airfoil;
  };
  SpanwiseAirfoils() = default;
  explicit SpanwiseAirfoils(AirfoilPtr single);
  /// Stations sorted by r_over_R on entry (strictly increasing, finite, non-null airfoils);
  /// otherwise throws rotordyn::InputError.
  explicit SpanwiseAirfoils(std::vector<Station> stations);
  Coefficients evaluate(double r_over_R, double alpha_rad, double mach) const;
  double lift_slope_per_rad(double r_over_R, double mach) const;
  const std::vector<Station>& stations() const { return stations_; }
  bool empty() const { return stations_.empty(); }

 private:
  /// Index i of the lower station and weight w of station i+1 (w = 0 outside the range).
  void locate(double r_over_R, std::size_t& i, double& w) const;
  std::vector<Station> stations_;
};

}  // namespace rotordyn::airfoil
