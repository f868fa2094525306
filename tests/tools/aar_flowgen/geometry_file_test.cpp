#include "tools/aar_flowgen/geometry_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/app/program.hpp"
#include "core/atmosphere/isa.hpp"
#include "core/common/units.hpp"
#include "core/config/receiver_table_file.hpp"
#include "core/flow/potential_body.hpp"
#include "core/flow/receiver_table.hpp"
#include "tests/support/test_files.hpp"

namespace aar::flowgen {
namespace {

const std::string kGeometry =
    std::string(AAR_SOURCE_DIR) + "/config/receivers/gripen_c_geometry.yaml";
const std::string kTable = std::string(AAR_SOURCE_DIR) + "/config/receivers/gripen_c_flow.txt";

/// Flow tangency bound (fraction of V) of the axial-singularity fit on a C1 body, as in
/// tests/core/flow/potential_body_test.cpp (measured there 1.5 %).
constexpr double kTangencyTolerance = 0.025;
/// The shipped table is printed with 3 decimals: rounding 0.5e-3 m/s per component.
constexpr double kPrintTolerance = 0.5e-3 * 1.7320508075688772 + 1e-9;
/// The shipped table must stay small enough to ship [bytes].
constexpr std::uintmax_t kMaxTableBytes = 2'000'000;

TEST(GripenGeometry, HasThePublicDimensions) {
  const GeometryFile f = LoadGeometryFile(kGeometry);
  ASSERT_EQ(f.geometry.surfaces.size(), 1u);
  EXPECT_EQ(f.geometry.surfaces[0].span_m, 8.4);
  EXPECT_EQ(f.geometry.surfaces[0].area_m2, 30.0);
  // 14.1 m to the nozzle, the closure behind it
  bool nozzle = false;
  for (const auto& s : f.geometry.fuselage) nozzle = nozzle || s.distance_aft_m == 14.1;
  EXPECT_TRUE(nozzle);
  // the paper's 10 x 10 x 5 m box
  const ReceiverFlowTableData& g = f.grid;
  for (int d = 0; d < 3; ++d) {
    EXPECT_DOUBLE_EQ(g.spacing_R[d] * (g.points[static_cast<std::size_t>(d)] - 1),
                     d < 2 ? 10.0 : 5.0);
  }
}

/// Largest |(U + u).n|/V on the fuselage for x_R >= x_min where r >= 0.3 r_max (the tips: see
/// tests/core/flow/potential_body_test.cpp).
double WorstTangency(const PotentialBody& body, double v, double x_min) {
  double worst = 0.0;
  const double length = body.nose_x() - body.tail_x();
  for (int k = 0; k < 1000; ++k) {
    const double x = body.tail_x() + length * (k + 0.37) / 1000.0;
    if (x < x_min || body.Radius(x) < 0.3 * 0.85) continue;
    for (double theta : {0.0, 1.3, 2.6, 4.0, 5.2}) {
      const Vec3 p = body.SurfacePoint_R(x, theta);
      const double vn =
          (body.FreeStream_R() + body.Increment_R(p)).dot(body.SurfaceNormal_R(x, theta));
      worst = std::max(worst, std::abs(vn) / v);
    }
  }
  return worst;
}

TEST(GripenGeometry, FlowIsTangentToTheFuselage) {
  // the fuselage alone, over its whole length, at every tabulated alpha and beta
  GeometryFile f = LoadGeometryFile(kGeometry);
  const double a = Isa(AtmosphereParams{}, f.altitude_m).speed_of_sound;
  ReceiverGeometry fuselage = f.geometry;
  fuselage.surfaces.clear();
  for (const double alpha : f.grid.alphas) {
    for (const double beta : f.grid.betas) {
      const PotentialBody body(fuselage, {110.0, alpha, beta, 110.0 / a}, f.segments);
      const double worst = WorstTangency(body, 110.0, body.tail_x());
      std::printf("Gripen fuselage alpha %.0f beta %.0f deg: worst |v_n|/V %.2e\n",
                  alpha * kRadToDeg, beta * kRadToDeg, worst);
      EXPECT_LT(worst, kTangencyTolerance) << alpha << " " << beta;
    }
  }
}

/// With the wing: its vortices are not imaged in the fuselage (no wing-body interference), so
/// tangency is asked only on the forward fuselage inside the table's box, where the wing's
/// induced velocity (bound vortex >= 3.4 m aft: Gamma/(4 pi d) ~ 0.4 % of V per unit C_L) adds to
/// the fit's residual. Bound: the fit's 2.5 % plus 1 %.
constexpr double kTangencyWithWingTolerance = kTangencyTolerance + 0.01;

TEST(GripenGeometry, FlowIsTangentToTheForwardFuselageWithTheWing) {
  const GeometryFile f = LoadGeometryFile(kGeometry);
  const double a = Isa(AtmosphereParams{}, f.altitude_m).speed_of_sound;
  for (const double alpha : f.grid.alphas) {
    const PotentialBody body(f.geometry, {110.0, alpha, 0.0, 110.0 / a}, f.segments);
    const double worst = WorstTangency(body, 110.0, f.grid.box_min_R.x());
    std::printf("Gripen with wing, alpha %.0f deg, C_L %.3f: worst |v_n|/V for x >= %.1f m %.2e\n",
                alpha * kRadToDeg, body.LiftCoefficient(0), f.grid.box_min_R.x(), worst);
    EXPECT_LT(worst, kTangencyWithWingTolerance) << alpha;
  }
}

TEST(GripenTable, IsSmallLoadsAndMatchesTheGeometry) {
  EXPECT_LT(std::filesystem::file_size(kTable), kMaxTableBytes);
  const ReceiverFlowTable table = LoadReceiverFlowTable(kTable);
  const GeometryFile f = LoadGeometryFile(kGeometry);
  EXPECT_EQ(table.data().points, f.grid.points);
  EXPECT_EQ(table.data().airspeeds, f.grid.airspeeds);
  // the shipped table is what the model gives for the shipped geometry (spot checks: the nose
  // tip, two nodes on the axis inside the body, a node ahead of the nose, a corner)
  const double a = Isa(AtmosphereParams{}, f.altitude_m).speed_of_sound;
  const PotentialBody body(f.geometry, {110.0, 6.0 * kDegToRad, 5.0 * kDegToRad, 110.0 / a},
                           f.segments);
  for (const Vec3& node : {Vec3(6.0, 0.0, 0.0), Vec3(4.125, 0.0, 0.0), Vec3(5.375, 0.0, 0.0),
                           Vec3(8.5, -1.25, -1.5), Vec3(1.0, 5.0, 1.5)}) {
    EXPECT_LT((table.Increment_R(node, 110.0, 6.0 * kDegToRad, 5.0 * kDegToRad) -
               body.IncrementOrSurface_R(node))
                  .norm(),
              kPrintTolerance)
        << node.transpose();
  }
}

/// Largest |increment| / V of a physical table (core/flow/receiver_table.hpp): the stagnation
/// value V at the nose tip is the largest a smooth body gives; no other node may exceed it by
/// more than the print rounding. The loader's own bound, 2 V_max, is looser.
constexpr double kLargestIncrementPerAirspeed = 1.0;

TEST(GripenTable, LargestIncrementIsTheStagnationValueAtTheNoseTip) {
  const ReceiverFlowTable table = LoadReceiverFlowTable(kTable);
  const GeometryFile f = LoadGeometryFile(kGeometry);
  const ReceiverFlowTableData& d = table.data();
  const std::size_t nodes = static_cast<std::size_t>(d.points[0]) *
                            static_cast<std::size_t>(d.points[1]) *
                            static_cast<std::size_t>(d.points[2]);
  const Vec3 tip(f.geometry.nose_x_m, 0.0, f.geometry.axis_z_m);
  double largest = 0.0;
  double largest_ratio = 0.0;
  double largest_off_tip = 0.0;
  for (std::size_t n = 0; n < d.increments_R.size(); ++n) {
    const std::size_t c = n / nodes;
    const double v = d.airspeeds[c / (d.alphas.size() * d.betas.size())];
    const double u = d.increments_R[n].norm();
    largest = std::max(largest, u);
    largest_ratio = std::max(largest_ratio, u / v);
    const Vec3 p = FlowTableNodePosition_R(d, n % nodes);
    if ((p - tip).norm() > 1e-9) largest_off_tip = std::max(largest_off_tip, u);
  }
  std::printf("Gripen table: largest |increment| %.3f m/s (%.4f V), largest off the tip %.3f m/s\n",
              largest, largest_ratio, largest_off_tip);
  EXPECT_LE(largest, IncrementBound(d));
  EXPECT_LE(largest_ratio, kLargestIncrementPerAirspeed + kPrintTolerance / d.airspeeds.front());
  // the nose tip node is the stagnation point: increment -U = V (cos a cos b, sin b, sin a cos b)
  for (const double v : d.airspeeds) {
    for (const double alpha : d.alphas) {
      for (const double beta : d.betas) {
        const Vec3 stagnation = v * Vec3(std::cos(alpha) * std::cos(beta), std::sin(beta),
                                         std::sin(alpha) * std::cos(beta));
        EXPECT_LT((table.Increment_R(tip, v, alpha, beta) - stagnation).norm(), kPrintTolerance)
            << v << " " << alpha << " " << beta;
      }
    }
  }
}

TEST(GripenTable, BowWaveAheadOfTheNoseOpposesTheFreeStreamAndDecays) {
  const ReceiverFlowTable table = LoadReceiverFlowTable(kTable);
  const GeometryFile f = LoadGeometryFile(kGeometry);
  for (const double alpha_deg : {0.0, 6.0}) {
    double previous = std::numeric_limits<double>::infinity();
    for (const double d : {1.0, 2.0, 5.0}) {
      const Vec3 p(f.geometry.nose_x_m + d, 0.0, f.geometry.axis_z_m);
      const Vec3 u = table.Increment_R(p, 110.0, alpha_deg * kDegToRad, 0.0);
      std::printf(
          "Gripen table, V 110 m/s, alpha %.0f deg, %.0f m ahead of the nose: "
          "(%.3f, %.3f, %.3f) m/s\n",
          alpha_deg, d, u.x(), u.y(), u.z());
      EXPECT_GT(u.x(), 0.0);  // the free stream is along -x: the increment opposes it
      EXPECT_LT(u.x(), previous);
      previous = u.x();
    }
  }
}

// ---- rejections of the geometry file, each matching its message ------------------------------

/// Writes the shipped geometry with `from` replaced by `to` and expects rejection naming
/// every fragment.
void ExpectRejected(const std::string& from, const std::string& to,
                    const std::vector<std::string>& fragments) {
  std::ifstream in(kGeometry);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  // a folder per test: the rejection tests run two at a time
  const std::filesystem::path dir = test::FreshFolder(
      "geometry_file_test", ::testing::UnitTest::GetInstance()->current_test_info()->name());
  const std::string path = (dir / "geometry_rejected.yaml").string();
  std::ofstream(path) << text;
  try {
    (void)LoadGeometryFile(path);
    ADD_FAILURE() << "accepted " << to;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    for (const auto& f : fragments) EXPECT_NE(m.find(f), std::string::npos) << f << ": " << m;
  }
}

TEST(GeometryFile, RejectsAnUnknownKey) {
  ExpectRejected("  axis_z_m: 0.0", "  axis_z_m: 0.0\n  axis_y_m: 0.0",
                 {"geometry_rejected.yaml: receiver.axis_y_m: unknown key"});
}

TEST(GeometryFile, RejectsAMissingKey) {
  ExpectRejected("  altitude_m: 3048.0", "", {"table.altitude_m: missing"});
}

TEST(GeometryFile, RejectsANonNumber) {
  ExpectRejected("span_m: 8.4", "span_m: wide",
                 {"receiver.lifting_surfaces[0].span_m: 'wide' is not a number [m]"});
}

TEST(GeometryFile, RejectsAValueOutOfRange) {
  ExpectRejected("alphas_deg: [0.0, 6.0, 12.0]", "alphas_deg: [0.0, 6.0, 20.0]",
                 {"table.alphas_deg[2]: value 20.0 deg outside"});
}

TEST(GeometryFile, RejectsAnAxisThatIsNotIncreasing) {
  ExpectRejected("betas_deg: [-5.0, 0.0, 5.0]", "betas_deg: [0.0, -5.0, 5.0]",
                 {"table.betas_deg: values must be strictly increasing"});
}

TEST(GeometryFile, RejectsStationsOutOfOrder) {
  ExpectRejected("- [1.0, 0.29]", "- [0.4, 0.29]",
                 {"fuselage[2]: distances aft must be strictly increasing"});
}

TEST(GeometryFile, RejectsABadStation) {
  ExpectRejected("- [1.0, 0.29]", "- [1.0]",
                 {"receiver.fuselage_m[2]: must be a pair [distance_aft_m, radius_m]"});
}

}  // namespace
}  // namespace aar::flowgen
