# Test fixture: the C-130 / Gripen configuration the tests build on. It is a frozen copy of the
# shipped config/c130_gripen.yaml (same keys, values and sources, see that file for each number's
# provenance), kept apart so that tuning the shipped configuration does not move the tests'
# baselines; tests of the shipped file itself read config/c130_gripen.yaml. Change it only
# deliberately, with the baselines that depend on it (the golden hashes in tests/core/sim/).
# aar default configuration: C-130H Hercules tanker with a wing-pod hose and drogue, JAS 39 Gripen C
# receiver (the case of the seed paper, "A Dynamic Real Time Model for Air-To-Air Refueling", Saab).
# SI units; every key carries its unit in its name. Every number names its source; numbers marked
# ASSUMPTION have no public source and are engineering estimates of the right order.
# Reference points: tanker and receiver body frames are front-right-down with origin at the
# aircraft reference point (tanker: wing-root quarter chord on the centre line, near the CG).

flight:
  altitude_m: 3048.0            # 10 000 ft pressure altitude; KC-130 fighter refuelling band 5 000-25 000 ft (ASSUMPTION: mid-low)
  true_airspeed_mps: 110.0      # 214 kn TAS, about 185 KEAS at 10 000 ft: KC-130 drogue speeds 185-250 KIAS (ASSUMPTION: low end)
  sideslip_deg: 0.0             # straight, coordinated flight
  angle_of_attack_deg: 3.0      # ASSUMPTION: C-130 at 60 t, 185 KEAS: C_L = W/(q S) = 0.66 on a wing with alpha_0L about -4 deg

atmosphere:
  temperature_offset_K: 0.0     # ISA day (ISO 2533)
  density_kg_per_m3: 0.0        # 0 = ISA density at the altitude

hose:
  length_m: 30.0                # seed §2.2: "assuming a hose length of 30 m"
  outer_diameter_m: 0.067       # ASSUMPTION: 2 in bore refuelling hose with wall and armour, ~2.6 in outside
  inner_diameter_m: 0.0508      # 2 in bore, the common pod hose size (ASSUMPTION for this pod)
  linear_density_kg_per_m: 4.1  # ASSUMPTION: hose ~1.9 kg/m plus JP-8 in the bore (0.00203 m^2 x 800 kg/m^3 = 1.6 kg/m) plus fittings
  axial_stiffness_N: 1.0e6      # EA; ASSUMPTION: reinforced rubber hose, strain 0.2 % at 2 kN
  bending_stiffness_N_m2: 30.0  # EI; ASSUMPTION: order of published hose-drogue studies (tens of N m^2)
  tangential_friction_coefficient: 0.0045  # c_ft, seed §2.3 ("typical values")
  normal_drag_coefficient: 1.0             # c_fn, seed §2.3 (circular cylinder, subcritical Re)
  reynolds_dependence: false
  root_condition: pinned        # tension dominates bending: the root's bending boundary layer is
                                # sqrt(EI/T) = 0.15 m, and the pinned basis of seed eq. (7) converges
                                # ~1000x faster on the tensioned hose than the clamped one (tests/core/hose/galerkin_test.cpp)
  modes:
    axial: 6                    # basis functions along the tangent
    lateral: 12                 # basis functions per transverse direction
  basis: eigenfunctions         # seed eq. (7) (eigenfunctions) or normal_modes of the tensioned hose
  integrator:                   # ARKODE Butcher tables by name (implicit part, explicit part)
    implicit_table: ARKODE_ARK324L2SA_DIRK_4_2_3   # L-stable, order 3 (Kennedy & Carpenter 2003)
    explicit_table: ARKODE_ARK324L2SA_ERK_4_2_3    # its explicit partner; ARKODE_ERK_NONE = DIRK only
  relinearisation:              # DESIGN §4.9: re-linearise about the measured flight condition (docs/validation.md §5)
    enabled: true               # on: halves the speed change's modal-vs-reference difference and removes the 8 cm linearisation error of a 15 deg bank (docs/validation.md §5)
    airspeed_change_mps: 2.0    # ASSUMPTION: drag ~ V^2, 2 m/s at 110 m/s is 3.6 % of the basket force (trail shift ~0.1 m)
    gravity_direction_change_deg: 3.0  # ASSUMPTION: 3 deg moves the steady shape 0.46 m; the linear model's second-order error on that
                                # is (0.46 m)^2 / 30 m = 0.7 cm (the A^2/L of docs/validation.md §2) before the next swap
    load_factor_change: 0.05    # ASSUMPTION: 5 % more weight sags the hose ~0.5 m deeper; above the 4 % a gust pulse (config/scenarios/gust.yaml) leaves after the filter
    density_change: 0.02        # ASSUMPTION: 2 % of density = ~200 m of altitude, a 2 % change of every aerodynamic load
    filter_time_s: 1.0          # ASSUMPTION: below the pendulum period of the hose (~10 s), above the gust pulses (~2 s) it should ignore
    min_interval_s: 1.0         # ASSUMPTION: a rebuild costs ~30 ms off the real-time thread; at most one per second
    blend_s: 0.5                # the outputs fade a swap's strain fit in over 0.5 s (0 = at once): the fit moves the hose along its tangent, up to 4 cm at the basket in a turn's roll-in, which an image generator would show as a one-frame step (docs/validation.md §5)

