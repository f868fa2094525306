# A breakaway: the approach and capture of dock.yaml (1.5 m/s along the basket axis), 3 s coupled
# holding the capture position, then the receiver drops back and slides sideways (0.5 m/s aft,
# 1.5 m/s to the right, a pull far off the coupling axis, beyond the 30 deg breakaway cone,
# docking.latch.breakaway_cone_deg): the latch releases as a breakaway once the pull reaches the
# disconnect force, and the probe leaves the basket. Format: docs/scenario_format.md.
# The default steady basket (aar_sim run prints steady_trail_m/drop; tests/core/sim's docking
# runs print the axis): coupling point at (trail, lateral, drop) = (28.2692, 0.6721, 10.1241) m,
# basket axis (-0.9998, -0.0182, -0.0117) in (trail, lateral, drop). The bow wave is off (the
# configured default).
description: breakaway - capture at 1.5 m/s, 3 s coupled, drop back and sideways
duration_s: 8.0
tanker:
  id: 1
  start_position_m: [0.0, 0.0, -3048.0]  # flight.altitude_m of the default config
  heading_deg: 0.0
  true_airspeed_mps: 110.0      # flight.true_airspeed_mps of the default config
  alpha_deg: 3.0                # as in straight.yaml
  segments:
    - {kind: straight, duration_s: 8.0}
receiver:
  id: 2
  waypoints:
    - {time_s: 0.0, probe_tld_m: [30.2688, 0.7085, 10.1475]}    # 2 m behind, on the axis
    - {time_s: 1.0, probe_tld_m: [30.2688, 0.7085, 10.1475]}
    - {time_s: 2.3335, probe_tld_m: [28.2689, 0.67205, 10.12413]} # 1.5 m/s to 0.3 mm past the latch plane: capture
    - {time_s: 5.3, probe_tld_m: [28.2689, 0.67205, 10.12413]}    # coupled, holding
    - {time_s: 6.8, probe_tld_m: [29.0162, 2.9220, 10.1241]}    # 0.5 m/s aft and 1.5 m/s right
