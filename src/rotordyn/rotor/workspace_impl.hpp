// Internal: contents of rotor::Workspace (scratch memory and warm-start cache).
#pragma once

#include <vector>

#include "rotordyn/periodic/solvers.hpp"
#include "rotordyn/rotor/rotor.hpp"

namespace rotordyn::rotor {

struct Workspace::Impl {
  const RotorModel* model = nullptr;
  // warm start: last converged periodic solution (Fourier series of the state) and inflow
  bool warm_valid = false;
  periodic::FourierSeries warm_series;
  double warm_lambda_i = 0.0;
  periodic::HarmonicBalanceCache hb_cache;
};

}  // namespace rotordyn::rotor