drogue:
  mass_kg: 29.5                 # ASSUMPTION: 65 lb, typical of pod drogues with coupling
  radius_m: 0.305               # ASSUMPTION: 24 in canopy diameter; S_ref = pi R^2 (seed §2.3)
  drag_coefficient: 0.556       # C_d, seed §2.3 (F-18 flight test and shuttlecock experiments)
  lift_curve_slope_per_rad: 0.382    # C_L,alpha, seed §2.3
  moment_curve_slope_per_rad: -0.174 # C_M,alpha about the coupling point, seed §2.3
  cg_offset_m: 0.0              # ASSUMPTION: CG at the coupling point (the heavy coupling ring). With the paper's
                                # C_Malpha a CG aft of it makes hose end and basket flutter (bending-torsion flutter,
                                # growth 0.5 1/s at 0.04 m, threshold ~0.01 m: see aar_sim modes); trailing drogues do not
  canopy_offset_m: 0.6          # ASSUMPTION: the canopy's aerodynamic reference 0.6 m aft of the coupling (about the basket
                                # depth); its relative wind includes the basket's rotation (quasi-steady pitch/yaw damping)
  inertia_kg_m2: [1.3, 1.0, 1.0]  # ASSUMPTION: [Ixx, Iyy, Izz] about the CG; ring of 30 kg at 0.2-0.3 m

tanker:
  type: C-130H
  mass_kg: 60000.0              # ASSUMPTION: mid-mission; C-130H max take-off 70 300 kg (Lockheed Martin)
  wing_span_m: 40.41            # 132 ft 7 in (Lockheed Martin C-130H data)
  mean_chord_m: 4.01            # wing area 162.1 m^2 / span 40.41 m (Lockheed Martin C-130H data)
  hose_exit_m: [-2.5, 12.4, 1.3]  # ASSUMPTION: right wing pod (KC-130 pods outboard of the outer engines), exit behind the trailing edge, below the wing
  propellers:                   # four Hamilton Standard 54H60, 13.5 ft, driven by Allison T56-A-15 (4 910 shp)
    - {position_m: [4.0, -9.9, 0.6], diameter_m: 4.11, hub_radius_m: 0.5, rotation: clockwise, shaft_power_W: 2.5e6, propulsive_efficiency: 0.85, thrust_N: 0.0, speed_rpm: 1020.0}
    - {position_m: [4.3, -4.9, 0.6], diameter_m: 4.11, hub_radius_m: 0.5, rotation: clockwise, shaft_power_W: 2.5e6, propulsive_efficiency: 0.85, thrust_N: 0.0, speed_rpm: 1020.0}
    - {position_m: [4.3, 4.9, 0.6], diameter_m: 4.11, hub_radius_m: 0.5, rotation: clockwise, shaft_power_W: 2.5e6, propulsive_efficiency: 0.85, thrust_N: 0.0, speed_rpm: 1020.0}
    - {position_m: [4.0, 9.9, 0.6], diameter_m: 4.11, hub_radius_m: 0.5, rotation: clockwise, shaft_power_W: 2.5e6, propulsive_efficiency: 0.85, thrust_N: 0.0, speed_rpm: 1020.0}
    # diameter 4.11 m = 13.5 ft (54H60); 1 020 rpm propeller speed (T56 13 820 rpm / 13.54 gearbox);
    # hub lateral stations 4.9 m and 9.9 m (ASSUMPTION from the three-view); all four turn the
    # same way on the C-130 (clockwise seen from behind, ASSUMPTION); shaft power 2.5 MW per engine
    # (ASSUMPTION: about half of the 3.66 MW rating, a refuelling cruise setting); efficiency 0.85
    # (ASSUMPTION: typical of a turboprop in cruise).

