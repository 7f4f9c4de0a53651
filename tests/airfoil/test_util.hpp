// Helpers shared by the airfoil tests.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace rotordyn::airfoil::testing {

inline const std::string kMbdynC81 =
    std::string(ROTORDYN_SOURCE_DIR) + "/../shared/data/airfoils/naca0012-mbdyn.c81";
inline const std::string kTestData = std::string(ROTORDYN_TEST_DATA) + "/airfoils";

inline std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  std::string l;
  while (std::getline(s, l)) out.push_back(l);
  return out;
}

inline std::string join(const std::vector<std::string>& lines, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n && i < lines.size(); ++i) out += lines[i] + "\n";
  return out;
}

}  // namespace rotordyn::airfoil::testing
