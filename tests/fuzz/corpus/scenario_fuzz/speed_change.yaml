# (c) A speed change from 105 to 115 m/s: the tanker accelerates at constant rate; the drag on
# hose and basket grows with V^2 (+20 %), so the basket rises and moves aft to a new steady state.
# The default configuration flies 110 m/s; this scenario sets the configuration's airspeed to the
# start speed so that the run begins in the steady state. Format: docs/scenario_format.md.
description: speed change 105 -> 115 m/s at 0.5 m/s^2
duration_s: 60.0
config_overrides:
  - flight.true_airspeed_mps=105   # the hose's steady state at the scenario's start speed
tanker:
  id: 1
  start_position_m: [0.0, 0.0, -3048.0]  # flight.altitude_m of the default config
  heading_deg: 0.0
  true_airspeed_mps: 105.0
  alpha_deg: 3.0                # as in straight.yaml (held constant: the scenario has one alpha)
  segments:
    - {kind: straight, duration_s: 10.0}
    # 10 m/s in 20 s = 0.5 m/s^2 (0.05 g of excess thrust, ASSUMPTION: a moderate power increase
    # of a C-130 whose full-power thrust-to-weight is about 0.3)
    - {kind: speed_change, duration_s: 20.0, target_airspeed_mps: 115.0}
    - {kind: straight, duration_s: 30.0}  # the new steady state
