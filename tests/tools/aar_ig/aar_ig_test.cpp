// aar_ig, headless (Xvfb, Mesa): a snapshot of a running node's hose, compared pixel by pixel
// with the projection of the recorder's rebuilt points of the same frame.

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <osg/Image>
#include <osgDB/ReadFile>

#include "tests/node/e2e/e2e_support.hpp"
#include "tests/support/child_process.hpp"

namespace aar::test::e2e {
namespace {

constexpr double kStopWait_s = 5.0;  // only bounds a failing run
constexpr double kIgWait_s = 120.0;  // the IG ends by itself well within this

/// A hose pixel: the hose is the picture's only saturated orange (kHoseColour of aar_ig, whose
/// hue stays under white light and shading): red above green above blue, hue 15-45 deg.
bool IsHose(const unsigned char* rgb) {
  const int r = rgb[0];
  const int g = rgb[1];
  const int b = rgb[2];
  if (!(r > g && g > b) || r < 60) return false;
  const double hue_fraction = static_cast<double>(g - b) / (r - b);  // 0 red, 1 yellow
  const double saturation = static_cast<double>(r - b) / r;
  return hue_fraction > 0.25 && hue_fraction < 0.75 && saturation > 0.5;
}

/// The RGB bytes of pixel (x, y), y from the bottom (OpenGL's and osg::Image's order).
const unsigned char* Pixel(const osg::Image& image, int x, int y) {
  return image.data(static_cast<unsigned>(x), static_cast<unsigned>(y));
}

struct Projected {
  double x_px;       // from the left
  double y_px;       // from the bottom
  double radius_px;  // the hose's radius seen at this point
};

double DistanceToSegment(double px, double py, const Projected& a, const Projected& b) {
  const double dx = b.x_px - a.x_px;
  const double dy = b.y_px - a.y_px;
  const double l2 = dx * dx + dy * dy;
  const double t =
      l2 > 0.0 ? std::clamp(((px - a.x_px) * dx + (py - a.y_px) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(px - a.x_px - t * dx, py - a.y_px - t * dy);
}

TEST(AarIg, ASnapshotShowsTheHoseWhereTheRecordersPointsProject) {
  const int domain = TestDomain(51);
  const auto dir = ScratchDir("aar_ig");
  const std::string on_domain = DomainSetting(51);
  const std::string config = DefaultConfigPath();
  const std::string png = (dir / "snapshot.png").string();
  constexpr int kPoints = 129;
  ChildProcess recorder(RecorderCommand(domain, dir / "recorder", kPoints),
                        (dir / "recorder.log").string());
  ChildProcess ig({XVFB_RUN_EXE, "-a", "-s", "-screen 0 1280x720x24", AAR_IG_EXE, "--config",
                   config, "--set", on_domain, "--snapshot", png, "--snapshot-after", "1",
                   "--timeout", "60", "--width", "960", "--height", "540"},
                  (dir / "ig.log").string());
  // the run starts once the IG's readers exist (the IG says so after its OpenGL context is up),
  // and goes in real time, so that the best-effort recorder keeps every frame the IG may show
  const auto ig_ready_by =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(kIgWait_s);
  while (ig.Log().find("waiting for aar/HoseModel") == std::string::npos &&
         std::chrono::steady_clock::now() < ig_ready_by) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_NE(ig.Log().find("waiting for aar/HoseModel"), std::string::npos) << ig.Log();
  ChildProcess node(NodeCommand(domain, {}), (dir / "node.log").string());
  ChildProcess player(
      {AAR_PLAYER_EXE, "--config", config, "--set", on_domain, "--scenario",
       std::string(AAR_SOURCE_DIR) + "/config/scenarios/approach.yaml", "--duration", "20"},
      (dir / "player.log").string());
  EXPECT_EQ(ig.Wait(kIgWait_s), 0) << ig.Log();
  player.Stop(SIGINT, kStopWait_s);
  EXPECT_EQ(node.Stop(SIGINT, kStopWait_s), 0) << node.Log();
  EXPECT_EQ(recorder.Stop(SIGINT, kStopWait_s), 0) << recorder.Log();

  std::ifstream info_file(png + ".json");
  ASSERT_TRUE(info_file.good()) << ig.Log();
  const nlohmann::json info = nlohmann::json::parse(info_file);
  osg::ref_ptr<osg::Image> image = osgDB::readImageFile(png);
  ASSERT_TRUE(image.valid()) << png;
  const int w = image->s();
  const int h = image->t();
  ASSERT_EQ(w, info["width_px"].get<int>());
  ASSERT_EQ(h, info["height_px"].get<int>());
  ASSERT_EQ(image->getPixelFormat(), static_cast<GLenum>(GL_RGB));

  // the recorder's points of the frame the picture shows, projected with the IG's matrices
  // (OSG's row-vector convention: clip = (p - origin, 1) * view * projection)
  const auto frame = info["frame"].get<unsigned long long>();
  const std::vector<double> view = info["view"].get<std::vector<double>>();
  const std::vector<double> projection = info["projection"].get<std::vector<double>>();
  const std::vector<double> origin = info["origin_W_m"].get<std::vector<double>>();
  const double radius_m = info["hose_radius_m"].get<double>();
  const double focal_px = projection[5] * 0.5 * h;  // P(1,1) = cot(fovy / 2)
  auto times = [](const std::vector<double>& m, const double v[4], double out[4]) {
    for (int c = 0; c < 4; ++c) {
      out[c] = 0.0;
      for (int r = 0; r < 4; ++r) out[c] += v[r] * m[static_cast<std::size_t>(4 * r + c)];
    }
  };
  const Csv points = ReadCsv(dir / "recorder" / "hose_points.csv");
  std::vector<Projected> hose;
  for (std::size_t r = 0; r < points.rows.size(); ++r) {
    if (points.U(r, "frame") != frame) continue;
    const double p[4] = {points.D(r, "x_m") - origin[0], points.D(r, "y_m") - origin[1],
                         points.D(r, "z_m") - origin[2], 1.0};
    double eye[4];
    double clip[4];
    times(view, p, eye);
    times(projection, eye, clip);
    const double depth = -eye[2];
    ASSERT_GT(depth, 0.0) << "a hose point behind the camera";
    hose.push_back({(clip[0] / clip[3] + 1.0) * 0.5 * w, (clip[1] / clip[3] + 1.0) * 0.5 * h,
                    radius_m * focal_px / depth});
  }
  ASSERT_EQ(hose.size(), static_cast<std::size_t>(kPoints))
      << "the recorder has no complete hose of frame " << frame << ": " << recorder.Log();

  // Tolerance: a pixel centre lies up to 0.5 px from the edge it is drawn for; the 16-sided tube
  // is at most r (1 - cos(pi/16)) < 0.02 r inside the circle; the IG's 97-point polyline and the
  // recorder's 129 points differ from the curve by sagittas below 1e-4 m (well under a pixel):
  // 0.5 px + 1 px for those together.
  constexpr double kRasterTolerance_px = 1.5;
  // every hose pixel lies on the projected hose
  int hose_pixels = 0;
  double worst_outside_px = 0.0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!IsHose(Pixel(*image, x, y))) continue;
      ++hose_pixels;
      const double cx = x + 0.5;
      const double cy = y + 0.5;
      double outside = 1e9;
      for (std::size_t i = 0; i + 1 < hose.size(); ++i) {
        const double reach = std::max(hose[i].radius_px, hose[i + 1].radius_px);
        outside = std::min(outside, DistanceToSegment(cx, cy, hose[i], hose[i + 1]) - reach);
      }
      worst_outside_px = std::max(worst_outside_px, outside);
    }
  }
  // the hose crosses a good part of the picture (hundreds of pixels) and is 2-4 pixels wide at
  // 15-45 m: several hundred pixels, not a handful
  constexpr int kMinHosePixels = 300;
  EXPECT_GT(hose_pixels, kMinHosePixels);
  EXPECT_LE(worst_outside_px, kRasterTolerance_px);
  // and the projected hose is drawn: a hose pixel near every point on the picture, but for the
  // last 10 % (the canopy may cover it) and the first 5 % (inside the hose-exit tube)
  int covered = 0;
  int checked = 0;
  for (std::size_t i = kPoints / 20; i < kPoints * 9 / 10; ++i) {
    const Projected& p = hose[i];
    if (p.x_px < 0 || p.y_px < 0 || p.x_px >= w || p.y_px >= h) continue;
    ++checked;
    const int reach = static_cast<int>(std::ceil(p.radius_px + kRasterTolerance_px));
    bool found = false;
    for (int dy = -reach; dy <= reach && !found; ++dy) {
      for (int dx = -reach; dx <= reach && !found; ++dx) {
        const int x = static_cast<int>(p.x_px) + dx;
        const int y = static_cast<int>(p.y_px) + dy;
        found = x >= 0 && y >= 0 && x < w && y < h && IsHose(Pixel(*image, x, y));
      }
    }
    covered += found ? 1 : 0;
  }
  EXPECT_GT(checked, kPoints / 2) << "the hose is not in the picture";
  EXPECT_EQ(covered, checked);
  RecordProperty("hose_pixels", std::to_string(hose_pixels));
  RecordProperty("worst_outside_px", std::to_string(worst_outside_px));
  RecordProperty("frame", std::to_string(frame));
}

}  // namespace
}  // namespace aar::test::e2e
