// The elastic rotor of a case (issue 6; docs/case-files.md, "aeroelastic"): built from the
// validated CaseSpec, so that `rotordyn run` and the fuzz target construct the same model.
#pragma once

#include "rotordyn/aeroelastic/elastic_rotor.hpp"
#include "rotordyn/spec/case_spec.hpp"

namespace rotordyn::spec {

/// The elastic rotor of a case: `rotor:` geometry and aerodynamics, each blade's
/// `rotor.structure` beam with its modifiers (rotor.structure.damage and damage.case), the
/// modal basis of `aeroelastic.modes`, and the Table 3 deficiency of damage.case. `baseline`:
/// every blade undamaged (no modifiers, no aerodynamic damage).
aeroelastic::ElasticRotorSpec elastic_rotor_spec(const CaseSpec& spec, bool baseline);

}  // namespace rotordyn::spec
