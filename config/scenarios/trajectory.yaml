# A tanker flown from a recorded trajectory (trajectory.csv beside this file: time, position in W,
# roll/pitch/yaw) instead of analytic segments, as a host or a flight test would record it; here a
# synthetic recording of a 0.5 m, 0.25 Hz heave with +-2 deg of wing rocking, at 10 Hz. The table
# is a C2 cubic spline (docs/scenario_format.md, Trajectory files): at 10 Hz its acceleration is
# within 3/8 h^2 max|p''''| = 0.035 m/s^2 of the heave's (2.8 % of its 1.23 m/s^2 peak); the air
# data are those of the velocity through still air. No duration_s: the run is the table's 10 s.
description: recorded tanker trajectory, a 0.5 m heave at 0.25 Hz with wing rocking (synthetic)
tanker:
  id: 1
  trajectory_file: trajectory.csv
