# (a) A small root excitation: the tanker's vertical gust response, modelled as a prescribed
# (1 - cos) heave pulse of the tanker's reference point (the hose exit moves with it), then
# straight flight to watch the hose and basket settle. Small enough for the linearised hose
# model to stay valid (0.3 m against a 9.15 m steady drop), so modal and reference models should
# agree closely. Format: docs/scenario_format.md.
description: tanker heave pulse of 0.3 m over 2 s (small root excitation)
duration_s: 30.0
tanker:
  id: 1
  start_position_m: [0.0, 0.0, -3048.0]  # flight.altitude_m of the default config
  heading_deg: 0.0
  true_airspeed_mps: 110.0      # flight.true_airspeed_mps of the default config
  alpha_deg: 3.0                # as in straight.yaml
  segments:
    - {kind: straight, duration_s: 5.0}   # steady before the pulse
    # ASSUMPTION: 2 s is the order of a transport's heave (short-period) response to a discrete
    # gust; 0.3 m peak heave gives a peak acceleration 2 pi^2 A / T^2 = 1.5 m/s^2 (0.15 g),
    # a light-to-moderate gust load
    - {kind: vertical_gust, duration_s: 25.0, gust_amplitude_m: 0.3, gust_period_s: 2.0}
