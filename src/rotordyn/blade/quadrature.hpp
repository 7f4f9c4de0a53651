// Gauss–Legendre quadrature nodes and weights (Golub–Welsch free: Newton on P_n, Abramowitz &
// Stegun 25.4.29). Used for the radial blade integrals (docs/theory/blade-element.md).
#pragma once

#include <vector>

namespace rotordyn::blade {

struct Quadrature {
  std::vector<double> nodes;    ///< increasing, inside (a, b)
  std::vector<double> weights;  ///< sum = b − a
};

/// n-point Gauss–Legendre rule on [a, b] (exact for polynomials of degree ≤ 2n − 1). n ≥ 1.
Quadrature gauss_legendre(int n, double a, double b);

}  // namespace rotordyn::blade
