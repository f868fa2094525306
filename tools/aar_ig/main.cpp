/// \file
/// aar_ig: the reference image generator, on OpenSceneGraph. Subscribes to aar/HoseModel,
/// aar/HoseState and aar/AircraftState (the tanker and the receivers), rebuilds the hose from the
/// model's description and the state's coefficients only (tools/ig/aar_hose_ig.h) and draws it as
/// a shaded tube, with the basket (canopy and rim) at the state's basket pose, the tanker's hose
/// exit and the receiver's probe, from a chase camera or from the receiver pilot's eye, with a
/// line of text: frame, model revision, coupling and model state, latency (now - the source
/// stamp of the host sample the state was computed from). With --snapshot it renders off screen
/// (a pbuffer: an X display such as Xvfb, Mesa's llvmpipe will do), writes one PNG after
/// --snapshot-after seconds of drawable states, and beside it FILE.json with what the picture
/// shows (frame, the local origin, the view and projection matrices, the hose radius), so that a
/// test can project the recorder's points into it. Exit codes: 0 ok (also after SIGINT/SIGTERM),
/// 1 no drawable state in time or no graphics context, 2 bad input.
///
/// Drawing choices (not physics): the scene is drawn in W translated to the hose root of the
/// newest state, so that float vertices keep millimetres; the canopy is a cone from a coupling
/// ring of 0.1 m to the rim of drogue.radius_m, 1.5 R deep; the hose exit is a 1.5 m tube of
/// 0.25 m radius along the tanker's body x; the probe is a 2.5 m tube of 0.05 m radius ending at
/// receiver.probe_tip_m; the pilot's eye sits at --eye in the receiver's body frame.

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <mutex>
#include <numbers>
#include <string>
#include <vector>

#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Light>
#include <osg/LightModel>
#include <osg/LightSource>
#include <osg/Material>
#include <osg/MatrixTransform>
#include <osgDB/WriteFile>
#include <osgText/Text>
#include <osgViewer/Viewer>

#include "aar/idl/aar.h"
#include "aar/idl/aarPubSubTypes.h"
#include "core/app/cli.hpp"
#include "core/app/program.hpp"
#include "node/app/stop_signal.hpp"
#include "node/dds/convert.hpp"
#include "node/dds/participant.hpp"
#include "node/rt/periodic_schedule.hpp"
#include "tools/ig/aar_hose_ig.h"
#include "tools/ig/ig_convert.hpp"

namespace {
namespace fdds = eprosima::fastdds::dds;

constexpr int kHosePoints = 97;  // rebuilt points along the hose (3 per description interval)
constexpr int kTubeSides = 16;   // facets around the tube
constexpr double kCanopyDepthPerRadius = 1.5;  // canopy depth / rim radius (drawing) [-]
constexpr double kCouplingRingRadius_m = 0.1;  // canopy's front ring (drawing) [m]
constexpr double kRimTubeRadius_m = 0.035;     // rim cross-section (drawing) [m]
constexpr double kExitLength_m = 1.5;          // hose-exit tube (drawing) [m]
constexpr double kExitRadius_m = 0.25;         // [m]
constexpr double kProbeLength_m = 2.5;         // probe tube (drawing) [m]
constexpr double kProbeRadius_m = 0.05;        // [m]
constexpr double kNear_m = 0.3;                // near clipping plane [m]
constexpr double kFar_m = 3000.0;              // far clipping plane [m]

/// Colours: the hose is the only saturated orange of the picture (tests find it by its hue).
const osg::Vec4 kSky(0.55f, 0.70f, 0.90f, 1.0f);
const osg::Vec4 kHoseColour(1.0f, 0.55f, 0.10f, 1.0f);
const osg::Vec4 kCanopyColour(0.85f, 0.85f, 0.85f, 1.0f);
const osg::Vec4 kRimColour(0.60f, 0.05f, 0.05f, 1.0f);
const osg::Vec4 kMetalColour(0.45f, 0.45f, 0.48f, 1.0f);

using Vec = osg::Vec3d;

Vec ToVec(const aar::Vec3& v) { return Vec(v.x(), v.y(), v.z()); }

osg::Quat ToOsg(const aar::Quat& q) { return osg::Quat(q.x(), q.y(), q.z(), q.w()); }

/// The newest samples, written by the DDS listener threads, read by the drawing thread; every
/// member behind `mutex`.
struct Latest {
  std::mutex mutex;
  /// the newest HoseModel, as the header takes it
  std::unique_ptr<aar_ig::HoseDescription> model = std::make_unique<aar_ig::HoseDescription>();
  bool have_model = false;
  aar::node::HoseStateRecord state;       // the newest HoseState
  aar_ig::HoseCoefficients coefficients;  // its coefficients, as the header takes them
  bool have_state = false;
  std::int64_t first_drawable_ns = -1;  // CLOCK_MONOTONIC of the first state matching the model
  aar::node::AircraftSample tanker;     // the newest tanker AircraftState
  bool have_tanker = false;
  aar::node::AircraftSample receiver;  // the newest state of a tracked receiver
  bool have_receiver = false;
};

/// Takes the samples of the three readers into Latest. Fast DDS may call it from several
/// receive threads at once (one per transport): the whole call holds Latest's mutex.
class Listener : public fdds::DataReaderListener {
 public:
  Listener(Latest& latest, std::uint32_t hose_id, std::uint32_t tanker_id,
           std::vector<int> receiver_ids)
      : latest_(latest),
        hose_id_(hose_id),
        tanker_id_(tanker_id),
        receiver_ids_(std::move(receiver_ids)),
        model_(std::make_unique<aar::HoseModel>()) {}

