# (b) A 15 deg bank turn entry: after 5 s straight the tanker rolls into a coordinated level turn
# to the right at 5 deg/s, holds 15 deg of bank, and rolls out; the hose swings outward as the
# root accelerates toward the centre of the turn (V^2/R = g tan 15 deg = 2.6 m/s^2).
# Heading rate in the turn g tan(15 deg)/V = 1.37 deg/s, radius V^2/(g tan 15 deg) = 4.6 km.
# The roll rate builds up and dies away at a finite roll acceleration, so the hose exit (12.4 m
# out on the right wing) has no velocity step.
# Format: docs/scenario_format.md.
description: 15 deg bank right turn, rolled in and out at 5 deg/s with 10 deg/s^2 ramps
duration_s: 60.0
tanker:
  id: 1
  start_position_m: [0.0, 0.0, -3048.0]  # flight.altitude_m of the default config
  heading_deg: 0.0
  true_airspeed_mps: 110.0      # flight.true_airspeed_mps of the default config
  alpha_deg: 3.0                # as in straight.yaml (the 3.5 % more lift a 15 deg bank needs is ignored)
  segments:
    - {kind: straight, duration_s: 5.0}
    # 15 deg: case (b) of the verification plan, a gentle turn of a tanker with receivers behind it
    # (ASSUMPTION: refuelling turns are shallow); roll rate 5 deg/s, a gentle transport roll-in
    # (ASSUMPTION). Roll acceleration 10 deg/s^2 (ASSUMPTION): the roll rate of a first-order roll
    # mode starts at p_ss / tau_R, and tau_R = 0.5 s gives 10 deg/s^2; MIL-F-8785C allows class III
    # (heavy transports) a roll-mode time constant up to 1.4 s (level 1), i.e. down to
    # 3.6 deg/s^2 at 5 deg/s. Each roll phase: 0.5 s ramp up, 2.5 s at 5 deg/s, 0.5 s ramp down =
    # 3.5 s; 45 s = 3.5 s in, 38 s held, 3.5 s out: 57 deg of heading in all
    - {kind: turn, duration_s: 45.0, bank_deg: 15.0, roll_rate_deg_per_s: 5.0,
       roll_acceleration_deg_per_s2: 10.0}
    - {kind: straight, duration_s: 10.0}  # wings level again: the hose settles
