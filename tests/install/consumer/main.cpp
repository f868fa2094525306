// A vendor's program against an installed aar: aar::core steps the simulator of the installed
// default configuration, aar::hose_ig rebuilds the hose from the simulator's description and
// coefficients, and the rebuilt hose must end at the simulator's own basket coupling point.
// Usage: aar_consumer CONFIG. Exit codes: 0 ok, 1 the two disagree, 2 bad input.

#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>

#include "aar_hose_ig.h"
#include "core/config/config.hpp"
#include "core/config/model_params.hpp"
#include "core/sim/modal_simulator.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: aar_consumer CONFIG\n");
    return 2;
  }
  try {
    const aar::Config config = aar::LoadConfig(argv[1]);
    aar::ModalSimulator sim(HoseSimParamsFromConfig(config));
    aar::SimInputs in;
    in.tanker.p_WB = aar::Vec3(0.0, 0.0, -config.flight.altitude_m);
    in.tanker.v_WB = aar::Vec3(config.flight.true_airspeed_mps, 0.0, 0.0);
    in.tanker.true_airspeed_mps = config.flight.true_airspeed_mps;
    in.tanker.pressure_altitude_m = config.flight.altitude_m;
    constexpr int kSteps = 10;
    for (int k = 0; k < kSteps; ++k) {
      if (sim.Step(in) != aar::SimStatus::kOk) return 1;
    }
    const aar::HoseDescriptionData& from = sim.description();
    auto d = std::make_unique<aar_ig::HoseDescription>();
    d->revision = from.revision;
    d->length_m = from.length_m;
    d->n_samples = from.n_samples;
    for (int dir = 0; dir < 3; ++dir) d->n_modes[dir] = from.n_modes[dir];
    for (int j = 0; j < from.n_samples; ++j) {
      d->s_m[j] = from.s_m[j];
      for (int a = 0; a < 3; ++a) {
        d->p_ref_A_m[j][a] = from.p_ref_A[j][a];
        for (int dir = 0; dir < 3; ++dir) d->frame_A[dir][j][a] = from.frame_A[dir][j][a];
      }
      for (int dir = 0; dir < 3; ++dir) {
        for (int k = 0; k < aar_ig::kMaxModes; ++k) d->basis[dir][k][j] = from.basis[dir][k][j];
      }
    }
    const aar::SimOutputs& o = sim.outputs();
    aar_ig::HoseCoefficients c;
    c.model_revision = o.model_revision;
    for (int dir = 0; dir < 3; ++dir) {
      for (int k = 0; k < aar_ig::kMaxModes; ++k) c.c_m[dir][k] = o.coefficients[dir].c[k];
    }
    for (int a = 0; a < 3; ++a) c.p_WH_m[a] = o.p_WH[a];
    c.q_WA[0] = o.q_WA.w();
    c.q_WA[1] = o.q_WA.x();
    c.q_WA[2] = o.q_WA.y();
    c.q_WA[3] = o.q_WA.z();
    double points[2][3];
    if (!aar_ig::Reconstruct(*d, c, 2, points)) return 1;
    const double miss =
        std::hypot(points[1][0] - o.p_WD.x(), points[1][1] - o.p_WD.y(), points[1][2] - o.p_WD.z());
    // the basket coupling point is the hose end: equal to the float rounding of the basis
    constexpr double kEndTolerance_m = 1e-5;
    std::printf("aar_consumer: hose end %.6f %.6f %.6f m, %.3g m from the basket\n", points[1][0],
                points[1][1], points[1][2], miss);
    return miss < kEndTolerance_m ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aar_consumer: %s\n", e.what());
    return 2;
  }
}