  void Attach(fdds::DataReader* model, fdds::DataReader* state, fdds::DataReader* aircraft) {
    model_reader_ = model;
    state_reader_ = state;
    aircraft_reader_ = aircraft;
  }

  void on_data_available(fdds::DataReader* reader) override {
    const std::lock_guard<std::mutex> lock(latest_.mutex);
    fdds::SampleInfo info;
    if (reader == model_reader_) {
      while (reader->take_next_sample(model_.get(), &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data || model_->hose_id() != hose_id_) continue;
        aar::tools::ToIgDescription(*model_, *latest_.model);
        latest_.have_model = true;
      }
    } else if (reader == state_reader_) {
      while (reader->take_next_sample(&state_, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data || state_.hose_id() != hose_id_) continue;
        latest_.state = aar::node::FromHoseState(state_);
        aar::tools::ToIgCoefficients(state_, latest_.coefficients);
        latest_.have_state = true;
        if (latest_.first_drawable_ns < 0 && latest_.have_model &&
            latest_.model->revision == state_.model_revision()) {
          latest_.first_drawable_ns = aar::node::MonotonicNowNs();
        }
      }
    } else if (reader == aircraft_reader_) {
      while (reader->take_next_sample(&aircraft_, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        const aar::node::AircraftSample s = aar::node::FromAircraftState(aircraft_, 0, 0);
        if (s.id == tanker_id_) {
          latest_.tanker = s;
          latest_.have_tanker = true;
        }
        for (int id : receiver_ids_) {
          if (s.id == static_cast<std::uint32_t>(id)) {
            latest_.receiver = s;
            latest_.have_receiver = true;
          }
        }
      }
    }
  }

 private:
  Latest& latest_;
  std::uint32_t hose_id_;
  std::uint32_t tanker_id_;
  std::vector<int> receiver_ids_;
  std::unique_ptr<aar::HoseModel> model_;
  aar::HoseState state_;
  aar::AircraftState aircraft_;
  fdds::DataReader* model_reader_ = nullptr;
  fdds::DataReader* state_reader_ = nullptr;
  fdds::DataReader* aircraft_reader_ = nullptr;
};

/// A lit, single-coloured surface.
void Paint(osg::Node* node, const osg::Vec4& colour) {
  osg::ref_ptr<osg::Material> m = new osg::Material;
  m->setDiffuse(osg::Material::FRONT_AND_BACK, colour);
  m->setAmbient(osg::Material::FRONT_AND_BACK, colour * 0.35f);
  m->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0.0f, 0.0f, 0.0f, 1.0f));
  m->setColorMode(osg::Material::OFF);
  node->getOrCreateStateSet()->setAttributeAndModes(m.get());
}

