# A stabilised approach along the basket axis at 1.5 m/s (mid latch window, 1.0 to 2.6 m/s),
# contact and capture; the receiver goes on and pushes the hose 1.5 m in, slowing from 1.0 to
# 0.25 m/s, while the hose reel takes it up at its set tension (docking.reel); 3 min coupled;
# then a back-out, speeding up in steps from 0.02 to 0.5 m/s: the reel pays out back to full
# trail, and the pull-out force (docking.latch.disconnect_force_N) disconnects. The speeds change
# at the waypoints (the format's legs are straight at constant speed), each change a step of
# velocity the coupling's damper answers at once; the back-out's steps are small (at most
# 0.15 m/s) because the pull it adds to the held hose's ~1.4 kN comes near the 1.8 kN pull-out.
# Format: docs/scenario_format.md; what docking does: docs/docking.md.
# The default steady basket (aar_sim run prints steady_trail_m/drop; tests/core/sim's docking
# runs print the axis): coupling point at (trail, lateral, drop) = (28.2692, 0.6721, 10.1241) m,
# basket axis (-0.9998, -0.0182, -0.0117) in (trail, lateral, drop); the waypoints below lie on
# that axis line, "in" towards the tanker. The bow wave is off (the configured default).
description: docking - approach at 1.5 m/s, capture, push-in 1.5 m, 3 min coupled, back-out disconnect
duration_s: 197.0
tanker:
  id: 1
  start_position_m: [0.0, 0.0, -3048.0]  # flight.altitude_m of the default config
  heading_deg: 0.0
  true_airspeed_mps: 110.0      # flight.true_airspeed_mps of the default config
  alpha_deg: 3.0                # as in straight.yaml
  segments:
    - {kind: straight, duration_s: 197.0}
receiver:
  id: 2
  waypoints:
    - {time_s: 0.0, probe_tld_m: [30.2688, 0.7085, 10.1475]}      # 2 m behind, on the axis
    - {time_s: 1.0, probe_tld_m: [30.2688, 0.7085, 10.1475]}
    - {time_s: 2.3335, probe_tld_m: [28.2689, 0.67205, 10.12413]}  # 1.5 m/s to 0.3 mm past the latch plane: capture
    - {time_s: 2.8335, probe_tld_m: [27.76902, 0.66294, 10.11829]} # pushing in at 1.0 m/s
    - {time_s: 3.5002, probe_tld_m: [27.26913, 0.65383, 10.11245]} # 0.75 m/s
    - {time_s: 4.1002, probe_tld_m: [26.96920, 0.64836, 10.10894]} # 0.5 m/s
    - {time_s: 4.9002, probe_tld_m: [26.76925, 0.64472, 10.10661]} # 0.25 m/s to 1.5 m in
    - {time_s: 184.9002, probe_tld_m: [26.76925, 0.64472, 10.10661]} # 3 min coupled
    - {time_s: 185.9002, probe_tld_m: [26.78925, 0.64508, 10.10684]} # backing out at 0.02 m/s,
    - {time_s: 186.9002, probe_tld_m: [26.83924, 0.64599, 10.10742]} # 0.05 m/s,
    - {time_s: 187.9002, probe_tld_m: [26.93921, 0.64782, 10.10859]} # 0.1 m/s,
    - {time_s: 188.9002, probe_tld_m: [27.13916, 0.65146, 10.11093]} # 0.2 m/s,
    - {time_s: 189.9002, probe_tld_m: [27.48908, 0.65784, 10.11502]} # 0.35 m/s,
    - {time_s: 195.4602, probe_tld_m: [30.2688, 0.7085, 10.1475]}   # then 0.5 m/s: the reel pays out to full trail, the pull disconnects
