duration_s: 20
tanker:
  segments:
    - {kind: turn, duration_s: 10, bank_deg: 20, roll_rate_deg_per_s: 5, roll_acceleration_deg_per_s2: 10}
    - {kind: vertical_gust, duration_s: 5, gust_amplitude_m: 1, gust_period_s: 2}
receiver:
  id: 2
  waypoints:
    - {time_s: 0, probe_tld_m: [20, 1, 2]}
    - {time_s: 15, probe_tld_m: [5, 0, 1]}
config_overrides: ["hose.length_m=25"]