/// A tube of `radius` [m] along `points` (local coordinates [m]): rings perpendicular to the
/// curve, carried along it by parallel transport (no twist), with outward normals.
class Tube {
 public:
  explicit Tube(int rings) : rings_(rings) {
    geometry_ = new osg::Geometry;
    geometry_->setDataVariance(osg::Object::DYNAMIC);
    geometry_->setUseDisplayList(false);
    geometry_->setUseVertexBufferObjects(true);
    vertices_ = new osg::Vec3Array(static_cast<unsigned>(rings * (kTubeSides + 1)));
    normals_ = new osg::Vec3Array(static_cast<unsigned>(rings * (kTubeSides + 1)));
    geometry_->setVertexArray(vertices_.get());
    geometry_->setNormalArray(normals_.get(), osg::Array::BIND_PER_VERTEX);
    for (int i = 0; i + 1 < rings; ++i) {
      osg::ref_ptr<osg::DrawElementsUInt> strip = new osg::DrawElementsUInt(GL_TRIANGLE_STRIP);
      // ring i + 1 first: counter-clockwise seen from outside, so the outside is the front face
      for (int k = 0; k <= kTubeSides; ++k) {
        strip->push_back(static_cast<unsigned>((i + 1) * (kTubeSides + 1) + k));
        strip->push_back(static_cast<unsigned>(i * (kTubeSides + 1) + k));
      }
      geometry_->addPrimitiveSet(strip.get());
    }
  }

  [[nodiscard]] osg::Geometry* geometry() const { return geometry_.get(); }

  void Update(const std::vector<Vec>& points, double radius) {
    const int n = static_cast<int>(points.size());
    Vec normal;
    for (int i = 0; i < n && i < rings_; ++i) {
      const Vec ahead = points[static_cast<std::size_t>(std::min(i + 1, n - 1))];
      const Vec behind = points[static_cast<std::size_t>(std::max(i - 1, 0))];
      Vec t = ahead - behind;
      t.normalize();
      if (i == 0) {
        normal = std::abs(t.z()) < 0.9 ? Vec(0, 0, 1) : Vec(1, 0, 0);
      }
      normal = normal - t * (normal * t);  // transported: the part perpendicular to t
      normal.normalize();
      const Vec binormal = t ^ normal;
      for (int k = 0; k <= kTubeSides; ++k) {
        const double a = 2.0 * std::numbers::pi * k / kTubeSides;
        const Vec radial = normal * std::cos(a) + binormal * std::sin(a);
        const auto v = static_cast<unsigned>(i * (kTubeSides + 1) + k);
        (*vertices_)[v] = osg::Vec3(points[static_cast<std::size_t>(i)] + radial * radius);
        (*normals_)[v] = osg::Vec3(radial);
      }
    }
    vertices_->dirty();
    normals_->dirty();
    geometry_->dirtyBound();
  }

 private:
  int rings_;
  osg::ref_ptr<osg::Geometry> geometry_;
  osg::ref_ptr<osg::Vec3Array> vertices_;
  osg::ref_ptr<osg::Vec3Array> normals_;
};

/// A fixed tube along body x from x0 to x1 [m] with radius r0 at x0 and r1 at x1 (a cone, a
/// cylinder), in its own frame.
osg::ref_ptr<osg::Geode> AxialSurface(double x0, double x1, double r0, double r1,
                                      const osg::Vec4& colour) {
  Tube tube(2);
  std::vector<Vec> axis = {Vec(x0, 0, 0), Vec(x1, 0, 0)};
  tube.Update(axis, 1.0);
  // scale each ring to its radius (the tube was built with radius 1 about the axis)
  auto* v = static_cast<osg::Vec3Array*>(tube.geometry()->getVertexArray());
  for (unsigned i = 0; i < v->size(); ++i) {
    const bool front = i < static_cast<unsigned>(kTubeSides + 1);
    const double r = front ? r0 : r1;
    (*v)[i] = osg::Vec3(static_cast<float>(front ? x0 : x1), static_cast<float>((*v)[i].y() * r),
                        static_cast<float>((*v)[i].z() * r));
  }
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(tube.geometry());
  Paint(geode.get(), colour);
  return geode;
}

