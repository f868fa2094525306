#pragma once
/// \file
/// Receiver flow tables for the tests: a multilinear field, whose interpolation is exact, sampled
/// on a small grid at a few flight conditions.

#include <vector>

#include "core/common/units.hpp"
#include "core/flow/receiver_table.hpp"

namespace aar::test {

/// Interpolation of a field linear in each variable is exact up to round-off: the 64 weights sum
/// to one and each product costs a few ulps; values are O(100): 64 terms x 4 eps x 100.
inline constexpr double kExactTolerance = 64 * 4 * 2.3e-16 * 100.0;
/// Step used to probe continuity across a cell face [m]; the field changes by at most
/// |grad| h = 10 m/s/m x 1e-9 m across it.
inline constexpr double kFaceStep = 1e-9;
/// Continuity bound: the largest gradient of the random table (|u| <= 10 over 1 m) times the
/// step, times 3 components, plus round-off.
inline constexpr double kContinuityTolerance = 3 * 20.0 * kFaceStep + kExactTolerance;

/// A field linear in each variable separately (multilinear terms included), in R [m/s].
inline Vec3 LinearField(const Vec3& p, double v, double a, double b) {
  return {1.0 + 2.0 * p.x() - 0.5 * p.y() + 0.25 * p.z() + 0.1 * v + 3.0 * a + 0.3 * p.x() * v,
          -1.0 + 0.7 * p.y() + 5.0 * b - 0.2 * p.x() * p.y() * p.z(),
          0.5 * p.z() - 0.02 * v + 4.0 * a * b + 0.1 * p.x() * a};
}

/// A table over box [-1, 3] x [-2, 2] x [0, 1.5] sampling `field` at 3 x 2 x 2 conditions.
template <class F>
ReceiverFlowTableData MakeData(F field) {
  ReceiverFlowTableData d;
  d.box_min_R = Vec3(-1.0, -2.0, 0.0);
  d.spacing_R = Vec3(1.0, 2.0, 0.5);
  d.points = {5, 3, 4};
  d.airspeeds = {80.0, 110.0, 140.0};
  d.alphas = {0.0, 8.0 * kDegToRad};
  d.betas = {-4.0 * kDegToRad, 4.0 * kDegToRad};
  for (double v : d.airspeeds)
    for (double a : d.alphas)
      for (double b : d.betas)
        for (int k = 0; k < d.points[2]; ++k)
          for (int j = 0; j < d.points[1]; ++j)
            for (int i = 0; i < d.points[0]; ++i) {
              const Vec3 p =
                  d.box_min_R + Vec3(i * d.spacing_R.x(), j * d.spacing_R.y(), k * d.spacing_R.z());
              d.increments_R.push_back(field(p, v, a, b));
            }
  return d;
}

}  // namespace aar::test
