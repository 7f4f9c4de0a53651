#include "rotordyn/blade/section_modifiers.hpp"

#include <cmath>

#include <fmt/format.h>

#include "rotordyn/core/error.hpp"

namespace rotordyn::blade {

BeamBlade split_blade_at(const BeamBlade& blade, double r_m, double tolerance_m) {
  BeamBlade out = blade;
  out.elements.clear();
  double r = blade.root_radius_m;
  for (const BeamSection& e : blade.elements) {
    const double r_out = r + e.length_m;
    if (r_m > r + tolerance_m && r_m < r_out - tolerance_m) {
      BeamSection inner = e, outer = e;
      inner.length_m = r_m - r;
      outer.length_m = r_out - r_m;
      out.elements.push_back(inner);
      out.elements.push_back(outer);
    } else {
      out.elements.push_back(e);
    }
    r = r_out;
  }
  return out;
}

namespace {

void check_scale(const SectionScale& s) {
  const double f[] = {
      s.mass,      s.ei_flap, s.ei_lag, s.gj, s.ea, s.cg_offset, s.tension_axis_offset,
      s.ac_offset, s.km1,     s.km2};
  for (double x : f)
    if (!std::isfinite(x) || x < 0.0) throw InputError({}, "finite section scale factors >= 0");
}

void scale_section(BeamSection& e, const SpanModifier& m) {
  const SectionScale& s = m.scale;
  const double undamaged_cf = e.centrifugal_mass();
  e.mass_kg_m *= s.mass;
  e.centrifugal_mass_kg_m =
      m.centrifugal_mass == CentrifugalMass::kUndamaged
          ? undamaged_cf
          : (e.centrifugal_mass_kg_m < 0.0 ? -1.0 : e.centrifugal_mass_kg_m * s.mass);
  e.ei_flap_Nm2 *= s.ei_flap;
  e.ei_lag_Nm2 *= s.ei_lag;
  e.gj_Nm2 *= s.gj;
  e.ea_N *= s.ea;
  e.cg_offset_m *= s.cg_offset;
  e.tension_axis_offset_m *= s.tension_axis_offset;
  e.ac_offset_m *= s.ac_offset;
  e.km1_m *= s.km1;
  e.km2_m *= s.km2;
}

}  // namespace

BeamBlade apply_modifiers(const BeamBlade& blade, const std::vector<SpanModifier>& modifiers) {
  BeamBlade out = blade;
  const double r0 = blade.root_radius_m, r1 = blade.tip_radius_m();
  const double tol = 1e-9 * (r1 - r0);
  for (const SpanModifier& m : modifiers) {
    check_scale(m.scale);
    if (!(m.r_end_m > m.r_start_m) || m.r_start_m < r0 - tol || m.r_end_m > r1 + tol)
      throw InputError({}, fmt::format("a span range inside the blade [{:.6g}, {:.6g}] m with "
                                       "r_end > r_start (got [{:.6g}, {:.6g}] m)",
                                       r0, r1, m.r_start_m, m.r_end_m));
    out = split_blade_at(out, m.r_start_m, tol);
    out = split_blade_at(out, m.r_end_m, tol);
    double r = out.root_radius_m;
    for (BeamSection& e : out.elements) {
      const double mid = r + 0.5 * e.length_m;
      if (mid > m.r_start_m && mid < m.r_end_m) scale_section(e, m);
      r += e.length_m;
    }
  }
  return out;
}

SpanModifier seed002_damage(double radius_m, double outboard_fraction,
                            CentrifugalMass centrifugal_mass) {
  SpanModifier m;
  m.r_start_m = radius_m * (1.0 - outboard_fraction);
  m.r_end_m = radius_m;
  m.scale.mass = 0.5;
  m.scale.ei_flap = 0.5;
  m.scale.ei_lag = 0.5;
  m.scale.gj = 0.5;
  m.centrifugal_mass = centrifugal_mass;
  return m;
}

}  // namespace rotordyn::blade