/// The basket in D: canopy cone aft of the coupling and the rim (a torus) at its base.
osg::ref_ptr<osg::Group> Basket(double rim_radius) {
  osg::ref_ptr<osg::Group> g = new osg::Group;
  const double depth = kCanopyDepthPerRadius * rim_radius;
  g->addChild(AxialSurface(0.0, -depth, kCouplingRingRadius_m, rim_radius, kCanopyColour));
  Tube rim(kTubeSides * 3 + 1);
  std::vector<Vec> ring;
  for (int i = 0; i <= kTubeSides * 3; ++i) {
    const double a = 2.0 * std::numbers::pi * i / (kTubeSides * 3);
    ring.emplace_back(-depth, rim_radius * std::cos(a), rim_radius * std::sin(a));
  }
  rim.Update(ring, kRimTubeRadius_m);
  osg::ref_ptr<osg::Geode> rim_geode = new osg::Geode;
  rim_geode->addDrawable(rim.geometry());
  Paint(rim_geode.get(), kRimColour);
  g->addChild(rim_geode.get());
  return g;
}

/// What one drawn frame shows (for the snapshot's JSON).
struct FrameInfo {
  std::uint64_t frame = 0;
  double sim_time_s = 0.0;
  Vec origin_W;
  osg::Matrixd view;
  osg::Matrixd projection;
};

/// Reads the frame buffer after the draw when asked to.
class Capture : public osg::Camera::DrawCallback {
 public:
  Capture(int width, int height) : width_(width), height_(height) {}
  void operator()(osg::RenderInfo&) const override {
    if (!requested_.load()) return;
    image_ = new osg::Image;
    image_->readPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE);
    requested_.store(false);
    done_.store(true);
  }
  void Request() { requested_.store(true); }
  [[nodiscard]] bool done() const { return done_.load(); }
  [[nodiscard]] osg::Image* image() const { return image_.get(); }

 private:
  int width_;
  int height_;
  mutable std::atomic<bool> requested_{false};
  mutable std::atomic<bool> done_{false};
  mutable osg::ref_ptr<osg::Image> image_;
};

void WriteInfo(const std::string& path, const FrameInfo& f, int width, int height,
               double hose_radius, double fovy_deg) {
  std::ofstream out(path);
  if (!out) throw aar::InputError(path + ": cannot create this file");
  out.precision(17);
  out << "{\n  \"frame\": " << f.frame << ",\n  \"sim_time_s\": " << f.sim_time_s
      << ",\n  \"origin_W_m\": [" << f.origin_W.x() << ", " << f.origin_W.y() << ", "
      << f.origin_W.z() << "],\n  \"width_px\": " << width << ",\n  \"height_px\": " << height
      << ",\n  \"fovy_deg\": " << fovy_deg << ",\n  \"hose_radius_m\": " << hose_radius;
  // OSG's row-vector convention: clip = (p_local, 1) * view * projection
  for (const auto& [name, m] : {std::pair<const char*, const osg::Matrixd*>{"view", &f.view},
                                {"projection", &f.projection}}) {
    out << ",\n  \"" << name << "\": [";
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) out << (*m)(r, c) << (r == 3 && c == 3 ? "" : ", ");
    }
    out << "]";
  }
  out << "\n}\n";
}

const char* CouplingName(aar::CouplingState c) {
  switch (c) {
    case aar::CouplingState::kFree:
      return "free";
    case aar::CouplingState::kContact:
      return "contact";
    case aar::CouplingState::kCoupled:
      return "coupled";
  }
  return "free";
}

struct Options {
  std::string camera = "chase";
  std::string snapshot;
  double snapshot_after_s = 1.0;
  double timeout_s = 60.0;
  double duration_s = 0.0;
  int width = 1280;
  int height = 720;
  std::vector<double> eye_R_m = {4.4, 0.0, -1.1};
};

/// What the IG draws: the hose, the basket, the exit, the probe and the text line.
struct Scene {
  osg::ref_ptr<osg::Group> root = new osg::Group;
  Tube hose{kHosePoints};
  osg::ref_ptr<osg::MatrixTransform> basket = new osg::MatrixTransform;
  osg::ref_ptr<osg::MatrixTransform> hose_exit = new osg::MatrixTransform;
  osg::ref_ptr<osg::MatrixTransform> probe = new osg::MatrixTransform;
  osg::ref_ptr<osgText::Text> text = new osgText::Text;
};

