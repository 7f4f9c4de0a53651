// Table airfoil: bilinear interpolation in α and Mach of C81 blocks, each on its own grid
// (docs/theory/airfoil.md, "Table airfoil").
#pragma once

#include <string>
#include <vector>

#include "rotordyn/airfoil/airfoil.hpp"
#include "rotordyn/airfoil/c81.hpp"

namespace rotordyn::airfoil {

/// One block prepared for fast lookup: α nodes in radians (deg_to_rad of the table's degrees).
class InterpolatedBlock {
 public:
  InterpolatedBlock() = default;
  explicit InterpolatedBlock(const C81Table& table);
  /// Bilinear interpolation; `alpha_rad` must already be wrapped to [-π, π). Mach is clamped
  /// to the table's range. α outside the table's α range interpolates linearly across the
  /// seam between the last row and the first row + 360 deg. Allocation-free, O(log n).
  double evaluate(double alpha_rad_wrapped, double mach) const;
  const std::vector<double>& alpha_rad() const { return alpha_rad_; }
  const std::vector<double>& mach() const { return mach_; }

 private:
  std::vector<double> alpha_rad_, mach_, values_;
};

class TableAirfoil final : public Airfoil {
 public:
  /// Validates the data (throws rotordyn::InputError).
  explicit TableAirfoil(C81Data data);
  Coefficients evaluate(double alpha_rad, double mach) const override;
  /// Slope of cl between α0 - 2° and α0 + 2° (α0 the zero-lift angle of each CL Mach column),
  /// interpolated linearly in Mach, clamped outside the Mach range.
  double lift_slope_per_rad(double mach) const override;
  std::string name() const override { return data_.name; }
  const C81Data& data() const { return data_; }

 private:
  C81Data data_;
  InterpolatedBlock cl_, cd_, cm_;
  std::vector<double> slope_per_rad_;  ///< per CL Mach column
};

/// Zero-lift angle of one CL Mach column [deg]: the zero crossing (negative to positive cl)
/// nearest to 0 within [-20°, 20°], by linear interpolation between nodes; NaN if none.
double zero_lift_angle_deg(const C81Table& cl, std::size_t j_mach);
/// cl of column j at α [deg] by linear interpolation (with the periodic seam).
double column_value(const C81Table& table, std::size_t j_mach, double alpha_deg);

}  // namespace rotordyn::airfoil
