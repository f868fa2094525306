# (e) Moderate turbulence in straight and level flight: Dryden turbulence (MIL-HDBK-1797) acts on
# hose and basket while the tanker flies straight. The scenario switches the configuration's
# turbulence on through config_overrides; the same can be done by hand with
#   --set flow.turbulence.enabled=true --set flow.turbulence.severity=moderate
# The seed is the configuration's (flow.turbulence.seed), so runs are reproducible.
# Format: docs/scenario_format.md.
description: straight and level in moderate Dryden turbulence, 60 s
duration_s: 60.0                # several correlation times L/V (533 m / 110 m/s = 4.8 s at 3 km)
config_overrides:
  - flow.turbulence.enabled=true
  - flow.turbulence.severity=moderate
tanker:
  id: 1
  start_position_m: [0.0, 0.0, -3048.0]  # flight.altitude_m of the default config
  heading_deg: 0.0
  true_airspeed_mps: 110.0      # flight.true_airspeed_mps of the default config
  alpha_deg: 3.0                # as in straight.yaml
  segments:
    - {kind: straight, duration_s: 60.0}
