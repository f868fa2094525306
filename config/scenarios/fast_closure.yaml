# A fast closure: the probe comes in along the basket axis at 2.5 m/s (inside the latch window,
# 1.0 to 2.6 m/s, but above the reel's 1.5 m/s take-up rate, docking.reel.max_take_up_rate_mps),
# latches 3 mm past the latch plane and stops there, holds 3 s and backs out to the disconnect:
# capture, slack by the closure rate in the capture's frame, one hose whip warning, disconnect.
# The modal model keeps its length while coupled (docs/docking.md): a probe that went on pushing
# would take the basket along and break away on its rebound (docs/validation.md).
# Format: docs/scenario_format.md.
# The default steady basket (aar_sim run prints steady_trail_m/drop; tests/core/sim's docking
# runs print the axis): coupling point at (trail, lateral, drop) = (28.2692, 0.6721, 10.1241) m,
# basket axis (-0.9998, -0.0182, -0.0117) in (trail, lateral, drop). The bow wave is off (the
# configured default).
description: fast closure - capture at 2.5 m/s, slack beyond the reel's rate, whip warning
duration_s: 9.0
tanker:
  id: 1
  start_position_m: [0.0, 0.0, -3048.0]  # flight.altitude_m of the default config
  heading_deg: 0.0
  true_airspeed_mps: 110.0      # flight.true_airspeed_mps of the default config
  alpha_deg: 3.0                # as in straight.yaml
  segments:
    - {kind: straight, duration_s: 9.0}
receiver:
  id: 2
  waypoints:
    - {time_s: 0.0, probe_tld_m: [30.2688, 0.7085, 10.1475]}    # 2 m behind, on the axis
    - {time_s: 1.0, probe_tld_m: [30.2688, 0.7085, 10.1475]}
    - {time_s: 1.8012, probe_tld_m: [28.2662, 0.6720, 10.1241]} # 2.5 m/s to 3 mm past the latch plane: capture
    - {time_s: 4.8, probe_tld_m: [28.2662, 0.6720, 10.1241]}    # coupled, holding
    - {time_s: 5.8, probe_tld_m: [28.3542, 0.6736, 10.1251]}    # backing out at 0.088 m/s, then 0.5 m/s
    - {time_s: 8.8, probe_tld_m: [29.8546, 0.7010, 10.1427]}
