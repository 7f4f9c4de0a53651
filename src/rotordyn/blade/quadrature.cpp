#include "rotordyn/blade/quadrature.hpp"

#include <cmath>
#include <numbers>

#include "rotordyn/core/error.hpp"

namespace rotordyn::blade {

Quadrature gauss_legendre(int n, double a, double b) {
  if (n < 1) throw InputError({}, "Gauss–Legendre rule needs at least 1 point");
  Quadrature q;
  q.nodes.resize(static_cast<std::size_t>(n));
  q.weights.resize(static_cast<std::size_t>(n));
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  for (int i = 0; i < n; ++i) {
    // Initial guess (A&S 22.16.6) then Newton on P_n(x) with the three-term recurrence.
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
    }
    const double w = 2.0 / ((1.0 - x * x) * dp * dp);  // A&S 25.4.29
    // Nodes from cos() come out decreasing: store them increasing.
    q.nodes[static_cast<std::size_t>(n - 1 - i)] = mid + half * x;
    q.weights[static_cast<std::size_t>(n - 1 - i)] = half * w;
  }
  return q;
}

}  // namespace rotordyn::blade