receiver:
  type: JAS 39 Gripen C
  probe_tip_m: [5.6, -0.7, -0.9]  # ASSUMPTION: retractable probe on the left side ahead of the cockpit (Gripen C/D), tip 5.6 m ahead of the reference point
  flow_table: ../../config/receivers/gripen_c_flow.txt  # bow-wave table (docs/flow_table_format.md), built by aar_flowgen from receivers/gripen_c_geometry.yaml; "" = none

flow:
  tanker_wake:
    enabled: true
    core_model: burnham_hallock
    core_radius_m: 0.5          # ASSUMPTION: a few per cent of the span, typical of a young wake
    spanwise_loading_factor: 0.785398163397448  # b0/b = pi/4, elliptic loading
    lift_coefficient: 0.0       # 0 = lift equals weight (tanker.mass_kg x g0), level flight
    eddy_viscosity_ratio: 2.0e-4  # nu_t/Gamma0 of the core growth; Squire (1965) eddy viscosity nu_t = a Gamma, a of order 1e-4..1e-3 (ASSUMPTION: low end, young wake)
    descent: mutual_induction   # w = Gamma0/(2 pi b0) down (Gerz, Holzaepfel & Darracq 2002); 'fixed' uses descent_rate_mps
    descent_rate_mps: 0.0       # used only with descent: fixed; + down, - up
    origin_x_m: -2.0            # ASSUMPTION: C-130 wing-tip trailing edge about 2 m behind the wing-root quarter chord (three-view)
    origin_z_m: -0.5            # ASSUMPTION: tips 0.5 m above the reference point (wing dihedral, three-view)
  slipstream:
    enabled: true
  receiver_bow_wave:
    enabled: false              # needs receiver.flow_table; off: gripen_c_flow.txt carries a singular node at the radome tip (x 6, y 0, z 0 m in R, up to 2e21 m/s)
  turbulence:
    enabled: false              # off by default (DESIGN §4.5)
    severity: light
    seed: 1

reference:                      # the nonlinear reference model (aar_sim run --model reference)
  segments: 40                  # lumped-mass segments; basket path within 2 cm of N = 80 (docs/validation.md §1)
  rtol: 1.0e-6                  # ARKODE adaptive-step tolerances
  atol: 1.0e-6
  # ASSUMPTION: rubber-hose loss factor eta = c omega ~ 0.03 at the first axial mode (26 rad/s),
  # in the 0.02-0.1 range of filled elastomers; it only damps the stiff axial modes
  internal_damping_s: 1.0e-3
node:
  rate_hz: 100.0                # frame step 10 ms
  publish_rate_hz: 100.0        # HoseState every frame
  timing: free
  realtime:
    lock_memory: false
    priority: 0                 # 0 = do not change the scheduler
    cpu: -1                     # -1 = no pinning
  domain_id: 0
  node_id: 1
  hose_id: 1
  qos_profile: ""               # "" = the shipped loopback-only profile
  input_timeout_s: 0.5          # stale after 0.5 s without a sample: hold
  freeze_after_s: 2.0           # stale for 2 s: freeze the hose
  # CMD_SET_HOSE_EXTENSION reels the hose in steps, each a new linearisation at the new length.
  reel_speed_mps: 1.0           # ASSUMPTION: a drum-type hose reel trails 1 m/s
  reel_step_m: 0.1              # ASSUMPTION: the basket moves ~0.1 m per step (10 steps/s at 1 m/s)
  tanker_id: 1                  # AircraftState.aircraft_id of the tanker (the host's choice)
  receiver_ids: [2]             # receivers tracked, at most 8; any other id is rejected
