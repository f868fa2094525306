# The tip strikes the rim ring head on, 0.40 m off the basket axis (the rim radius
# docking.basket.rim_radius_m = 0.406 m), at 1.5 m/s, pushes it 13 cm, and backs off: contact, a
# deflected basket, no capture, one missed approach. Format: docs/scenario_format.md.
# The default steady basket (aar_sim run prints steady_trail_m/drop; tests/core/sim's docking
# runs print the axis): coupling point at (trail, lateral, drop) = (28.2692, 0.6721, 10.1241) m,
# basket axis (-0.9998, -0.0182, -0.0117) in (trail, lateral, drop); "s behind" below is the
# distance behind the coupling point along that axis. The bow wave is off (the configured default).
description: rim hit - the tip strikes the rim 0.40 m off centre at 1.5 m/s, no capture
duration_s: 7.5
tanker:
  id: 1
  start_position_m: [0.0, 0.0, -3048.0]  # flight.altitude_m of the default config
  heading_deg: 0.0
  true_airspeed_mps: 110.0      # flight.true_airspeed_mps of the default config
  alpha_deg: 3.0                # as in straight.yaml
  segments:
    - {kind: straight, duration_s: 7.5}
receiver:
  id: 2
  waypoints:
    - {time_s: 0.0, probe_tld_m: [30.2688, 1.1085, 10.1475]}
    - {time_s: 0.5, probe_tld_m: [30.2688, 1.1085, 10.1475]}
    - {time_s: 1.4667, probe_tld_m: [28.8191, 1.0821, 10.1305]} # 1.5 m/s to 0.55 m behind: the rim plane is 0.62 m
    - {time_s: 2.0, probe_tld_m: [28.8191, 1.0821, 10.1305]}
    - {time_s: 6.9, probe_tld_m: [31.2686, 1.1267, 10.1592]}    # backing off at 0.5 m/s, out of the approach radius
