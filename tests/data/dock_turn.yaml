# Refuelling in a turn (test fixture, tests/core/sim/relinearising_simulator_test.cpp and
# tests/node/loop/modal_host_test.cpp): config/scenarios/dock.yaml's approach and capture at
# 1.5 m/s, the receiver holding the capture point while the tanker rolls into a 15 deg bank at
# 3 s (roll rate 5 deg/s, 10 deg/s^2), then backing out at 0.5 m/s from 12 s: the pull-out
# disconnects in the turn. The flight condition calls for a re-linearisation a second or two
# into the roll-in, while the receiver is still coupled.
description: docking in a turn - capture, 15 deg roll-in while coupled, back-out disconnect
duration_s: 22.0
tanker:
  id: 1
  start_position_m: [0.0, 0.0, -3048.0]
  heading_deg: 0.0
  true_airspeed_mps: 110.0
  alpha_deg: 3.0
  segments:
    - {kind: straight, duration_s: 3.0}
    - {kind: turn, duration_s: 19.0, bank_deg: 15.0, roll_rate_deg_per_s: 5.0,
       roll_acceleration_deg_per_s2: 10.0}
receiver:
  id: 2
  waypoints:
    - {time_s: 0.0, probe_tld_m: [30.2688, 0.7085, 10.1475]}
    - {time_s: 1.0, probe_tld_m: [30.2688, 0.7085, 10.1475]}
    - {time_s: 2.3335, probe_tld_m: [28.2689, 0.67205, 10.12413]}
    - {time_s: 12.0, probe_tld_m: [28.2689, 0.67205, 10.12413]}
    - {time_s: 16.0, probe_tld_m: [30.2688, 0.7085, 10.1475]}
    - {time_s: 22.0, probe_tld_m: [30.2688, 0.7085, 10.1475]}
