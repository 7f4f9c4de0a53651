#include "rotordyn/blade/beam_modes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "rotordyn/core/error.hpp"

namespace rotordyn::blade {

namespace {

// Local element DOF -> global DOF.
std::array<int, kBeamElementDofs> element_map(int n_elements, int e) {
  std::array<int, kBeamElementDofs> map{};
  for (int d = 0; d < kBeamNodeDofs; ++d) {
    map[d] = beam_node_dof(e, static_cast<BeamNodeDof>(d));
    map[kBeamNodeDofs + d] = beam_node_dof(e + 1, static_cast<BeamNodeDof>(d));
  }
  for (int k = 0; k < kBeamInteriorDofs; ++k)
    map[2 * kBeamNodeDofs + k] = beam_interior_dof(n_elements, e, k);
  return map;
}

// Field group of each global DOF: 0 flap, 1 lag, 2 torsion, 3 axial.
std::vector<int> dof_groups(int n_elements) {
  std::vector<int> group(beam_dof_count(n_elements), 0);
  for (int i = 0; i <= n_elements; ++i) {
    group[beam_node_dof(i, kDofU)] = 3;
    group[beam_node_dof(i, kDofV)] = 1;
    group[beam_node_dof(i, kDofVs)] = 1;
    group[beam_node_dof(i, kDofW)] = 0;
    group[beam_node_dof(i, kDofWs)] = 0;
    group[beam_node_dof(i, kDofPhi)] = 2;
  }
  for (int e = 0; e < n_elements; ++e) {
    group[beam_interior_dof(n_elements, e, 0)] = 2;
    group[beam_interior_dof(n_elements, e, 1)] = 3;
    group[beam_interior_dof(n_elements, e, 2)] = 3;
  }
  return group;
}

}  // namespace

double BeamBlade::tip_radius_m() const {
  double r = root_radius_m;
  for (const BeamSection& s : elements) r += s.length_m;
  return r;
}

int beam_node_dof(int node, BeamNodeDof dof) {
  return kBeamNodeDofs * node + dof;
}
int beam_interior_dof(int n_elements, int element, int k) {
  return kBeamNodeDofs * (n_elements + 1) + kBeamInteriorDofs * element + k;
}
int beam_dof_count(int n_elements) {
  return kBeamNodeDofs * (n_elements + 1) + kBeamInteriorDofs * n_elements;
}

std::string to_string(BeamModeKind kind) {
  switch (kind) {
    case BeamModeKind::kFlap:
      return "flap";
    case BeamModeKind::kLag:
      return "lag";
    case BeamModeKind::kTorsion:
      return "torsion";
    case BeamModeKind::kAxial:
      return "axial";
  }
  return "flap";
}

BeamSystem assemble_beam(const BeamBlade& blade, double omega_rad_s) {
  if (blade.elements.empty()) throw InputError({}, "a blade with at least one beam element");
  if (!std::isfinite(blade.root_radius_m) || blade.root_radius_m < 0.0)
    throw InputError({}, "a finite blade root radius >= 0");
  if (!std::isfinite(omega_rad_s)) throw InputError({}, "a finite rotor speed");
  const BeamRoot& root = blade.root;
  for (double k : {root.flap_spring_Nm_rad, root.lag_spring_Nm_rad, root.pitch_spring_Nm_rad})
    if (!std::isfinite(k) || k < 0.0) throw InputError({}, "finite root springs >= 0");
  const int ne = static_cast<int>(blade.elements.size());
  const int n = beam_dof_count(ne);
  BeamSystem sys;
  sys.mass = Eigen::MatrixXd::Zero(n, n);
  sys.stiffness = Eigen::MatrixXd::Zero(n, n);
  // Element inboard radii, then tension from the tip inward (T(R) = 0).
  std::vector<double> r_in(ne);
  double r = blade.root_radius_m;
  for (int e = 0; e < ne; ++e) {
    r_in[e] = r;
    r += blade.elements[e].length_m;
  }
  double tension_N = 0.0;
  for (int e = ne - 1; e >= 0; --e) {
    const BeamSection& sec = blade.elements[e];
    const BeamElementMatrices km = beam_element_matrices(sec, r_in[e], tension_N, omega_rad_s);
    const auto map = element_map(ne, e);
    for (int a = 0; a < kBeamElementDofs; ++a)
      for (int b = 0; b < kBeamElementDofs; ++b) {
        sys.mass(map[a], map[b]) += km.mass(a, b);
        sys.stiffness(map[a], map[b]) += km.stiffness(a, b);
      }
    tension_N = beam_tension_inboard_N(sec, r_in[e], tension_N, omega_rad_s);
  }
  std::vector<int> fixed;
  if (root.type == BeamRootType::kHingeless) {
    for (int d = 0; d < kBeamNodeDofs; ++d) fixed.push_back(beam_node_dof(0, BeamNodeDof(d)));
  } else {
    // Flap and lag hinges with springs, pitch bearing with a spring (seed 002 notes §1.2,
    // articulated root [R]).
    fixed = {beam_node_dof(0, kDofU), beam_node_dof(0, kDofV), beam_node_dof(0, kDofW)};
    sys.stiffness(beam_node_dof(0, kDofWs), beam_node_dof(0, kDofWs)) += root.flap_spring_Nm_rad;
    sys.stiffness(beam_node_dof(0, kDofVs), beam_node_dof(0, kDofVs)) += root.lag_spring_Nm_rad;
    sys.stiffness(beam_node_dof(0, kDofPhi), beam_node_dof(0, kDofPhi)) += root.pitch_spring_Nm_rad;
  }
  for (int i = 0; i < n; ++i)
    if (std::find(fixed.begin(), fixed.end(), i) == fixed.end()) sys.free_dofs.push_back(i);
  return sys;
}

std::vector<BeamMode> beam_modes(const BeamBlade& blade, double omega_rad_s, int max_modes) {
  const BeamSystem sys = assemble_beam(blade, omega_rad_s);
  const int ne = static_cast<int>(blade.elements.size());
  const int nf = static_cast<int>(sys.free_dofs.size());
  Eigen::MatrixXd kf(nf, nf), mf(nf, nf);
  for (int a = 0; a < nf; ++a)
    for (int b = 0; b < nf; ++b) {
      kf(a, b) = sys.stiffness(sys.free_dofs[a], sys.free_dofs[b]);
      mf(a, b) = sys.mass(sys.free_dofs[a], sys.free_dofs[b]);
    }
  const Eigen::LLT<Eigen::MatrixXd> mass_llt(mf);
  if (mass_llt.info() != Eigen::Success)
    throw InputError({},
                     "a blade mass matrix that is positive definite on the free DOFs "
                     "(every element needs mass > 0, and k_m1² + k_m2² > 0 for torsion)");
  // K x = λ M x solved in shift-invert form M x = μ (K + σM) x, μ = 1/(λ + σ), with σ raised
  // until K + σM is positive definite (σ ≥ Ω² cancels the spin softening). The low modes are
  // then the largest μ, found to relative accuracy; the direct form loses them to round-off of
  // order ε λ_max when EA or EI are stiff.
  const double scale = std::max(kf.diagonal().cwiseAbs().maxCoeff() / mf.diagonal().maxCoeff(),
                                std::numeric_limits<double>::min());
  double sigma = omega_rad_s * omega_rad_s + 1e-10 * scale;
  Eigen::MatrixXd shifted;
  bool positive = false;
  for (int attempt = 0; attempt < 60 && !positive; ++attempt) {
    if (attempt > 0) sigma *= 10.0;
    shifted = kf + sigma * mf;
    positive = Eigen::LLT<Eigen::MatrixXd>(shifted).info() == Eigen::Success;
  }
  if (!positive) throw ConvergenceError("beam eigenproblem: no shift makes K + σM definite");
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(
      mf, shifted, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (solver.info() != Eigen::Success) throw ConvergenceError("beam eigenproblem did not converge");
  const std::vector<int> group = dof_groups(ne);
  const int tip = ne;
  const int tip_dof[4] = {beam_node_dof(tip, kDofW), beam_node_dof(tip, kDofV),
                          beam_node_dof(tip, kDofPhi), beam_node_dof(tip, kDofU)};
  const int count = max_modes > 0 ? std::min(max_modes, nf) : nf;
  std::vector<BeamMode> modes;
  modes.reserve(count);
  for (int j = 0; j < count; ++j) {
    BeamMode mode;
    const int col = nf - 1 - j;  // largest μ first
    mode.eigenvalue_rad2_s2 = 1.0 / solver.eigenvalues()(col) - sigma;
    mode.frequency_rad_s = std::sqrt(std::max(mode.eigenvalue_rad2_s2, 0.0));
    mode.frequency_Hz = mode.frequency_rad_s / (2.0 * std::numbers::pi);
    mode.frequency_per_rev =
        omega_rad_s != 0.0 ? mode.frequency_rad_s / std::abs(omega_rad_s) : 0.0;
    mode.shape = Eigen::VectorXd::Zero(sys.mass.rows());
    const Eigen::VectorXd x = solver.eigenvectors().col(col);
    const Eigen::VectorXd xm = x / std::sqrt(x.dot(mf * x));  // x^T M x = 1
    for (int a = 0; a < nf; ++a) mode.shape(sys.free_dofs[a]) = xm(a);
    // Kinetic energy by field, diagonal blocks of M (couplings are not attributed).
    std::array<double, 4> energy{0.0, 0.0, 0.0, 0.0};
    for (int a : sys.free_dofs)
      for (int b : sys.free_dofs)
        if (group[a] == group[b])
          energy[group[a]] += mode.shape(a) * sys.mass(a, b) * mode.shape(b);
    const double total = energy[0] + energy[1] + energy[2] + energy[3];
    for (double& fraction : energy) fraction = total > 0.0 ? fraction / total : 0.0;
    mode.flap_fraction = energy[0];
    mode.lag_fraction = energy[1];
    mode.torsion_fraction = energy[2];
    mode.axial_fraction = energy[3];
    const int k = static_cast<int>(std::max_element(energy.begin(), energy.end()) - energy.begin());
    mode.kind = static_cast<BeamModeKind>(k);
    if (mode.shape(tip_dof[k]) < 0.0) mode.shape = -mode.shape;
    modes.push_back(std::move(mode));
  }
  return modes;
}

Eigen::VectorXd beam_nodal_values(const Eigen::VectorXd& shape, int n_elements, BeamNodeDof dof) {
  if (n_elements < 1 || shape.size() != beam_dof_count(n_elements))
    throw InputError({}, "a mode shape with beam_dof_count(n_elements) entries");
  Eigen::VectorXd out(n_elements + 1);
  for (int i = 0; i <= n_elements; ++i) out(i) = shape(beam_node_dof(i, dof));
  return out;
}

}  // namespace rotordyn::blade