/// Lights, hose, basket of rim radius `drogue_radius_m` [m], exit, probe and a text overlay of
/// a `width` x `height` [px] view.
std::unique_ptr<Scene> BuildScene(double drogue_radius_m, int width, int height) {
  auto scene = std::make_unique<Scene>();
  osg::Group* root = scene->root.get();
  osg::ref_ptr<osg::LightModel> light_model = new osg::LightModel;
  light_model->setTwoSided(true);  // the canopy is seen from inside and outside
  light_model->setAmbientIntensity(osg::Vec4(0.45f, 0.45f, 0.45f, 1.0f));
  root->getOrCreateStateSet()->setAttributeAndModes(light_model.get());
  // the sun: above the tanker, a little aft and to the right (a direction in W: up is -z)
  osg::ref_ptr<osg::Light> light = new osg::Light(0);
  light->setPosition(osg::Vec4(-0.4f, 0.3f, -1.0f, 0.0f));
  light->setDiffuse(osg::Vec4(0.8f, 0.8f, 0.8f, 1.0f));
  light->setAmbient(osg::Vec4(0.0f, 0.0f, 0.0f, 1.0f));
  osg::ref_ptr<osg::LightSource> sun = new osg::LightSource;
  sun->setLight(light.get());
  root->addChild(sun.get());
  root->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::ON);
  root->getOrCreateStateSet()->setMode(GL_LIGHT0, osg::StateAttribute::ON);
  osg::ref_ptr<osg::Geode> hose_geode = new osg::Geode;
  hose_geode->addDrawable(scene->hose.geometry());
  Paint(hose_geode.get(), kHoseColour);
  root->addChild(hose_geode.get());
  scene->basket->addChild(Basket(drogue_radius_m).get());
  root->addChild(scene->basket.get());
  scene->hose_exit->addChild(
      AxialSurface(0.0, kExitLength_m, kExitRadius_m, kExitRadius_m, kMetalColour));
  root->addChild(scene->hose_exit.get());
  scene->probe->addChild(
      AxialSurface(-kProbeLength_m, 0.0, kProbeRadius_m, kProbeRadius_m, kMetalColour));
  scene->probe->setNodeMask(0);
  root->addChild(scene->probe.get());

  // text overlay
  osg::ref_ptr<osg::Camera> hud = new osg::Camera;
  hud->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  hud->setProjectionMatrixAsOrtho2D(0, width, 0, height);
  hud->setViewMatrix(osg::Matrix::identity());
  hud->setClearMask(GL_DEPTH_BUFFER_BIT);
  hud->setRenderOrder(osg::Camera::POST_RENDER);
  hud->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  osgText::Text* text = scene->text.get();
  text->setCharacterSize(18.0f);
  text->setPosition(osg::Vec3(10.0f, static_cast<float>(height) - 28.0f, 0.0f));
  text->setColor(osg::Vec4(1.0f, 1.0f, 1.0f, 1.0f));
  text->setDataVariance(osg::Object::DYNAMIC);
  text->setText("waiting for aar/HoseModel and aar/HoseState");
  osg::ref_ptr<osg::Geode> text_geode = new osg::Geode;
  text_geode->addDrawable(text);
  hud->addChild(text_geode.get());
  root->addChild(hud.get());
  return scene;
}

/// The OpenGL context of the view: a window, or an off-screen pbuffer (falling back to an
/// undecorated window) when `offscreen`; null when there is none.
osg::ref_ptr<osg::GraphicsContext> OpenContext(const Options& o, bool offscreen,
                                               std::string& display) {
  osg::ref_ptr<osg::GraphicsContext::Traits> traits = new osg::GraphicsContext::Traits;
  traits->readDISPLAY();
  traits->setUndefinedScreenDetailsToDefaultScreen();
  traits->x = 0;
  traits->y = 0;
  traits->width = o.width;
  traits->height = o.height;
  traits->red = traits->green = traits->blue = 8;
  traits->depth = 24;
  traits->doubleBuffer = !offscreen;
  traits->pbuffer = offscreen;
  traits->windowDecoration = !offscreen;
  traits->windowName = "aar_ig";
  display = traits->displayName();
  osg::ref_ptr<osg::GraphicsContext> gc = osg::GraphicsContext::createGraphicsContext(traits.get());
  if (!gc && offscreen) {  // no pbuffer: an undecorated window of the same size
    traits->pbuffer = false;
    traits->windowDecoration = false;
    gc = osg::GraphicsContext::createGraphicsContext(traits.get());
  }
  return gc;
}

