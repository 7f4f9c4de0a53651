#include "rotordyn/blade/gazelle_sa349.hpp"

#include <cmath>

namespace rotordyn::blade {

namespace {

// Seed 002 Table 2 / Appendix B, element 1 = tip ... 8 = root, as the seed lists them.
struct SeedElement {
  double length, ei_y, ei_z, gj, ea, mass, e_g, e_d, km2_sq, km1_sq;
};
constexpr SeedElement kSeed[8] = {
    {0.1000, 0.000781, 0.088477, 0.000724, 50.0, 0.5900, 0.023, -0.060, 0.000381, 0.0000110},
    {0.1000, 0.000494, 0.026000, 0.001800, 50.0, 1.7796, -0.003, -0.060, 0.000180, 0.0000040},
    {0.1760, 0.000620, 0.031780, 0.001184, 50.0, 0.7796, -0.023, 0.057, 0.000248, 0.0000030},
    {0.1015, 0.000608, 0.039430, 0.001077, 50.0, 0.7755, -0.026, 0.057, 0.000248, 0.0000030},
    {0.1015, 0.000597, 0.039430, 0.001077, 50.0, 0.7755, -0.029, 0.057, 0.000248, 0.0000030},
    {0.2124, 0.000012, 0.045540, 0.000964, 50.0, 0.8129, -0.056, 0.010, 0.000249, 0.0000170},
    {0.1181, 0.003862, 0.017200, 0.052152, 50.0, 3.6113, 0.0, 0.0, 0.000155, 0.0000001},
    {0.0695, 0.051004, 0.242910, 0.070430, 50.0, 7.8198, 0.0, 0.0, 0.000544, 0.0001090},
};
constexpr double kChord = 0.0667;           // deck chord / R
constexpr double kRootElementEnd = 0.0905;  // outboard end of element 8 (r/R)

}  // namespace

BeamBlade gazelle_sa349_blade(const GazelleOptions& o) {
  BeamBlade b;
  b.root_radius_m = o.hinge_offset_r;
  const double offset_unit = o.offsets_in_chord ? kChord : 1.0;
  for (int i = 7; i >= 0; --i) {  // root first
    const SeedElement& e = kSeed[i];
    BeamSection s;
    s.length_m = i == 7 ? kRootElementEnd - o.hinge_offset_r : e.length;
    s.mass_kg_m = e.mass;
    s.ei_flap_Nm2 = e.ei_y;
    s.ei_lag_Nm2 = e.ei_z;
    s.gj_Nm2 = e.gj;
    s.ea_N = e.ea;
    s.cg_offset_m = e.e_g * offset_unit;   // UMARC e_g: c.g. ahead, as ours
    s.ac_offset_m = -e.e_d * offset_unit;  // UMARC e_d: a.c. behind; ours ahead
    s.km1_m = std::sqrt(e.km1_sq);
    s.km2_m = std::sqrt(e.km2_sq);
    b.elements.push_back(s);
  }
  b.root.type = BeamRootType::kArticulated;
  b.root.lag_spring_Nm_rad = o.lag_spring;
  b.root.pitch_spring_Nm_rad = o.pitch_spring;
  b.root.lag_damper_Nms_rad = o.lag_damper;
  b.root.pitch_flap_coupling = o.pitch_flap_coupling;
  return b;
}

}  // namespace rotordyn::blade
