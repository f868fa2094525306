#include "core/flow/receiver_table.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/errors.hpp"
#include "core/common/units.hpp"
#include "tests/support/alloc_counter.hpp"
#include "tests/support/flow_table_data.hpp"

namespace aar {
namespace {

using test::kContinuityTolerance;
using test::kExactTolerance;
using test::kFaceStep;
using test::LinearField;
using test::MakeData;

TEST(ReceiverFlowTable, InterpolationIsExactOnAMultilinearField) {
  const ReceiverFlowTable table(MakeData(LinearField), "linear");
  double worst = 0.0;
  for (int n = 0; n < 500; ++n) {
    // a deterministic scatter of points and conditions inside the ranges
    const double s = 0.618033988749895 * n;
    const Vec3 p(-1.0 + 4.0 * (s - std::floor(s)), -2.0 + 4.0 * std::fmod(0.7548776662 * n, 1.0),
                 1.5 * std::fmod(0.5698402910 * n, 1.0));
    const double v = 80.0 + 60.0 * std::fmod(0.3 * n + 0.1, 1.0);
    const double a = 8.0 * kDegToRad * std::fmod(0.37 * n, 1.0);
    const double b = (-4.0 + 8.0 * std::fmod(0.41 * n, 1.0)) * kDegToRad;
    worst = std::max(worst, (table.Increment_R(p, v, a, b) - LinearField(p, v, a, b)).norm());
  }
  EXPECT_LT(worst, kExactTolerance);
}

TEST(ReceiverFlowTable, IsContinuousAcrossCellFaces) {
  // a rough field: independent values at every node
  std::uint32_t seed = 7;  // linear congruential generator, unsigned wrap-around
  auto rough = [&](const Vec3&, double, double, double) {
    seed = (seed * 1103515245u + 12345u) & 0x7fffffffu;
    return Vec3(std::fmod(seed * 1e-3, 10.0), std::fmod(seed * 7e-4, 10.0) - 5.0,
                std::fmod(seed * 3e-4, 10.0));
  };
  const ReceiverFlowTable table(MakeData(rough), "rough");
  // interior faces x = 0, 1, 2; y = 0; z = 0.5, 1 and condition faces V = 110
  double worst = 0.0;
  for (double face : {0.0, 1.0, 2.0}) {
    const Vec3 p(face, 0.3, 0.7);
    worst = std::max(worst, (table.Increment_R(p + Vec3(kFaceStep, 0, 0), 100, 0.05, 0.01) -
                             table.Increment_R(p - Vec3(kFaceStep, 0, 0), 100, 0.05, 0.01))
                                .norm());
  }
  for (double face : {0.5, 1.0}) {
    const Vec3 p(0.4, 0.3, face);
    worst = std::max(worst, (table.Increment_R(p + Vec3(0, 0, kFaceStep), 100, 0.05, 0.01) -
                             table.Increment_R(p - Vec3(0, 0, kFaceStep), 100, 0.05, 0.01))
                                .norm());
  }
  const Vec3 p(0.4, 0.0, 0.7);
  worst = std::max(worst, (table.Increment_R(p + Vec3(0, kFaceStep, 0), 100, 0.05, 0.01) -
                           table.Increment_R(p - Vec3(0, kFaceStep, 0), 100, 0.05, 0.01))
                              .norm());
  worst = std::max(worst, (table.Increment_R(p, 110.0 + kFaceStep, 0.05, 0.01) -
                           table.Increment_R(p, 110.0 - kFaceStep, 0.05, 0.01))
                              .norm());
  EXPECT_LT(worst, kContinuityTolerance);
}

TEST(ReceiverFlowTable, IsZeroOutsideTheBoxAndAtNodesEqualsTheData) {
  const ReceiverFlowTable table(MakeData(LinearField), "linear");
  for (const Vec3& p : {Vec3(-1.001, 0, 0.5), Vec3(3.001, 0, 0.5), Vec3(0, -2.001, 0.5),
                        Vec3(0, 2.001, 0.5), Vec3(0, 0, -0.001), Vec3(0, 0, 1.501)}) {
    EXPECT_EQ(table.Increment_R(p, 110.0, 0.0, 0.0), Vec3::Zero()) << p.transpose();
  }
  // the far corner belongs to the box
  const Vec3 corner(3.0, 2.0, 1.5);
  EXPECT_LT(
      (table.Increment_R(corner, 140.0, 0.0, 0.0) - LinearField(corner, 140.0, 0.0, 0.0)).norm(),
      kExactTolerance);
}

TEST(ReceiverFlowTable, EveryNodeIndexNamesTheNodeWhoseDataTheTableReturnsThere) {
  const ReceiverFlowTableData d = MakeData(LinearField);
  const ReceiverFlowTable table(d, "linear");
  const std::size_t nodes = static_cast<std::size_t>(d.points[0]) *
                            static_cast<std::size_t>(d.points[1]) *
                            static_cast<std::size_t>(d.points[2]);
  for (std::size_t node = 0; node < nodes; ++node) {
    const std::array<std::size_t, 3> ijk = FlowTableNodeIndices(d, node);
    EXPECT_EQ(ijk[0] + static_cast<std::size_t>(d.points[0]) *
                           (ijk[1] + static_cast<std::size_t>(d.points[1]) * ijk[2]),
              node);
    const Vec3 p = FlowTableNodePosition_R(d, node);
    // case 0: the first airspeed, alpha and beta; the table at a node is that node's datum
    EXPECT_LT((table.Increment_R(p, d.airspeeds[0], d.alphas[0], d.betas[0]) - d.increments_R[node])
                  .norm(),
              kExactTolerance)
        << node;
  }
}

TEST(ReceiverFlowTable, ClampsTheFlightConditionOutsideItsRange) {
  const ReceiverFlowTable table(MakeData(LinearField), "linear");
  const Vec3 p(0.5, 0.5, 0.5);
  const double a_max = 8.0 * kDegToRad;
  const double b_min = -4.0 * kDegToRad;
  EXPECT_LT((table.Increment_R(p, 200.0, 1.0, -1.0) - LinearField(p, 140.0, a_max, b_min)).norm(),
            kExactTolerance);
  EXPECT_LT(
      (table.Increment_R(p, 10.0, -1.0, 1.0) - LinearField(p, 80.0, 0.0, 4.0 * kDegToRad)).norm(),
      kExactTolerance);
}

TEST(ReceiverFlowTable, LookupAllocatesNothing) {
  const ReceiverFlowTable table(MakeData(LinearField), "linear");
  Vec3 sum = Vec3::Zero();
  const test::AllocationCounter counter;
  for (int n = 0; n < 1000; ++n) {
    sum += table.Increment_R(Vec3(-1.5 + 0.005 * n, 0.3, 0.7), 70.0 + 0.1 * n, 0.01, 0.0);
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(sum.allFinite());
}

TEST(ReceiverFlowTable, BatchLookupIsBitIdenticalToThePointLookup) {
  // a field that is not multilinear, so that every corner's weight matters
  const ReceiverFlowTable table(MakeData([](const Vec3& p, double v, double a, double b) {
                                  return Vec3(std::sin(p.x() * v * 0.01), std::cos(p.y() + a),
                                              p.z() * p.z() + b * v);
                                }),
                                "smooth");
  std::vector<Vec3> points;
  points.reserve(202);
  for (int n = 0; n < 200; ++n) {
    // through the box and out of it, on nodes and faces as well as inside cells
    points.emplace_back(-1.5 + 0.025 * n, -2.5 + 0.0251 * n, -0.2 + 0.01 * n);
  }
  points.emplace_back(1.0, 0.0, 0.5);  // a node
  points.emplace_back(3.0, 2.0, 1.5);  // the far corner
  std::vector<Vec3> batch(points.size());
  // inside the flight-condition range, on its nodes, and clamped outside it
  for (const Vec3& condition : {Vec3(95.0, 0.03, 0.01), Vec3(110.0, 0.0, -4.0 * kDegToRad),
                                Vec3(200.0, 1.0, -1.0), Vec3(10.0, -1.0, 1.0)}) {
    table.Increments_R(points, condition.x(), condition.y(), condition.z(), batch);
    for (std::size_t i = 0; i < points.size(); ++i) {
      EXPECT_EQ(batch[i], table.Increment_R(points[i], condition.x(), condition.y(), condition.z()))
          << "point " << i << " condition " << condition.transpose();
    }
  }
  const test::AllocationCounter counter;
  table.Increments_R(points, 100.0, 0.02, 0.0, batch);
  EXPECT_EQ(counter.count(), 0u);
}

TEST(ReceiverFlowTable, RejectsDataWithAnIncrementBeyondTheBound) {
  ReceiverFlowTableData d = MakeData(LinearField);
  EXPECT_EQ(FindUnboundedIncrement(d), "");
  EXPECT_DOUBLE_EQ(IncrementBound(d), 280.0);
  // case 4 of 12 (V 80 m/s, alpha 8 deg, beta 4 deg), node 7 = (2, 1, 0): x 1, y 0, z 0 m
  const std::size_t nodes = std::size_t{5} * 3 * 4;
  d.increments_R[3 * nodes + 7] = Vec3(0.0, 2.3e21, 0.0);
  try {
    const ReceiverFlowTable t(d, "generated");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "generated: case V 80 m/s, alpha 8 deg, beta 4 deg, node (2, 1, 0) at R = (1, 0, "
                 "0) m: |increment| 2.3e+21 m/s exceeds 2 V_max = 280 m/s (a potential-flow "
                 "increment is bounded by the free stream)");
  }
}

}  // namespace
}  // namespace aar
