#include "core/flow/turbulence.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/alloc_counter.hpp"

namespace aar {
namespace {

/// Table values reproduced to round-off: a few operations on O(1-1000) numbers.
constexpr double kTableTolerance = 1e-12;
/// Covariance identities of 2 x 2 products of O(tau) numbers: 10 eps relative.
constexpr double kCovarianceTolerance = 10 * 2.3e-16;
/// Output covariance through up to 400 powers of Phi: 400 x 4 eps relative, with margin.
constexpr double kLagTolerance = 1e-12;
/// Statistical acceptance: 4 standard deviations of the Bartlett estimate (a false alarm has
/// probability 6e-5 per check; the run is seeded, so the outcome is fixed).
constexpr double kSigmas = 4.0;

/// Exact Dryden autocorrelation rho(xi) of component c (0 = u, else v, w) [-].
double Rho(int c, double xi, double l) {
  const double a = std::abs(xi);
  return c == 0 ? std::exp(-a / l) : std::exp(-a / l) * (1.0 - a / (2.0 * l));
}

TEST(DrydenScales, HighAltitudeFromMilF8785cFig7) {
  // 10 000 ft lies between the 7 500 ft and 15 000 ft points of Fig. 7
  const DrydenScales light = DrydenScalesAt(TurbulenceSeverity::kLight, 3048.0);
  EXPECT_NEAR(light.sigma.x(), (6.7 - 2.1 / 3.0) * 0.3048, kTableTolerance);
  EXPECT_NEAR(light.sigma.z(), 1.8288, kTableTolerance);
  EXPECT_NEAR(light.scale_length.x(), 1750.0 * 0.3048, kTableTolerance);
  EXPECT_NEAR(light.scale_length.z(), 533.4, kTableTolerance);
  EXPECT_NEAR(DrydenScalesAt(TurbulenceSeverity::kModerate, 3048.0).sigma.y(), 2.86512,
              kTableTolerance);
  EXPECT_NEAR(DrydenScalesAt(TurbulenceSeverity::kSevere, 3048.0).sigma.y(), 7.04088,
              kTableTolerance);
}

TEST(DrydenScales, LowAltitudeFormulas) {
  // 500 ft, moderate: W20 = 30 kt, sigma_w = 3 kt, f = 0.177 + 0.000823 h = 0.5885
  const DrydenScales s = DrydenScalesAt(TurbulenceSeverity::kModerate, 500.0 * 0.3048);
  EXPECT_NEAR(s.sigma.z(), 1.5433333333333334, kTableTolerance);
  EXPECT_NEAR(s.sigma.x(), 1.9079243441801765, kTableTolerance);
  EXPECT_NEAR(s.scale_length.z(), 152.4, kTableTolerance);
  EXPECT_NEAR(s.scale_length.x(), 287.931517669529, kTableTolerance);
}

TEST(DrydenScales, TransitionIsContinuous) {
  for (const auto sev : {TurbulenceSeverity::kLight, TurbulenceSeverity::kSevere}) {
    const double h1 = 1000.0 * 0.3048;
    const double h2 = 2000.0 * 0.3048;
    constexpr double kDh = 1e-7;  // half the gap probed across each model boundary [m]
    // |dL/dh| <= (533.4 - 304.8) m / 304.8 m = 0.75 in the blend: 1.5e-7 m across 2 kDh; x6 margin
    constexpr double kTransitionTolerance = 1e-6;
    EXPECT_LT((DrydenScalesAt(sev, h1 - kDh).sigma - DrydenScalesAt(sev, h1 + kDh).sigma).norm(),
              kTransitionTolerance);
    EXPECT_LT(
        (DrydenScalesAt(sev, h2 - kDh).scale_length - DrydenScalesAt(sev, h2 + kDh).scale_length)
            .norm(),
        kTransitionTolerance);
  }
}

DrydenParams DefaultParams(double dt, std::uint64_t seed = 42) {
  return DrydenParams::Make(DrydenScalesAt(TurbulenceSeverity::kModerate, 3048.0), 110.0, dt, 50.0,
                            seed);
}

TEST(DrydenTurbulence, DiscretisationIsExactAtEveryLag) {
  // stationarity: Phi P Phi^T + G G^T = P, and the sampled output covariance c Phi^m P c^T equals
  // the continuous Dryden autocorrelation at lag m dt, for a coarse and a fine step
  for (const double dt : {0.002, 0.5}) {
    const DrydenTurbulence turbulence(DefaultParams(dt));
    const DrydenParams& p = turbulence.params();
    for (int c = 0; c < 3; ++c) {
      const DrydenFilter& f = turbulence.filters()[static_cast<std::size_t>(c)];
      const Eigen::Matrix2d stat = f.phi * f.p * f.phi.transpose() + f.g * f.g.transpose();
      EXPECT_LT((stat - f.p).norm(), kCovarianceTolerance * f.p.norm()) << c << " " << dt;
      const double sigma = p.scales.sigma[c];
      const double l = p.scales.scale_length[c];
      Eigen::Matrix2d phi_m = Eigen::Matrix2d::Identity();
      for (int m = 0; m <= 400; m += 1) {
        const double r = f.c * phi_m * f.p * f.c.transpose();
        EXPECT_NEAR(r / (sigma * sigma), Rho(c, m * dt * p.airspeed, l), kLagTolerance)
            << "component " << c << " lag " << m;
        phi_m = f.phi * phi_m;
      }
    }
  }
}

TEST(DrydenTurbulence, LongRunMatchesTheDrydenVarianceAndCorrelation) {
  constexpr double kDt = 0.05;  // exact discretisation: any step gives the same statistics
  const DrydenTurbulence turbulence(DefaultParams(kDt, 2024));
  const DrydenParams& p = turbulence.params();
  const double tau = p.scales.scale_length.x() / p.airspeed;  // 4.85 s
  constexpr double kRunInScales = 20000.0;  // T = 2e4 tau: 1e4 independent variance samples
  const auto n = static_cast<std::size_t>(kRunInScales * tau / kDt);
  DrydenState state = turbulence.MakeState();
  std::vector<Vec3> g(n);
  for (std::size_t k = 0; k < n; ++k) {
    turbulence.Advance(state);
    g[k] = DrydenTurbulence::Gust(state);
  }
  const std::array<int, 3> lags = {static_cast<int>(std::lround(0.5 * tau / kDt)),
                                   static_cast<int>(std::lround(tau / kDt)),
                                   static_cast<int>(std::lround(2.0 * tau / kDt))};
  for (int c = 0; c < 3; ++c) {
    const double sigma = p.scales.sigma[c];
    const double l = p.scales.scale_length[c];
    const double dxi = p.airspeed * kDt;
    auto rho = [&](long j) { return Rho(c, static_cast<double>(j) * dxi, l); };
    // Bartlett sums over lags out to 40 scale lengths (the tail is below 1e-17)
    const long m = static_cast<long>(40.0 * l / dxi);
    double sum_rho2 = 0.0;
    for (long j = -m; j <= m; ++j) sum_rho2 += rho(j) * rho(j);
    // sample variance: var(s^2)/sigma^4 = (2/N) sum rho_j^2
    double mean = 0.0;
    for (const Vec3& v : g) mean += v[c];
    mean /= static_cast<double>(n);
    double var = 0.0;
    for (const Vec3& v : g) var += (v[c] - mean) * (v[c] - mean);
    var /= static_cast<double>(n);
    const double var_tol = kSigmas * std::sqrt(2.0 * sum_rho2 / static_cast<double>(n));
    EXPECT_NEAR(var / (sigma * sigma), 1.0, var_tol) << "component " << c;
    std::printf("component %d: sigma %.4f m/s, measured %.4f m/s (tolerance on variance %.3f)\n", c,
                sigma, std::sqrt(var), var_tol);
    for (const int lag : lags) {
      double cov = 0.0;
      for (std::size_t k = 0; k + static_cast<std::size_t>(lag) < n; ++k) {
        cov += (g[k][c] - mean) * (g[k + static_cast<std::size_t>(lag)][c] - mean);
      }
      cov /= static_cast<double>(n);
      const double rho_hat = cov / var;
      // Bartlett: var(r_k) = (1/N) sum_j [rho_j^2 + rho_{j+k} rho_{j-k} - 4 rho_k rho_j rho_{j-k}
      //                                    + 2 rho_k^2 rho_j^2]
      double b = 0.0;
      for (long j = -m; j <= m; ++j) {
        b += rho(j) * rho(j) + rho(j + lag) * rho(j - lag) -
             4.0 * rho(lag) * rho(j) * rho(j - lag) + 2.0 * rho(lag) * rho(lag) * rho(j) * rho(j);
      }
      const double rho_tol = kSigmas * std::sqrt(b / static_cast<double>(n));
      EXPECT_NEAR(rho_hat, rho(lag), rho_tol) << "component " << c << " lag " << lag;
      if (lag == lags[1]) {
        // correlation length implied by rho_hat at xi = lag V dt (bisection on the model)
        const double xi = lag * dxi;
        double lo = 0.2 * l;
        double hi = 5.0 * l;
        for (int it = 0; it < 100; ++it) {
          const double mid = 0.5 * (lo + hi);
          (c == 0 ? std::exp(-xi / mid) : std::exp(-xi / mid) * (1.0 - xi / (2.0 * mid))) < rho_hat
              ? lo = mid
              : hi = mid;
        }
        std::printf("component %d: L %.1f m, measured %.1f m (rho(L) %.4f vs %.4f +- %.4f)\n", c, l,
                    0.5 * (lo + hi), rho_hat, rho(lag), rho_tol);
      }
    }
  }
}

TEST(DrydenTurbulence, SameSeedGivesTheSameGustsAndStateCopiesReplay) {
  const DrydenTurbulence a(DefaultParams(0.01, 7));
  const DrydenTurbulence b(DefaultParams(0.01, 7));
  const DrydenTurbulence other(DefaultParams(0.01, 8));
  DrydenState sa = a.MakeState();
  DrydenState sb = b.MakeState();
  DrydenState so = other.MakeState();
  DrydenState snapshot;
  bool differs = false;
  for (int k = 0; k < 1000; ++k) {
    if (k == 500) snapshot = sa;
    a.Advance(sa);
    b.Advance(sb);
    other.Advance(so);
    ASSERT_EQ(DrydenTurbulence::Gust(sa), DrydenTurbulence::Gust(sb)) << k;
    differs = differs || DrydenTurbulence::Gust(so) != DrydenTurbulence::Gust(sa);
  }
  EXPECT_TRUE(differs);
  // replay from the snapshot reproduces the last 500 steps bit for bit
  for (int k = 500; k < 1000; ++k) a.Advance(snapshot);
  EXPECT_EQ(DrydenTurbulence::Gust(snapshot), DrydenTurbulence::Gust(sa));
  EXPECT_EQ(a.GustAft(snapshot, 33.3), a.GustAft(sa, 33.3));
}

TEST(DrydenTurbulence, ASeedGivenToMakeStateIsTheSeedOfTheParameters) {
  const DrydenTurbulence seven(DefaultParams(0.01, 7));
  const DrydenTurbulence eight(DefaultParams(0.01, 8));
  DrydenState a = seven.MakeState(8);
  DrydenState b = eight.MakeState();
  for (int k = 0; k < 100; ++k) {
    seven.Advance(a);
    eight.Advance(b);
    ASSERT_EQ(DrydenTurbulence::Gust(a), DrydenTurbulence::Gust(b)) << k;
  }
  EXPECT_EQ(seven.GustAft(a, 33.3), eight.GustAft(b, 33.3));
}

TEST(DrydenTurbulence, PointsAftSeeTheReferenceGustDelayedByDistanceOverSpeed) {
  constexpr double kDt = 0.01;
  const DrydenTurbulence t(DefaultParams(kDt, 3));
  DrydenState s = t.MakeState();
  const double step_m = t.params().airspeed * kDt;  // 1.1 m per sample
  std::vector<Vec3> past;
  for (int k = 0; k < 200; ++k) {
    t.Advance(s);
    past.push_back(DrydenTurbulence::Gust(s));
  }
  // at whole samples the delayed gust is the stored one; the lag m step/(V dt) is rounded to
  // within m eps, which mixes in that fraction of a neighbour differing by < 20 m/s
  constexpr double kWholeSampleTolerance = 45 * 4 * 2.3e-16 * 20.0;
  for (int m : {0, 1, 10, 45}) {
    EXPECT_LT(
        (t.GustAft(s, m * step_m) - past[past.size() - 1 - static_cast<std::size_t>(m)]).norm(),
        kWholeSampleTolerance)
        << m;
  }
  // between samples: linear interpolation (round-off of two products)
  const Vec3 mid = t.GustAft(s, 10.5 * step_m);
  const Vec3 expected = 0.5 * (past[past.size() - 11] + past[past.size() - 12]);
  EXPECT_LT((mid - expected).norm(), kWholeSampleTolerance);
  // the history covers the configured window, and beyond it the distance is clamped
  EXPECT_GE(static_cast<double>(t.history_size() - 1) * step_m, t.params().max_distance_m);
  EXPECT_EQ(t.GustAft(s, 1e6), t.GustAft(s, t.params().max_distance_m));
  EXPECT_EQ(t.GustAft(s, -5.0), DrydenTurbulence::Gust(s));
}

TEST(DrydenTurbulence, BatchLookupIsBitIdenticalAtEveryDistanceAndHead) {
  constexpr double kDt = 0.01;
  const DrydenTurbulence t(DefaultParams(kDt, 5));
  DrydenState s = t.MakeState();
  std::vector<double> distances;
  for (double d = -3.0; d < t.params().max_distance_m + 5.0; d += 0.37) distances.push_back(d);
  distances.push_back(t.params().max_distance_m);
  std::vector<Vec3> batch(distances.size());
  // the ring buffer's head goes round once, so that every wrap of the indices is met
  for (std::size_t k = 0; k < t.history_size() + 3; ++k) {
    t.Advance(s);
    t.GustsAft(s, distances, batch);
    for (std::size_t i = 0; i < distances.size(); ++i) {
      ASSERT_EQ(batch[i], t.GustAft(s, distances[i])) << "distance " << distances[i];
    }
  }
}

TEST(DrydenTurbulence, AdvanceAndLookupsAllocateNothing) {
  const DrydenTurbulence t(DefaultParams(0.01, 5));
  DrydenState s = t.MakeState();
  Vec3 sum = Vec3::Zero();
  const test::AllocationCounter counter;
  for (int k = 0; k < 1000; ++k) {
    t.Advance(s);
    sum += DrydenTurbulence::Gust(s) + t.GustAft(s, 0.037 * k);
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(sum.allFinite());
  // the counter does see allocations: making a state allocates its history
  const test::AllocationCounter making;
  const DrydenState another = t.MakeState();
  EXPECT_GT(making.count(), 0u);
  EXPECT_EQ(another.history.size(), t.history_size());
}

TEST(DrydenParams, RejectsNonPhysicalValues) {
  const DrydenScales s = DrydenScalesAt(TurbulenceSeverity::kLight, 3048.0);
  EXPECT_THROW((void)DrydenParams::Make(s, 0.0, 0.01, 10.0, 1), std::invalid_argument);
  EXPECT_THROW((void)DrydenParams::Make(s, 100.0, -0.01, 10.0, 1), std::invalid_argument);
  EXPECT_THROW((void)DrydenParams::Make(s, 100.0, 0.01, -1.0, 1), std::invalid_argument);
  DrydenScales bad = s;
  bad.scale_length.y() = 0.0;
  EXPECT_THROW((void)DrydenParams::Make(bad, 100.0, 0.01, 10.0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace aar
