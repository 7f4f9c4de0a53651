#include "rotordyn/app/cmd_airfoil.hpp"

#include "rotordyn/airfoil/summary.hpp"

namespace rotordyn::app {

int airfoil_show(const std::string& path, bool plots, const std::string& out_dir,
                 std::ostream& out) {
  return airfoil::show_airfoil_file(path, plots, out_dir, out);
}

int airfoil_convert(const std::string& in_path, const std::string& out_path, std::ostream& out) {
  return airfoil::convert_airfoil_file(in_path, out_path, out);
}

}  // namespace rotordyn::app