/// What one frame of the IG has to draw, copied from the listener under its lock.
struct Drawable {
  aar::node::HoseStateRecord state;
  aar_ig::HoseCoefficients c;
  aar::node::AircraftSample tanker;
  aar::node::AircraftSample receiver;
  bool have_tanker = false;
  bool have_receiver = false;
  bool matching = false;  // a HoseModel and a HoseState of its revision
  std::int64_t first_drawable_ns = -1;
};

/// Copies the listener's latest samples (and the model, when a state matches it) into `d`.
void TakeLatest(Latest& latest, aar_ig::HoseDescription& model, Drawable& d) {
  const std::lock_guard<std::mutex> lock(latest.mutex);
  d.matching = false;
  if (latest.have_model && latest.have_state) {
    model = *latest.model;
    d.state = latest.state;
    d.c = latest.coefficients;
    d.matching = model.revision == d.c.model_revision;
  }
  d.first_drawable_ns = latest.first_drawable_ns;
  d.tanker = latest.tanker;
  d.have_tanker = latest.have_tanker;
  d.receiver = latest.receiver;
  d.have_receiver = latest.have_receiver;
}

/// Moves the scene's models and the camera to frame `d` with the rebuilt hose `points` (in W
/// moved to `origin`); returns what the frame shows.
FrameInfo PlaceScene(const aar::Config& config, const Options& o, const Drawable& d,
                     const Vec& origin, const std::vector<Vec>& points, double hose_radius,
                     Scene& scene, osg::Camera& camera) {
  const aar::SimOutputs& out = d.state.outputs;
  const bool pilot = o.camera == "pilot";
  scene.hose.Update(points, hose_radius);
  scene.basket->setMatrix(osg::Matrixd::rotate(ToOsg(out.q_WD)) *
                          osg::Matrixd::translate(ToVec(out.p_WD) - origin));
  // the hose exit along the tanker's body x (frame A's heading before the first tanker state)
  const aar::Quat q_WT = d.have_tanker ? d.tanker.q_WB : out.q_WA;
  scene.hose_exit->setMatrix(osg::Matrixd::rotate(ToOsg(q_WT)));
  if (d.have_receiver) {
    const aar::Vec3 tip_R(config.receiver.probe_tip_m[0], config.receiver.probe_tip_m[1],
                          config.receiver.probe_tip_m[2]);
    scene.probe->setMatrix(
        osg::Matrixd::rotate(ToOsg(d.receiver.q_WB)) *
        osg::Matrixd::translate(ToVec(d.receiver.p_WB + d.receiver.q_WB * tip_R) - origin));
    scene.probe->setNodeMask(~0u);
  }
  // cameras: chase behind, right of and above the basket in A, looking at the hose a quarter
  // of its length ahead of the basket;
  // the pilot's eye in the receiver (or, with no receiver, 6 m behind the basket)
  const aar::Mat3 R_WA = out.q_WA.toRotationMatrix();
  const Vec up_W(0.0, 0.0, -1.0);
  Vec eye;
  Vec centre;
  Vec up = up_W;
  if (pilot && d.have_receiver) {
    const aar::Vec3 eye_R(o.eye_R_m[0], o.eye_R_m[1], o.eye_R_m[2]);
    eye = ToVec(d.receiver.p_WB + d.receiver.q_WB * eye_R) - origin;
    centre = eye + ToVec(d.receiver.q_WB * aar::Vec3::UnitX());
    up = ToVec(d.receiver.q_WB * aar::Vec3(0.0, 0.0, -1.0));
  } else if (pilot) {
    eye = ToVec(out.p_WD + R_WA * aar::Vec3(-6.0, 0.0, -1.0)) - origin;
    centre = ToVec(out.p_WD) - origin;
  } else {
    eye = ToVec(out.p_WD + R_WA * aar::Vec3(-14.0, 9.0, -4.0)) - origin;
    centre = points[static_cast<std::size_t>(kHosePoints * 3 / 4)];
  }
  camera.setViewMatrixAsLookAt(eye, centre, up);
  FrameInfo shown;
  shown.frame = d.state.frame;
  shown.sim_time_s = out.sim_time_s;
  shown.origin_W = origin;
  shown.view = camera.getViewMatrix();
  shown.projection = camera.getProjectionMatrix();
  const double latency_ms =
      1e-6 * static_cast<double>(aar::node::WallClockNowNs() - d.state.tanker.source_time_ns);
  char line[256];
  std::snprintf(line, sizeof line,
                "frame %llu   t %.2f s   HoseModel rev %u   coupling %s   %s   latency %.1f ms"
                "   %s camera",
                static_cast<unsigned long long>(d.state.frame), out.sim_time_s,
                static_cast<unsigned>(d.c.model_revision), CouplingName(out.coupling),
                aar::node::NodeStatusName(d.state.status), latency_ms,
                pilot ? "pilot's-eye" : "chase");
  scene.text->setText(line);
  return shown;
}

