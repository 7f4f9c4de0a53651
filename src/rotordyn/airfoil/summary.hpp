// Airfoil table summary, plots and conversion behind `rotordyn airfoil show|convert`
// (docs/theory/airfoil.md, "Summary").
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "rotordyn/airfoil/c81.hpp"

namespace rotordyn::airfoil {

struct LiftColumnSummary {
  double mach;
  double cl_max;  ///< first local maximum of cl at nodes above α0, up to α0 + 45°
  double alpha_cl_max_deg;
  double alpha0_deg;  ///< zero-lift angle (NaN if no crossing in [-20°, 20°])
  double lift_slope_per_rad;
};
struct DragColumnSummary {
  double mach;
  double cd_min;  ///< minimum over the table nodes with |α| <= 30° (all nodes if none)
  double alpha_cd_min_deg;
};
struct TableSummary {
  std::string name;
  TableFormat format;
  std::vector<LiftColumnSummary> lift;
  std::vector<DragColumnSummary> drag;
};

TableSummary summarize(const C81Data& data);
void print_summary(const C81Data& data, const TableSummary& summary, std::ostream& out);

/// Writes `<out_dir>/<stem>_polar.csv` (mach, alpha_deg, cl, cd, cm at every table α node
/// and Mach number, from the interpolating TableAirfoil). Returns the path.
std::string write_polar_csv(const C81Data& data, const std::string& out_dir,
                            const std::string& stem);

/// `airfoil show`: summary on `out`; with `plots`, CSV + PNG in `out_dir` (tools/plot_airfoil.py
/// run with /usr/bin/python3). Bad input throws rotordyn::InputError; a failed plot throws
/// std::runtime_error. Returns 0.
int show_airfoil_file(const std::string& path, bool plots, const std::string& out_dir,
                      std::ostream& out);
/// `airfoil convert`: reads C81 or a polar, writes fixed-width C81; reports values that did
/// not fit 7 characters exactly and the import notes. Returns 0.
int convert_airfoil_file(const std::string& in_path, const std::string& out_path,
                         std::ostream& out);

}  // namespace rotordyn::airfoil
