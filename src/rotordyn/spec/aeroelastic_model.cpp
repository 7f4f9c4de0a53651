#include "rotordyn/spec/aeroelastic_model.hpp"

namespace rotordyn::spec {

aeroelastic::ElasticRotorSpec elastic_rotor_spec(const CaseSpec& s, bool baseline) {
  aeroelastic::ElasticRotorSpec e;
  e.rotor = s.rotor;
  e.root_moments = s.aeroelastic.root_moments;
  e.foreshortening = s.aeroelastic.foreshortening;
  e.inertial_forcing = s.aeroelastic.inertial_forcing;
  const int N = s.rotor.num_blades;
  const DamageCaseSpec& d = s.aeroelastic.damage;
  bool identical = true;
  for (int k = 0; k < N && !baseline; ++k)
    if (s.structure.blade_modified(k)) identical = false;
  if (d.active() && d.aerodynamic && !baseline) identical = false;
  const int count = identical ? 1 : N;
  for (int k = 0; k < count; ++k) {
    aeroelastic::BladeStructureSpec b;
    b.beam = baseline ? s.structure.blade : s.structure.blade_for(k);
    b.modes = s.aeroelastic.modes;
    b.modal_damping_ratio = s.aeroelastic.modal_damping_ratio;
    if (!baseline && d.active() && d.aerodynamic && k == d.blade - 1) {
      rotor::AeroDamage ad;  // seed 002 Table 3
      ad.start_r_over_R = 1.0 - d.outboard_fraction;
      ad.end_r_over_R = 1.0;
      ad.mach_blend_width = d.mach_blend_width;
      b.aero_damage = ad;
    }
    e.blades.push_back(std::move(b));
  }
  return e;
}

}  // namespace rotordyn::spec