int Run(const aar::Config& config, const Options& o, const std::atomic<bool>& stop) {
  Latest latest;
  Listener listener(latest, static_cast<std::uint32_t>(config.node.hose_id),
                    static_cast<std::uint32_t>(config.node.tanker_id), config.node.receiver_ids);
  aar::node::Participant participant(config.node.qos_profile, config.node.domain_id);
  auto reader = [&](const char* topic, fdds::TypeSupport type, const char* profile) {
    return participant.CreateReader(participant.GetTopic(topic, type), profile);
  };
  fdds::DataReader* model_reader =
      reader(aar::node::kTopicHoseModel, fdds::TypeSupport(new aar::HoseModelPubSubType),
             "hose_model_reader");
  fdds::DataReader* state_reader =
      reader(aar::node::kTopicHoseState, fdds::TypeSupport(new aar::HoseStatePubSubType),
             "hose_state_reader");
  fdds::DataReader* aircraft_reader =
      reader(aar::node::kTopicAircraftState, fdds::TypeSupport(new aar::AircraftStatePubSubType),
             "aircraft_state_reader");
  listener.Attach(model_reader, state_reader, aircraft_reader);
  for (fdds::DataReader* r : {model_reader, state_reader, aircraft_reader}) {
    r->set_listener(&listener);
  }

  const double hose_radius = 0.5 * config.hose.outer_diameter_m;
  const std::unique_ptr<Scene> scene = BuildScene(config.drogue.radius_m, o.width, o.height);
  const bool offscreen = !o.snapshot.empty();
  std::string display;
  const osg::ref_ptr<osg::GraphicsContext> gc = OpenContext(o, offscreen, display);
  if (!gc) {
    std::fprintf(stderr, "aar_ig: no OpenGL context on display '%s' (is an X server running?)\n",
                 display.c_str());
    return static_cast<int>(aar::kExitFailure);
  }
  osgViewer::Viewer viewer;
  viewer.setThreadingModel(osgViewer::Viewer::SingleThreaded);
  viewer.setSceneData(scene->root.get());
  viewer.setLightingMode(osg::View::NO_LIGHT);  // the scene's own sun above
  osg::Camera* camera = viewer.getCamera();
  camera->setGraphicsContext(gc.get());
  camera->setViewport(new osg::Viewport(0, 0, o.width, o.height));
  const GLenum draw_buffer = offscreen ? GL_FRONT : GL_BACK;  // single-buffered off screen
  camera->setDrawBuffer(draw_buffer);
  camera->setReadBuffer(draw_buffer);
  camera->setClearColor(kSky);
  const double fovy_deg = o.camera == "pilot" ? 50.0 : 40.0;
  camera->setProjectionMatrixAsPerspective(fovy_deg, static_cast<double>(o.width) / o.height,
                                           kNear_m, kFar_m);
  camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  osg::ref_ptr<Capture> capture = new Capture(o.width, o.height);
  camera->setFinalDrawCallback(capture.get());
  viewer.realize();
  std::fprintf(stderr, "aar_ig: %s on display '%s', waiting for aar/HoseModel and aar/HoseState\n",
               offscreen ? "rendering off screen" : "drawing", display.c_str());

  auto model = std::make_unique<aar_ig::HoseDescription>();
  std::vector<double> buffer(static_cast<std::size_t>(kHosePoints) * 3);
  auto* rebuilt = reinterpret_cast<double(*)[3]>(buffer.data());
  std::vector<Vec> points(static_cast<std::size_t>(kHosePoints));
  FrameInfo shown;
  FrameInfo requested;
  Drawable d;
  const auto start = std::chrono::steady_clock::now();
  bool drawn_any = false;
  int exit_code = static_cast<int>(aar::kExitOk);
  while (!viewer.done() && !stop.load()) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (o.duration_s > 0.0 && elapsed > o.duration_s) break;
    TakeLatest(latest, *model, d);
    if (d.matching && aar_ig::Reconstruct(*model, d.c, kHosePoints, rebuilt)) {
      const Vec origin = ToVec(d.state.outputs.p_WH);  // drawn in W moved to the hose root
      for (int i = 0; i < kHosePoints; ++i) {
        const double* p = rebuilt[static_cast<std::size_t>(i)];
        points[static_cast<std::size_t>(i)] = Vec(p[0], p[1], p[2]) - origin;
      }
      shown = PlaceScene(config, o, d, origin, points, hose_radius, *scene, *camera);
      drawn_any = true;
    }
    // a snapshot: the first frame drawn after --snapshot-after seconds of drawable states
    if (offscreen && drawn_any && !capture->done() && d.first_drawable_ns >= 0 &&
        aar::node::MonotonicNowNs() - d.first_drawable_ns >
            static_cast<std::int64_t>(o.snapshot_after_s * 1e9)) {
      capture->Request();
      requested = shown;
    }
    viewer.frame();
    if (capture->done()) {
      if (!osgDB::writeImageFile(*capture->image(), o.snapshot)) {
        throw aar::InputError(o.snapshot + ": cannot write this PNG (osgdb_png plugin missing?)");
      }
      WriteInfo(o.snapshot + ".json", requested, o.width, o.height, hose_radius, fovy_deg);
      std::fprintf(stderr, "aar_ig: frame %llu written to %s\n",
                   static_cast<unsigned long long>(requested.frame), o.snapshot.c_str());
      break;
    }
    if (offscreen && !drawn_any && elapsed > o.timeout_s) {
      std::fprintf(stderr, "aar_ig: no HoseModel with a matching HoseState within %.0f s\n",
                   o.timeout_s);
      exit_code = static_cast<int>(aar::kExitFailure);
      break;
    }
  }
  for (fdds::DataReader* r : {model_reader, state_reader, aircraft_reader}) {
    r->set_listener(nullptr);
  }
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  const std::atomic<bool>& stop = aar::node::InstallStopSignals();
  CLI::App app{"aar_ig: reference image generator (OpenSceneGraph) for aar_node", "aar_ig"};
  aar::cli::ConfigOptions config_options;
  aar::cli::AddConfigOptions(app, config_options);
  Options o;
  app.add_option("--camera", o.camera, "chase (default) or pilot (the receiver pilot's eye)")
      ->check(CLI::IsMember({"chase", "pilot"}));
  app.add_option("--eye", o.eye_R_m, "pilot's eye in the receiver's body frame [m]")
      ->expected(3)
      ->type_name("X Y Z");
  app.add_option("--snapshot", o.snapshot, "render off screen, write this PNG and exit")
      ->type_name("FILE");
  app.add_option("--snapshot-after", o.snapshot_after_s,
                 "seconds of drawable states before the snapshot")
      ->check(CLI::Range(0.0, 3600.0))
      ->type_name("S");
  app.add_option("--timeout", o.timeout_s, "snapshot: give up after this many seconds")
      ->check(CLI::Range(1.0, 3600.0))
      ->type_name("S");
  app.add_option("--duration", o.duration_s, "stop after this many seconds (0 = never)")
      ->check(CLI::NonNegativeNumber)
      ->type_name("S");
  app.add_option("--width", o.width, "picture width [px]")->check(CLI::Range(64, 8192));
  app.add_option("--height", o.height, "picture height [px]")->check(CLI::Range(64, 8192));
  app.footer(
      "Exit codes: 0 ok (also after SIGINT/SIGTERM), 1 no drawable state or no OpenGL context, "
      "2 bad input.");
  if (const int code = aar::cli::Parse(app, argc, argv); code >= 0) return code;
  return aar::RunGuarded("aar_ig", [&] {
    const aar::Config config = aar::cli::Load(config_options);
    return Run(config, o, stop);
  });
}
