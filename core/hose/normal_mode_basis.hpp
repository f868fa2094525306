#pragma once
/// \file
/// The normal-mode basis: the lowest natural modes of a finely discretised transverse hose
/// operator, orthonormalised on [0, 1] (the second, selectable basis; DESIGN §4.9).
///
/// Operator: \mu \ddot w = (T w')' - (EI w'')'' on 0 < s < L with the root condition of the basis
/// and an end mass m_tip at s = L (m_tip \ddot w = -T w' + (EI w'')' there, EI w'' = 0). It is
/// discretised by Rayleigh–Ritz on the inner polynomial set \psi_a of core/hose/basis.hpp
/// (n_inner <= kMaxInnerFunctions functions, degree <= n_inner + 2; Gauss–Legendre integration with
/// kMaxQuadraturePoints points, exact for polynomial properties of low degree and spectrally
/// accurate for smooth ones). For the hanging chain J_0(2\omega\sqrt{\xi/g}) is an entire function
/// of s, so the discretisation converges faster than any power of n_inner; clamped roots with small
/// EI have a boundary layer of width \sqrt{EI/T}, resolved by the Legendre clustering near u = 0
/// when n_inner \gg \sqrt{L/\sqrt{EI/T}}. The first n modes (M-orthonormal) are then made
/// L2-orthonormal by Gram–Schmidt in mode order (Cholesky of their Gram matrix), so the first k
/// functions span exactly the first k normal modes: a Galerkin model on n of them reproduces the
/// n lowest frequencies of the fine discretisation. Start-up only (allocates, throws).

#include <functional>

#include "core/hose/basis.hpp"

namespace aar {

/// A transverse hose operator given as functions of arc length s [m].
struct TransverseOperator {
  double length = 0.0;                    ///< hose length L [m]
  double tip_mass = 0.0;                  ///< end mass (the basket's translational mass) [kg]
  std::function<double(double)> mu;       ///< linear density mu(s) [kg/m]
  std::function<double(double)> tension;  ///< steady tension T(s) [N]
  std::function<double(double)> EI;       ///< bending stiffness EI(s) [N m^2]
};

/// The lowest n <= kMaxModesPerDirection normal modes of `op` with root condition `root` and a
/// free end, from n_inner <= kMaxInnerFunctions inner polynomials (n <= n_inner), as an
/// orthonormal Basis (family kNormalModes, Eigenvalue(k) = omega_k^2 of the fine discretisation).
/// Throws std::invalid_argument on bad sizes or a non-positive mass. Not real-time safe.
Basis NormalModeBasis(RootCondition root, int n, const TransverseOperator& op,
                      int n_inner = kMaxInnerFunctions);

}  // namespace aar
