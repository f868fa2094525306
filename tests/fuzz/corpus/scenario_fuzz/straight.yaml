# Straight and level flight, 60 s, no receiver: the reference run. The hose should sit at its
# steady state (aar_sim steady) throughout; anything it does is the model's own drift.
# Format: docs/scenario_format.md.
description: straight and level, 60 s, no receiver
duration_s: 60.0                # long enough for the slowest hose modes (~0.2 Hz) to show drift
tanker:
  id: 1
  start_position_m: [0.0, 0.0, -3048.0]  # NED; 3048 m = flight.altitude_m of config/c130_gripen.yaml
  heading_deg: 0.0              # north
  true_airspeed_mps: 110.0      # flight.true_airspeed_mps of config/c130_gripen.yaml
  alpha_deg: 3.0                # ASSUMPTION: C-130 at 60 t, 110 m/s, 3048 m needs C_L = 0.66, about 7 deg
                                # above zero lift (a = 2 pi AR/(AR + 2) = 5.2/rad, AR = 10.1), less the
                                # wing's incidence and zero-lift angle (~4 deg): fuselage ~3 deg
  segments:
    - {kind: straight, duration_s: 60.0}
