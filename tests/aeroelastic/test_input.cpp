// Bad input to the elastic rotor throws rotordyn::InputError saying what was expected.
#include <gtest/gtest.h>

#include "aero_test_util.hpp"
#include "rotordyn/aeroelastic/response.hpp"
#include "rotordyn/core/error.hpp"

namespace rotordyn::aeroelastic {
namespace {

ElasticRotorSpec good_spec() {
  ElasticRotorSpec s;
  s.rotor = test::uniform_rotor_spec();
  BladeStructureSpec b;
  b.beam = test::uniform_beam(1.0);
  b.modes.count = 3;
  s.blades = {b};
  return s;
}

TEST(AeroelasticInput, WrongNumberOfBladeStructuresIsRejected) {
  ElasticRotorSpec s = good_spec();
  s.blades.resize(2, s.blades[0]);  // 4 blades: 1 or 4 structures expected
  EXPECT_THROW(ElasticRotor{s}, InputError);
}

TEST(AeroelasticInput, BeamThatDoesNotReachTheTipIsRejected) {
  ElasticRotorSpec s = good_spec();
  s.blades[0].beam.elements.pop_back();
  try {
    const ElasticRotor r(s);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rotor radius"), std::string::npos) << e.what();
  }
}

TEST(AeroelasticInput, UnsupportedOptionsAreRejected) {
  ElasticRotorSpec s = good_spec();
  s.blades[0].beam.precone_rad = 0.02;
  EXPECT_THROW(ElasticRotor{s}, InputError);
  s = good_spec();
  s.blades[0].modal_damping_ratio = -0.1;
  EXPECT_THROW(ElasticRotor{s}, InputError);
  s = good_spec();
  s.blades[0].modes.count = 0;
  EXPECT_THROW(ElasticRotor{s}, InputError);
}

TEST(AeroelasticInput, BadFlightAndBladeIndexAreRejected) {
  const ElasticRotor r(good_spec());
  rotor::OperatingPoint op = test::forward_flight(-1.0, 0.0);
  EXPECT_THROW(solve_elastic_response(r, op, {}), InputError);
  EXPECT_THROW(r.blade(4), InputError);
  EXPECT_THROW(ElasticBladeSystem(r, -1, FlowState{}), InputError);
}

}  // namespace
}  // namespace rotordyn::aeroelastic
