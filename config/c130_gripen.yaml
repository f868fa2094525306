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
  slack_tension_fraction: 0.25  # ASSUMPTION: the modal outputs flag slack_predicted below a quarter of the steady root tension, where the transverse wave speed sqrt(T/mu) is half the linearised one (docs/validation.md §5)
  integrator:                   # ARKODE Butcher tables by name (implicit part, explicit part)
    implicit_table: ARKODE_ARK324L2SA_DIRK_4_2_3   # L-stable, order 3 (Kennedy & Carpenter 2003)
    explicit_table: ARKODE_ARK324L2SA_ERK_4_2_3    # its explicit partner; ARKODE_ERK_NONE = DIRK only
    method: held                # held: the remainder taken once per frame at its predicted midpoint and held (~9x
                                # cheaper than arkode, within 2.7 mm of it and as far from the reference on the five
                                # scenarios: docs/validation.md §4); arkode (ARKStep); stages: the same stages as arkode
                                # with precomputed operators (same results)
    remainder_points: 20        # held: Gauss points of the remainder (0 = the model's 4n+16): within 0.25 mm of 28
                                # points (0.12 mm from the model's rule) on the five scenarios, 16 reach 1.8 mm (docs/validation.md §4)
    mean_field_stations: 11     # held: Chebyshev-Lobatto stations of the wake and slipstream, interpolated along the hose
                                # (0 = at every point): within 0.5 mm of every point on the five scenarios (docs/validation.md §4)
  relinearisation:              # DESIGN §4.9: re-linearise about the measured flight condition (docs/validation.md §5)
    enabled: true               # on: halves the speed change's modal-vs-reference difference and removes the 8 cm linearisation error of a 15 deg bank (docs/validation.md §5)
    airspeed_change_mps: 2.0    # ASSUMPTION: drag ~ V^2, 2 m/s at 110 m/s is 3.6 % of the basket force (trail shift ~0.1 m)
    gravity_direction_change_deg: 3.0  # ASSUMPTION: 3 deg moves the steady shape 0.46 m; the linear model's second-order error on that
                                # is (0.46 m)^2 / 30 m = 0.7 cm (the A^2/L of docs/validation.md §2) before the next swap
    load_factor_change: 0.05    # ASSUMPTION: 5 % more weight sags the hose ~0.5 m deeper; above the 4 % a gust pulse (config/scenarios/gust.yaml) leaves after the filter
    density_change: 0.02        # ASSUMPTION: 2 % of density = ~200 m of altitude, a 2 % change of every aerodynamic load
    filter_time_s: 1.0          # ASSUMPTION: the least time constant tau of the two-stage filter of the measured condition; above the gust pulses (~2 s) it should ignore
    filter_mode_periods: 0.4    # tau >= 0.4 periods of the lowest mode (2 s at 0.20 Hz): a 0.3 Hz oscillation passes 1/(1 + (0.6 pi)^2) = 22 %, 1 Hz 2.5 %, under the hysteresis; a turn entry is followed within ~2 s (docs/validation.md §5)
    release_fraction: 0.5       # ASSUMPTION: hysteresis: the trigger disarms below half a threshold, so a residue swinging across a threshold and back never swaps
    hold_s: 1.0                 # ASSUMPTION: the trigger stays armed 1 s before a swap: longer than the half period (0.5 s at 1 Hz) of a residue that crosses a threshold
    min_interval_s: 1.0         # ASSUMPTION: a rebuild costs ~30 ms off the real-time thread; at most one per second
    blend_s: 0.5                # the outputs fade a swap's strain fit in over 0.5 s (0 = at once): the fit moves the hose along its tangent, up to 4 cm at the basket in a turn's roll-in, which an image generator would show as a one-frame step (docs/validation.md §5)

drogue:
  mass_kg: 29.5                 # ASSUMPTION: 65 lb, typical of pod drogues with coupling
  radius_m: 0.305               # ASSUMPTION: 24 in canopy diameter; S_ref = pi R^2 (seed §2.3)
  drag_coefficient: 0.556       # C_d, seed §2.3 (F-18 flight test and shuttlecock experiments)
  lift_curve_slope_per_rad: 0.382    # C_L,alpha, seed §2.3
  moment_curve_slope_per_rad: -0.174 # C_M,alpha about the coupling point, seed §2.3; must be < 0 (a restoring moment: the basket trims)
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
  probe_tip_m: [5.6, -0.7, -0.9]  # ASSUMPTION: retractable probe on the left side ahead of the cockpit (Gripen C/D), tip 5.6 m ahead of the reference point;
                                  # the centre of the nozzle head, which sits at the basket's coupling point when latched
  probe_axis: [1.0, 0.0, 0.05]    # forward axis of the probe's last part in R, normalised for use; ASSUMPTION: 2.9 deg nose-down of the body axis,
                                  # along the flight path at the receiver's refuelling angle of attack (~3 deg)
  probe_tip_radius_m: 0.035       # ASSUMPTION: a 2.75-in (70 mm) nozzle head, the order of the NATO standard probe nozzle (STANAG 3447 / ATP-56 interface)
  probe_shaft_radius_m: 0.035     # ASSUMPTION: the probe mast's last part taken at the nozzle's radius (<= the tip radius)
  probe_shaft_length_m: 0.8       # ASSUMPTION: the last 0.8 m of the telescopic probe, the part that can touch the rim (Forsvarsmakten 2009: "a telescopic arm")
  flow_table: receivers/gripen_c_flow.txt  # bow-wave table (docs/flow_table_format.md), built by aar_flowgen from receivers/gripen_c_geometry.yaml; "" = none
  other_types: []               # receivers with another probe, by id (docs/docking.md), e.g.
                                # - {type: F/A-18C, ids: [3], probe_tip_m: [7.5, 0.9, -1.1], probe_axis: [1, 0, 0.05]}

