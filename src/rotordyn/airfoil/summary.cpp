#include "rotordyn/airfoil/summary.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <stdexcept>

#include <fmt/format.h>

#include "rotordyn/airfoil/table_airfoil.hpp"
#include "rotordyn/core/error.hpp"

extern char** environ;

namespace rotordyn::airfoil {

TableSummary summarize(const C81Data& d) {
  const TableAirfoil foil(d);  // validates
  TableSummary s{d.name, d.format, {}, {}};
  for (std::size_t j = 0; j < d.cl.mach.size(); ++j) {
    LiftColumnSummary c{};
    c.mach = d.cl.mach[j];
    c.alpha0_deg = zero_lift_angle_deg(d.cl, j);
    c.lift_slope_per_rad = foil.lift_slope_per_rad(c.mach);
    const double start = std::isnan(c.alpha0_deg) ? 0.0 : c.alpha0_deg;
    c.cl_max = std::nan("");
    c.alpha_cl_max_deg = std::nan("");
    const std::size_t n = d.cl.alpha_deg.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double a = d.cl.alpha_deg[i];
      if (a < start || a > start + 45.0) continue;
      const double v = d.cl.value(i, j);
      if (std::isnan(c.cl_max) || v > c.cl_max) {
        c.cl_max = v;
        c.alpha_cl_max_deg = a;
      }
      if (i + 1 < n && d.cl.value(i + 1, j) < v && v >= c.cl_max) break;  // first local maximum
    }
    s.lift.push_back(c);
  }
  for (std::size_t j = 0; j < d.cd.mach.size(); ++j) {
    // Minimum over the nodes with |α| <= 30 deg (all nodes if none lies there).
    bool any_in_range = false;
    for (double a : d.cd.alpha_deg) any_in_range = any_in_range || std::fabs(a) <= 30.0;
    DragColumnSummary c{d.cd.mach[j], std::nan(""), std::nan("")};
    for (std::size_t i = 0; i < d.cd.alpha_deg.size(); ++i) {
      if (any_in_range && std::fabs(d.cd.alpha_deg[i]) > 30.0) continue;
      if (std::isnan(c.cd_min) || d.cd.value(i, j) < c.cd_min) {
        c.cd_min = d.cd.value(i, j);
        c.alpha_cd_min_deg = d.cd.alpha_deg[i];
      }
    }
    s.drag.push_back(c);
  }
  return s;
}

namespace {
std::string list(const std::vector<double>& v) {
  std::string out;
  for (double x : v) out += fmt::format("{}{}", out.empty() ? "" : " ", x);
  return out;
}
}  // namespace

void print_summary(const C81Data& d, const TableSummary& s, std::ostream& out) {
  out << fmt::format("airfoil: {}\nformat: {}\n", s.name.empty() ? "(no name)" : s.name,
                     to_string(s.format));
  const C81Table* tables[3] = {&d.cl, &d.cd, &d.cm};
  const char* names[3] = {"CL", "CD", "CM"};
  for (int b = 0; b < 3; ++b)
    out << fmt::format("{} block: {} Mach numbers [{}], {} angles from {} to {} deg\n", names[b],
                       tables[b]->mach.size(), list(tables[b]->mach), tables[b]->alpha_deg.size(),
                       tables[b]->alpha_deg.front(), tables[b]->alpha_deg.back());
  out << "lift (CL block):\n  mach   alpha0_deg  slope_per_rad  cl_max  alpha_cl_max_deg\n";
  for (const auto& c : s.lift)
    out << fmt::format(
        "  {:<5}  {:>10}  {:>13.4f}  {:>6.4g}  {:>16}\n", c.mach,
        std::isnan(c.alpha0_deg) ? std::string("none") : fmt::format("{:.3f}", c.alpha0_deg),
        c.lift_slope_per_rad, c.cl_max, c.alpha_cl_max_deg);
  out << "drag (CD block):\n  mach   cd_min   alpha_cd_min_deg\n";
  for (const auto& c : s.drag)
    out << fmt::format("  {:<5}  {:<7.5g}  {}\n", c.mach, c.cd_min, c.alpha_cd_min_deg);
  for (const auto& n : d.notes) out << "note: " << n << "\n";
}

std::string write_polar_csv(const C81Data& d, const std::string& out_dir, const std::string& stem) {
  const TableAirfoil foil(d);
  std::vector<double> mach, alpha;
  for (const C81Table* t : {&d.cl, &d.cd, &d.cm}) {
    mach.insert(mach.end(), t->mach.begin(), t->mach.end());
    alpha.insert(alpha.end(), t->alpha_deg.begin(), t->alpha_deg.end());
  }
  for (auto* v : {&mach, &alpha}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  std::filesystem::create_directories(out_dir);
  const std::string path = (std::filesystem::path(out_dir) / (stem + "_polar.csv")).string();
  std::ofstream f(path);
  if (!f) throw InputError(SourceLocation{path, 0, 0, ""}, "cannot open the file for writing");
  f << "mach,alpha_deg,cl,cd,cm\n";
  for (double m : mach)
    for (double a : alpha) {
      const Coefficients c = foil.evaluate(deg_to_rad(a), m);
      f << fmt::format("{},{},{},{},{}\n", m, a, c.cl, c.cd, c.cm);
    }
  if (!f) throw InputError(SourceLocation{path, 0, 0, ""}, "cannot write the file");
  return path;
}

namespace {
std::string stem_of(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

void run_plot_script(const std::string& csv, const std::string& png_stem,
                     const std::string& title) {
  const std::string python = "/usr/bin/python3";
  const std::string script = std::string(ROTORDYN_SOURCE_DIR) + "/tools/plot_airfoil.py";
  std::vector<std::string> args = {python, script, csv, png_stem, title};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("cannot start " + python + " for the airfoil plots");
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(fmt::format("{} {} failed (status {})", python, script, status));
}
}  // namespace

int show_airfoil_file(const std::string& path, bool plots, const std::string& out_dir,
                      std::ostream& out) {
  const C81Data d = read_airfoil_table_file(path);
  print_summary(d, summarize(d), out);
  if (plots) {
    const std::string stem = stem_of(path);
    const std::string csv = write_polar_csv(d, out_dir, stem);
    const std::string png = (std::filesystem::path(out_dir) / (stem + "_polar")).string();
    run_plot_script(csv, png, d.name.empty() ? stem : d.name);
    out << fmt::format("wrote {}\nwrote {}.png\nwrote {}_zoom.png\n", csv, png, png);
  }
  return 0;
}

int convert_airfoil_file(const std::string& in_path, const std::string& out_path,
                         std::ostream& out) {
  C81Data d = read_airfoil_table_file(in_path);
  if (d.name.size() > 30) d.name.resize(30);
  const std::size_t inexact = write_c81_file(d, out_path);
  out << fmt::format("read {} ({}), wrote {} (C81 fixed-width)\n", in_path, to_string(d.format),
                     out_path);
  for (const auto& n : d.notes) out << "note: " << n << "\n";
  if (inexact > 0)
    out << fmt::format("note: {} values did not fit 7 characters and were rounded\n", inexact);
  return 0;
}

}  // namespace rotordyn::airfoil
