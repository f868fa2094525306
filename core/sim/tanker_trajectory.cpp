#include "core/sim/tanker_trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace aar {

void FitTrajectory(TankerTrajectory& trajectory) {
  const std::vector<double>& t = trajectory.time_s;
  const std::size_t rows = t.size();
  trajectory.second.clear();
  if (rows < kMinTrajectoryRows || trajectory.value.size() != rows) return;
  for (std::size_t i = 1; i < rows; ++i) {
    if (!(t[i] > t[i - 1])) return;
  }
  // unknowns M_1 .. M_{n-1} (n = rows - 1 intervals): the continuity of s' at the inner knots,
  //   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}),
  // with M_0 and M_n eliminated by the not-a-knot conditions (s''' continuous at knots 1 and
  // n - 1): M_0 = ((h_0 + h_1) M_1 - h_0 M_2) / h_1, likewise at the end. Tridiagonal, solved
  // by elimination (the reduced first and last rows stay diagonally dominant: the ratio of
  // their off-diagonal to their diagonal is |h_0 - h_1| / (h_0 + 2 h_1) < 1).
  const std::size_t n = rows - 1;
  const std::size_t m = n - 1;  // unknowns
  std::vector<double> h(n);
  for (std::size_t i = 0; i < n; ++i) h[i] = t[i + 1] - t[i];
  std::vector<double> sub(m), diag(m), sup(m);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = k + 1;
    sub[k] = h[i - 1];
    diag[k] = 2.0 * (h[i - 1] + h[i]);
    sup[k] = h[i];
  }
  // first row: M_0 folded into M_1 and M_2
  diag[0] += h[0] * (h[0] + h[1]) / h[1];
  sup[0] -= h[0] * h[0] / h[1];
  sub[0] = 0.0;
  // last row: M_n folded into M_{n-1} and M_{n-2}
  diag[m - 1] += h[n - 1] * (h[n - 2] + h[n - 1]) / h[n - 2];
  sub[m - 1] -= h[n - 1] * h[n - 1] / h[n - 2];
  trajectory.second.assign(rows, TrajectoryRow{});
  std::vector<double> c(m), r(m);
  for (std::size_t ch = 0; ch < kTrajectoryChannels; ++ch) {
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t i = k + 1;
      const double d_prev = (trajectory.value[i][ch] - trajectory.value[i - 1][ch]) / h[i - 1];
      const double d_next = (trajectory.value[i + 1][ch] - trajectory.value[i][ch]) / h[i];
      r[k] = 6.0 * (d_next - d_prev);
    }
    // forward sweep
    double beta = diag[0];
    r[0] /= beta;
    for (std::size_t k = 1; k < m; ++k) {
      c[k - 1] = sup[k - 1] / beta;
      beta = diag[k] - sub[k] * c[k - 1];
      r[k] = (r[k] - sub[k] * r[k - 1]) / beta;
    }
    for (std::size_t k = m - 1; k-- > 0;) r[k] -= c[k] * r[k + 1];
    for (std::size_t k = 0; k < m; ++k) trajectory.second[k + 1][ch] = r[k];
    const double m1 = r[0];
    const double m2 = r[1];  // m >= 2: at least four rows
    const double mn1 = r[m - 1];
    const double mn2 = r[m - 2];
    trajectory.second[0][ch] = ((h[0] + h[1]) * m1 - h[0] * m2) / h[1];
    trajectory.second[n][ch] = ((h[n - 2] + h[n - 1]) * mn1 - h[n - 1] * mn2) / h[n - 2];
  }
}

void SampleTrajectory(const TankerTrajectory& trajectory, double t_s, TrajectoryRow& value,
                      TrajectoryRow& rate, TrajectoryRow& second) noexcept {
  value.fill(0.0);
  rate.fill(0.0);
  second.fill(0.0);
  const std::vector<double>& t = trajectory.time_s;
  if (t.size() < kMinTrajectoryRows || trajectory.second.size() != t.size()) return;
  // the interval [t_i, t_{i+1}] holding t_s (the first or the last beyond the ends)
  const auto it = std::upper_bound(t.begin(), t.end(), t_s);
  const std::size_t i =
      std::clamp<std::size_t>(static_cast<std::size_t>(it - t.begin()), 1, t.size() - 1) - 1;
  const double h = t[i + 1] - t[i];
  const bool before = t_s < t.front();
  const bool after = t_s > t.back();
  // beyond an end: the end knot's value and rate, linear in time
  const double x = before ? 0.0 : after ? h : t_s - t[i];
  const double w = h - x;
  for (std::size_t ch = 0; ch < kTrajectoryChannels; ++ch) {
    const double y0 = trajectory.value[i][ch];
    const double y1 = trajectory.value[i + 1][ch];
    const double m0 = trajectory.second[i][ch];
    const double m1 = trajectory.second[i + 1][ch];
    value[ch] = (m0 * w * w * w + m1 * x * x * x) / (6.0 * h) + (y0 / h - m0 * h / 6.0) * w +
                (y1 / h - m1 * h / 6.0) * x;
    rate[ch] = (-m0 * w * w + m1 * x * x) / (2.0 * h) + (y1 - y0) / h - (m1 - m0) * h / 6.0;
    second[ch] = (m0 * w + m1 * x) / h;
    if (before || after) {
      value[ch] += rate[ch] * (t_s - (before ? t.front() : t.back()));
      second[ch] = 0.0;
    }
  }
}

TrajectoryPose TrajectoryPoseAt(const TankerTrajectory& trajectory, double t_s) noexcept {
  TrajectoryRow y{}, dy{}, ddy{};
  SampleTrajectory(trajectory, t_s, y, dy, ddy);
  TrajectoryPose pose;
  pose.p_W = Vec3(y[kTrajectoryNorth], y[kTrajectoryEast], y[kTrajectoryDown]);
  pose.v_W = Vec3(dy[kTrajectoryNorth], dy[kTrajectoryEast], dy[kTrajectoryDown]);
  pose.a_W = Vec3(ddy[kTrajectoryNorth], ddy[kTrajectoryEast], ddy[kTrajectoryDown]);
  const double phi = y[kTrajectoryRoll];
  const double theta = y[kTrajectoryPitch];
  const double psi = y[kTrajectoryYaw];
  pose.q_WT = Quat(Eigen::AngleAxisd(psi, Vec3::UnitZ()) * Eigen::AngleAxisd(theta, Vec3::UnitY()) *
                   Eigen::AngleAxisd(phi, Vec3::UnitX()));
  // the axes the three angles turn about, in W, and the rates at which those axes turn
  const Vec3 a1 = Vec3::UnitZ();
  const Vec3 a2(-std::sin(psi), std::cos(psi), 0.0);
  const Vec3 a3(std::cos(psi) * std::cos(theta), std::sin(psi) * std::cos(theta), -std::sin(theta));
  const double psi_dot = dy[kTrajectoryYaw];
  const double theta_dot = dy[kTrajectoryPitch];
  const double phi_dot = dy[kTrajectoryRoll];
  const Vec3 a2_dot = psi_dot * a1.cross(a2);
  const Vec3 a3_dot = (psi_dot * a1 + theta_dot * a2).cross(a3);
  pose.w_W = psi_dot * a1 + theta_dot * a2 + phi_dot * a3;
  pose.w_dot_W = ddy[kTrajectoryYaw] * a1 + ddy[kTrajectoryPitch] * a2 + ddy[kTrajectoryRoll] * a3 +
                 theta_dot * a2_dot + phi_dot * a3_dot;
  return pose;
}

}  // namespace aar
