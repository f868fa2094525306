# The receiver approach of the seed paper's Fig. 12: the Gripen's probe moves from a pre-contact
# position behind the basket, with a lateral offset, toward the basket at a closure speed, holds
# just short of it and backs off, while the tanker flies straight and level. The bow wave (the
# receiver's flow-field table) pushes the basket sideways as the nose comes close.
# Format: docs/scenario_format.md.
description: receiver approach with a 0.6 m lateral offset at 1 m/s (seed Fig. 12)
duration_s: 40.0
config_overrides:
  - flow.receiver_bow_wave.enabled=true   # the bow wave is what moves the basket in Fig. 12
tanker:
  id: 1
  start_position_m: [0.0, 0.0, -3048.0]  # flight.altitude_m of the default config
  heading_deg: 0.0
  true_airspeed_mps: 110.0      # flight.true_airspeed_mps of the default config
  alpha_deg: 3.0                # as in straight.yaml
  segments:
    - {kind: straight, duration_s: 40.0}
receiver:
  id: 2
  waypoints:
    # pre-contact: 6 m behind the basket, 0.6 m to its right, at its drop; held 5 s. The default
    # steady basket, with the tanker's mean wake (aar_sim run prints steady_trail_m/drop in its
    # summary), is at trail 28.27 m, lateral 0.67 m, drop 10.12 m from the exit
    - {time_s: 0.0, probe_tld_m: [34.27, 1.27, 10.12]}
    - {time_s: 5.0, probe_tld_m: [34.27, 1.27, 10.12]}
    # closing at 1 m/s (a typical probe-and-drogue closure speed is 0.5-1.5 m/s, ASSUMPTION) for
    # 5 s to about 1 m behind the basket
    - {time_s: 10.0, probe_tld_m: [29.27, 1.27, 10.12]}
    # holding 15 s: the basket settles in the bow wave
    - {time_s: 25.0, probe_tld_m: [29.27, 1.27, 10.12]}
    # backing off at 1 m/s to pre-contact, then holding to the end
    - {time_s: 30.0, probe_tld_m: [34.27, 1.27, 10.12]}
