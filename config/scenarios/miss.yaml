# The probe passes 1 m under the basket at 1.5 m/s from 3 m behind to 3 m ahead of the coupling
# point: within the approach radius (docking.approach_radius_m = 1.5 m) of the rim centre, no
# contact, one missed approach. Format: docs/scenario_format.md.
# The default steady basket (aar_sim run prints steady_trail_m/drop; tests/core/sim's docking
# runs print the axis): coupling point at (trail, lateral, drop) = (28.2692, 0.6721, 10.1241) m,
# basket axis (-0.9998, -0.0182, -0.0117) in (trail, lateral, drop); "s behind" below is the
# distance behind the coupling point along that axis. The bow wave is off (the configured default).
description: miss - the probe passes 1 m under the basket at 1.5 m/s
duration_s: 6.0
tanker:
  id: 1
  start_position_m: [0.0, 0.0, -3048.0]  # flight.altitude_m of the default config
  heading_deg: 0.0
  true_airspeed_mps: 110.0      # flight.true_airspeed_mps of the default config
  alpha_deg: 3.0                # as in straight.yaml
  segments:
    - {kind: straight, duration_s: 6.0}
receiver:
  id: 2
  waypoints:
    - {time_s: 0.0, probe_tld_m: [31.2686, 0.7267, 11.1592]}
    - {time_s: 0.5, probe_tld_m: [31.2686, 0.7267, 11.1592]}
    - {time_s: 4.5, probe_tld_m: [25.2698, 0.6175, 11.0890]}
