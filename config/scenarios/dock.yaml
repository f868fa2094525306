# A stabilised approach along the basket axis at 1.5 m/s (mid latch window, 1.0 to 2.6 m/s),
# contact and capture, 5 s coupled holding the capture position, and a back-out that disconnects
# at the pull-out force (docking.latch.disconnect_force_N). The modal model keeps its length while
# coupled, so the probe stops 0.3 mm past the latch plane instead of pushing in (a probe that goes on
# pushing takes the basket along; stopped a frame later, the basket's rebound breaks away) (docs/docking.md).
# The stop comes 0.2 ms after the crossing, inside the capture frame at every node.rate_hz up to
# 1000: the same sequence at 50 to 1000 Hz (stopped 3 mm past, 2 ms after it, the latch broke away at
# 200 Hz and above; docs/docking.md, "What is not built").
# Format: docs/scenario_format.md.
# The default steady basket (aar_sim run prints steady_trail_m/drop; tests/core/sim's docking
# runs print the axis): coupling point at (trail, lateral, drop) = (28.2692, 0.6721, 10.1241) m,
# basket axis (-0.9998, -0.0182, -0.0117) in (trail, lateral, drop); "s behind" below is the
# distance behind the coupling point along that axis. The bow wave is off (the configured default).
description: docking - approach at 1.5 m/s, capture, 5 s coupled, back-out disconnect
duration_s: 12.0
tanker:
  id: 1
  start_position_m: [0.0, 0.0, -3048.0]  # flight.altitude_m of the default config
  heading_deg: 0.0
  true_airspeed_mps: 110.0      # flight.true_airspeed_mps of the default config
  alpha_deg: 3.0                # as in straight.yaml
  segments:
    - {kind: straight, duration_s: 12.0}
receiver:
  id: 2
  waypoints:
    - {time_s: 0.0, probe_tld_m: [30.2688, 0.7085, 10.1475]}    # 2 m behind, on the axis
    - {time_s: 1.0, probe_tld_m: [30.2688, 0.7085, 10.1475]}
    - {time_s: 2.3335, probe_tld_m: [28.2689, 0.67205, 10.12413]} # 1.5 m/s to 0.3 mm past the latch plane: capture
    - {time_s: 7.0, probe_tld_m: [28.2689, 0.67205, 10.12413]}    # coupled, holding
    - {time_s: 8.0, probe_tld_m: [28.3542, 0.6736, 10.1251]}    # backing out at 0.1 m/s, then 0.5 m/s
    - {time_s: 11.83, probe_tld_m: [30.2688, 0.7085, 10.1475]}