docking:                        # probe-and-drogue docking (DESIGN §4.11, docs/docking.md)
  basket:                       # the basket's surfaces in its frame D (core/drogue/docking_geometry.hpp)
    rim_radius_m: 0.406         # ASSUMPTION: a 32-inch-class basket (rim diameter 0.81 m) on a 2.5-inch hose; the aerodynamic
                                # reference drogue.radius_m stays at the seed's coefficients' basket
    rim_tube_radius_m: 0.025    # ASSUMPTION: the rim ring with its bumper, ~2 in thick
    canopy_depth_m: 0.5         # ASSUMPTION: coupling mouth to rim plane, a 35 deg cone half-angle (about the drogue.canopy_offset_m depth)
    throat_radius_m: 0.055      # ASSUMPTION: the reception coupling's guide bore, 20 mm clearance around the nozzle head
    throat_depth_m: 0.12        # ASSUMPTION: coupling mouth to the latch rollers
    capture_radius_m: 0.015     # ASSUMPTION: the latch engages with the nozzle within 15 mm of the coupling's axis (<= bore clearance)
  contact:                      # Hunt-Crossley spring-damper with Coulomb friction (core/drogue/docking_contact.hpp)
    rim_stiffness_N_per_m: 1.0e5     # ASSUMPTION: steel ring under a rubber bumper; 1.5 cm deflection at a 2.5 m/s strike on the rim's ~3 kg effective mass
    canopy_stiffness_N_per_m: 3.0e4  # ASSUMPTION: fabric canopy on ribs, softer than the ring
    coupling_stiffness_N_per_m: 3.0e5  # ASSUMPTION: the metal coupling bore and seat
    restitution: 0.3            # ASSUMPTION: a strongly damped strike (fabric, bumper); the Hunt-Crossley damping is solved exactly from it
    restitution_speed_mps: 1.5  # impact speed the restitution is given at (mid closure window)
    friction_coefficient: 0.3   # ASSUMPTION: steel nozzle on nylon canopy and rubber bumper
  latch:                        # capture window and release (core/drogue/coupling_latch.hpp)
    min_closure_speed_mps: 1.0  # ASSUMPTION: ~2 kn, the low end of the 2-5 kn closure usually recommended for probe-drogue contacts; slower does not latch
    max_closure_speed_mps: 2.6  # ASSUMPTION: ~5 kn, the high end; faster latches with a hose whip risk
    disconnect_force_N: 1800.0  # ASSUMPTION: ~400 lbf, the order of a reception coupling's pull-out load (a break-away tester exists for it: MIL-T-26561)
    breakaway_force_N: 4500.0   # ASSUMPTION: ~1000 lbf, the probe tip's weak link ("made to break off when the loads become too large", Forsvarsmakten 2013);
                                # a pull, or a push's lateral part: the coupling's seat takes a push along the axis
    breakaway_cone_deg: 30.0    # ASSUMPTION: a pull more than 30 deg off the coupling axis levers the nozzle out: a breakaway, not a disconnect
  approach_radius_m: 1.5        # ASSUMPTION: a tip within ~2 basket diameters of the rim centre is on an approach; leaving without a capture is a missed approach
  reel:                         # constant-tension hose reel (core/hose/hose_reel.hpp)
    set_tension_N: 1100.0       # ASSUMPTION: 75 % of the free trail's root tension (1461 N, aar_sim steady): the drag holds the hose at full trail,
                                # a probe that unloads the basket starts the take-up
    response_time_s: 0.1        # ASSUMPTION: a responsive hose response system; 75 N (7 %) tension deficit at the full take-up rate
    design_stiffness_N_per_m: 500.0  # -dT/dL of the held hose: aar_sim steady --hold at 1.5 m push-in gives 510 N/m between L = 30 and 28.6 m
    max_take_up_rate_mps: 1.5   # ASSUMPTION: below the 2.5 m/s of a fast closure, which must outrun it
    max_pay_out_rate_mps: 1.5   # ASSUMPTION: the same drum speed outwards
    travel_m: 6.0               # ASSUMPTION: the reel takes up to 6 m from full trail (hose.length_m), the refuelling range and its margin
    slack_tension_N: 300.0      # ASSUMPTION: a root tension below ~a quarter of the set tension is slack (1.5 m push-in without take-up leaves 552 N)
    rearm_tension_N: 550.0      # ASSUMPTION: half the set tension: the slack is over, a new slack episode warns again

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
    enabled: false              # needs receiver.flow_table; off: the docking scenarios' waypoints are set for the basket without it (approach.yaml turns it on); the table is bounded (largest increment the stagnation value V at the radome tip)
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
  # DDS-Security (docs/reliability.md): authentication (PKI-DH), access control per topic
  # (Access-Permissions) and encryption (AES-GCM-GMAC) of Fast DDS, for every program that reads
  # this file. The folder holds what tools/make_security.sh writes (a test CA) or the same files
  # issued by the network's own CA. Every participant of the domain must then be secure.
  security:
    enabled: false              # false = plain DDS (the shipped loopback profile keeps to this machine)
    directory: ""               # identity_ca.pem, permissions_ca.pem, governance.p7s, <identity>_*
    identity: ""                # "" = the program's own: node, host (aar_player), ig (aar_ig,
                                # aar_recorder), operator (aar_control)
