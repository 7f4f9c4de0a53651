// Section aerodynamic coefficients of an airfoil as functions of angle of attack and Mach
// number (docs/theory/airfoil.md). Angles in radians, any value: models wrap α to
// [-π, π) themselves, so reverse flow (|α| > π/2) is handled by the table or the model.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace rotordyn::airfoil {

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
  explicit SpanwiseAirfoils(std::vector<Station> stations);  ///< sorted by r_over_R on entry
  Coefficients evaluate(double r_over_R, double alpha_rad, double mach) const;
  double lift_slope_per_rad(double r_over_R, double mach) const;
  const std::vector<Station>& stations() const { return stations_; }
  bool empty() const { return stations_.empty(); }

 private:
  std::vector<Station> stations_;
};

}  // namespace rotordyn::airfoil
