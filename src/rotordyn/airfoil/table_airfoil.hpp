// Table airfoil: bilinear interpolation in α and Mach of C81 blocks, each on its own grid
// (docs/theory/airfoil.md, "Table airfoil").
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "rotordyn/airfoil/airfoil.hpp"
#include "rotordyn/airfoil/c81.hpp"

namespace rotordyn::airfoil {

/// Lower node, upper node and weight of the upper node of one axis lookup.
struct Bracket {
  std::size_t i0 = 0, i1 = 0;
  double w = 0.0;
};

/// A strictly increasing grid with a uniform auxiliary index over [x_0, x_{n-1}]: cell
/// c = floor((x - x_0)/h) stores the largest node index i <= n-2 with x_i <= x_0 + c h, a
/// starting guess that a short linear search corrects, so the bracket found is exactly the one
/// of a binary search (std::upper_bound) on the same nodes, bit for bit. O(1) for
/// grids whose smallest spacing is at least their span / kMaxCells.
class IndexedGrid {
 public:
  static constexpr std::size_t kMaxCells = 4096;
  IndexedGrid() = default;
  explicit IndexedGrid(std::vector<double> nodes);
  const std::vector<double>& nodes() const { return x_; }
  /// Index i0 in [0, n-2] of the last node x_i0 <= v (0 if v < x_0); requires n >= 2 and
  /// x_0 <= v <= x_{n-1} for the indexed path, anything else (NaN included) takes a binary
  /// search with the same result.
  std::size_t lower_node(double v) const;

 private:
  std::vector<double> x_;
  std::vector<double> step_up_;  ///< x_{i+1} for i < n-2, +inf for i = n-2
  /// Per cell: the node index i below the cell start and x_{i+1} (step_up_[i]).
  struct Cell {
    double step_up;
    std::uint32_t lower;
  };
  std::vector<Cell> cells_;
  double inv_h_ = 0.0;
};

/// One block prepared for fast lookup: α nodes in radians (deg_to_rad of the table's degrees).
class InterpolatedBlock {
 public:
  InterpolatedBlock() = default;
  explicit InterpolatedBlock(const C81Table& table);
  /// Bilinear interpolation; `alpha_rad` must already be wrapped to [-π, π). Mach is clamped
  /// to the table's range. α outside the table's α range interpolates linearly across the
  /// seam between the last row and the first row + 360 deg. Allocation-free, O(1) for
  /// ordinary grids (IndexedGrid).
  double evaluate(double alpha_rad_wrapped, double mach) const {
    return interpolate(locate_alpha(alpha_rad_wrapped), locate_mach(mach));
  }
  /// The two halves of evaluate, so blocks on identical grids can share a bracket.
  Bracket locate_alpha(double alpha_rad_wrapped) const;
  Bracket locate_mach(double mach) const;
  double interpolate(const Bracket& alpha, const Bracket& mach) const {
    const std::size_t nm = nm_;
    const double* v = values_.data();
    const double u = mach.w, t = alpha.w;
    // Bilinear interpolation written as (1-w) v0 + w v1 so that w = 0 and w = 1 give the
    // nodes exactly.
    const double r0 = (1.0 - u) * v[alpha.i0 * nm + mach.i0] + u * v[alpha.i0 * nm + mach.i1];
    const double r1 = (1.0 - u) * v[alpha.i1 * nm + mach.i0] + u * v[alpha.i1 * nm + mach.i1];
    return (1.0 - t) * r0 + t * r1;
  }
  const std::vector<double>& alpha_rad() const { return alpha_.nodes(); }
  const std::vector<double>& mach() const { return mach_.nodes(); }

 private:
  IndexedGrid alpha_, mach_;
  std::vector<double> values_;
  std::size_t nm_ = 0;
  double seam_width_rad_ = 0.0;  ///< first + 2π - last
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
  // Whether the CD / CM block has exactly the α (resp. Mach) nodes of the CL block, so that
  // evaluate can reuse the CL bracket (identical grids give identical brackets).
  bool cd_alpha_as_cl_ = false, cd_mach_as_cl_ = false;
  bool cm_alpha_as_cl_ = false, cm_mach_as_cl_ = false;
  std::vector<double> slope_per_rad_;  ///< per CL Mach column
};

/// Zero-lift angle of one CL Mach column [deg]: the zero crossing (negative to positive cl)
/// nearest to 0 within [-20°, 20°], by linear interpolation between nodes; NaN if none.
double zero_lift_angle_deg(const C81Table& cl, std::size_t j_mach);
/// cl of column j at α [deg] by linear interpolation (with the periodic seam).
double column_value(const C81Table& table, std::size_t j_mach, double alpha_deg);

}  // namespace rotordyn::airfoil
