#include "core/drogue/docking_geometry.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

namespace aar {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
/// Distances of O(1) m built from a few products and a square root: a few ulps.
constexpr double kDistanceTol = 16 * kEps;
/// The shaft's distance to the rim circle comes from a golden-section search over 1.6e-5 of the
/// shaft; at a minimum the distance error is second order: (1.6e-5 x 0.8 m)^2 / 0.06 m ~ 3e-9 m.
constexpr double kShaftTol = 1e-8;

const BasketGeometry kBasket{};
const ProbeGeometry kProbe{};

TEST(DockingGeometry, ChecksRejectEachBadValue) {
  EXPECT_STREQ(CheckProbeGeometry(kProbe), "");
  EXPECT_STREQ(CheckBasketGeometry(kBasket, kProbe.tip_radius), "");
  ProbeGeometry p = kProbe;
  p.axis_R = Vec3(1.0, 0.1, 0.0);
  EXPECT_NE(std::string(CheckProbeGeometry(p)).find("unit"), std::string::npos);
  p = kProbe;
  p.shaft_radius = 2.0 * p.tip_radius;
  EXPECT_NE(std::string(CheckProbeGeometry(p)).find("shaft radius"), std::string::npos);
  p = kProbe;
  p.tip_radius = 0.0;
  EXPECT_NE(std::string(CheckProbeGeometry(p)).find("tip radius"), std::string::npos);
  BasketGeometry b = kBasket;
  b.throat_radius = kProbe.tip_radius;
  EXPECT_NE(std::string(CheckBasketGeometry(b, kProbe.tip_radius)).find("throat radius"),
            std::string::npos);
  b = kBasket;
  b.capture_radius = b.throat_radius - kProbe.tip_radius + 1e-3;
  EXPECT_NE(std::string(CheckBasketGeometry(b, kProbe.tip_radius)).find("capture radius"),
            std::string::npos);
  b = kBasket;
  b.rim_radius = b.throat_radius;
  EXPECT_NE(std::string(CheckBasketGeometry(b, kProbe.tip_radius)).find("rim radius"),
            std::string::npos);
  b = kBasket;
  b.canopy_depth = 0.0;
  EXPECT_NE(std::string(CheckBasketGeometry(b, kProbe.tip_radius)).find("canopy depth"),
            std::string::npos);
}

TEST(DockingGeometry, TipAgainstTheRimTube) {
  // a tip centre 0.1 m aft of the rim circle point and 0.02 m outside it
  const Vec3 c(kBasket.rim_x() - 0.1, 0.0, kBasket.rim_radius + 0.02);
  const FeatureProximity f = ProbeRimProximity(kBasket, kProbe, c, Vec3::UnitX());
  const double d = std::hypot(0.1, 0.02);
  EXPECT_EQ(f.feature, BasketFeature::kRim);
  EXPECT_EQ(f.part, ProbePart::kTip);
  EXPECT_NEAR(f.gap, d - kProbe.tip_radius - kBasket.rim_tube_radius, kDistanceTol);
  const Vec3 n(-0.1 / d, 0.0, 0.02 / d);
  EXPECT_LT((f.normal_D - n).norm(), kDistanceTol);
  const Vec3 circle(kBasket.rim_x(), 0.0, kBasket.rim_radius);
  EXPECT_LT((f.point_D - (circle + kBasket.rim_tube_radius * n)).norm(), kDistanceTol);
}

TEST(DockingGeometry, ShaftAgainstTheRimTube) {
  // the tip well inside the basket, its shaft parallel to the axis at R + h: the shaft line
  // passes the rim circle at distance h, nearer than the tip
  const double h = 0.07;
  const Vec3 c(kBasket.rim_x() + 0.3, kBasket.rim_radius + h, 0.0);
  const FeatureProximity f = ProbeRimProximity(kBasket, kProbe, c, Vec3::UnitX());
  EXPECT_EQ(f.part, ProbePart::kShaft);
  EXPECT_NEAR(f.gap, h - kProbe.shaft_radius - kBasket.rim_tube_radius, kShaftTol);
  EXPECT_LT((f.normal_D - Vec3::UnitY()).norm(), std::sqrt(kShaftTol));
  EXPECT_NEAR(f.probe_point_D.x(), kBasket.rim_x(), std::sqrt(kShaftTol));
}

TEST(DockingGeometry, CanopySidesAndDeepPenetration) {
  // a point on the cone's meridian at mid-depth and the cone's outward normal (x, y plane)
  const double dx = -kBasket.canopy_depth;
  const double drho = kBasket.rim_radius - kBasket.throat_radius;
  const double len = std::hypot(dx, drho);
  const Vec3 n_out(drho / len, -dx / len, 0.0);
  const Vec3 surface(-kBasket.throat_depth - 0.5 * kBasket.canopy_depth,
                     0.5 * (kBasket.throat_radius + kBasket.rim_radius), 0.0);
  const double r = kProbe.tip_radius;
  // 0.1 m inside: the side from the geometry is -1, the gap 0.1 - r, the normal inwards
  TipShellCandidates in = TipShellProximity(kBasket, r, surface - 0.1 * n_out, 0);
  EXPECT_EQ(in.canopy.canopy_side, -1);
  EXPECT_NEAR(in.canopy.gap, 0.1 - r, kDistanceTol);
  EXPECT_LT((in.canopy.normal_D + n_out).norm(), kDistanceTol);
  EXPECT_EQ(in.throat.feature, BasketFeature::kNone);  // not in the throat
  EXPECT_EQ(in.seat.feature, BasketFeature::kNone);
  // 0.05 m outside with the side held at -1 (a tip pushed through from inside): the gap is the
  // penetration 0.05 + r, and the normal still pushes it back inwards
  TipShellCandidates through = TipShellProximity(kBasket, r, surface + 0.05 * n_out, -1);
  EXPECT_NEAR(through.canopy.gap, -0.05 - r, kDistanceTol);
  EXPECT_LT((through.canopy.normal_D + n_out).norm(), kDistanceTol);
  // the same point with a free side is simply outside
  TipShellCandidates out = TipShellProximity(kBasket, r, surface + 0.05 * n_out, 0);
  EXPECT_EQ(out.canopy.canopy_side, 1);
  EXPECT_NEAR(out.canopy.gap, 0.05 - r, kDistanceTol);
}

TEST(DockingGeometry, ThroatAndSeatFromInside) {
  const double r = kProbe.tip_radius;
  // in the throat, 0.01 m off the axis, 0.02 m short of the latch plane
  const Vec3 c(-0.02, 0.0, -0.01);
  const TipShellCandidates s = TipShellProximity(kBasket, r, c, 0);
  EXPECT_EQ(s.throat.feature, BasketFeature::kThroat);
  EXPECT_NEAR(s.throat.gap, kBasket.throat_radius - 0.01 - r, kDistanceTol);
  EXPECT_LT((s.throat.normal_D - Vec3::UnitZ()).norm(), kDistanceTol);  // towards the axis
  EXPECT_EQ(s.seat.feature, BasketFeature::kSeat);
  EXPECT_NEAR(s.seat.gap, 0.02, kDistanceTol);
  EXPECT_EQ(s.seat.normal_D, -Vec3::UnitX());
  // outside the coupling body, ahead of the canopy: neither surface exists from there
  const TipShellCandidates o = TipShellProximity(kBasket, r, Vec3(-0.05, 0.3, 0.0), 0);
  EXPECT_EQ(o.throat.feature, BasketFeature::kNone);
  EXPECT_EQ(o.seat.feature, BasketFeature::kNone);
}

TEST(DockingGeometry, ClearanceIsTheSmallestGap) {
  const Vec3 c(kBasket.rim_x() - 0.1, 0.0, kBasket.rim_radius + 0.02);
  const double rim = ProbeRimProximity(kBasket, kProbe, c, Vec3::UnitX()).gap;
  const TipShellCandidates s = TipShellProximity(kBasket, kProbe.tip_radius, c, 0);
  EXPECT_EQ(ProbeClearance(kBasket, kProbe, c, Vec3::UnitX()), std::min(rim, s.canopy.gap));
}

TEST(DockingGeometry, SweptTestFindsTheFirstTouchAndNeverLate) {
  const double reach = kProbe.tip_radius + kBasket.rim_tube_radius;
  const Vec3 circle(kBasket.rim_x(), kBasket.rim_radius, 0.0);
  const Vec3 back(-kProbe.shaft_length, 0.0, 0.0);
  // head-on along x through the tube: the gap falls at the path's rate, one step is exact
  {
    const Vec3 c0 = circle - Vec3(reach + 0.1, 0.0, 0.0);
    const Vec3 c1 = circle - Vec3(reach - 0.1, 0.0, 0.0);
    const double margin = 0.01;
    const SweptProbeResult r = SweptProbe(kBasket, kProbe, c0, c0 + back, c1, c1 + back, margin);
    EXPECT_TRUE(r.hit);
    EXPECT_NEAR(r.fraction, (0.1 - margin) / 0.2, 1e-12);
  }
  // a grazing sideways path (the tunnelling case): reported no later than the sampled touch
  {
    const double offset = 0.95 * reach;
    const Vec3 c0 = circle + Vec3(-offset, -0.05, 0.0);
    const Vec3 c1 = circle + Vec3(-offset, 0.05, 0.0);
    const SweptProbeResult r = SweptProbe(kBasket, kProbe, c0, c0 + back, c1, c1 + back, 0.0);
    ASSERT_TRUE(r.hit);
    double first = 1.0;
    const int samples = 100000;
    for (int i = 0; i <= samples; ++i) {
      const double t = static_cast<double>(i) / samples;
      const Vec3 c = c0 + t * (c1 - c0);
      if (ProbeClearance(kBasket, kProbe, c, Vec3::UnitX()) <= 0.0) {
        first = t;
        break;
      }
    }
    EXPECT_LE(r.fraction, first);
    EXPECT_GT(r.fraction, first - 1e-3);  // converged onto it, not stopped far early
  }
  // a path well clear of everything
  {
    const Vec3 c0(kBasket.rim_x() - 2.0, 2.0, 0.0);
    const Vec3 c1(kBasket.rim_x() - 1.0, 2.0, 0.0);
    const SweptProbeResult r = SweptProbe(kBasket, kProbe, c0, c0 + back, c1, c1 + back, 0.01);
    EXPECT_FALSE(r.hit);
    EXPECT_EQ(r.fraction, 1.0);
  }
}

TEST(DockingGeometry, FeatureNames) {
  EXPECT_STREQ(BasketFeatureName(BasketFeature::kRim), "rim");
  EXPECT_STREQ(BasketFeatureName(BasketFeature::kCanopy), "canopy");
  EXPECT_STREQ(BasketFeatureName(BasketFeature::kThroat), "throat");
  EXPECT_STREQ(BasketFeatureName(BasketFeature::kSeat), "seat");
  EXPECT_STREQ(BasketFeatureName(BasketFeature::kNone), "none");
}

}  // namespace
}  // namespace aar
