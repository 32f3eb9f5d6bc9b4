# The reference job (issue 14): an LNG carrier alongside a spread-moored FLNG, held by hawsers
# against floating fenders, in a JONSWAP sea. Every number and its source: docs/offloading.md.
#   abreast simulate examples/offloading/offloading.yaml -o RUN.nc
# Frame: x forward along both ships, y to port, z up, origin on the FLNG's waterline at midship.
# The carrier lies to port of the FLNG (its centreline at y = 60.7 m, a 4.5 m gap between the
# sides); the sea at 165 deg travels towards +y, so the FLNG is to windward.
simulation:
  duration: 600.0
  time_step: 0.05
  output_step: 0.5
  gravity: [0, 0, -9.81]
  # Static equilibrium of the moored, connected system in calm water before the waves start
  # (study/equilibrium.hpp): lines, hawsers, fenders and hydrostatics balanced, then at rest.
  equilibrium: {method: dynamic_relaxation, tolerance: 1.0e-5, hold_time: 20.0, max_time: 3000.0, damping_time: 10.0}
hydrodynamics:
  # Built from the case on the first run and reused while its inputs are unchanged (the coarse
  # panels; the production mesh is bem.yaml: --set hydrodynamics.case=bem.yaml
  # --set hydrodynamics.database=bem.nc).
  case: bem_coarse.yaml
  database: bem_coarse.nc
  radiation: convolution
  # The gap's resonances (near 0.75 rad/s, damped by the lid's epsilon 0.02) ring for minutes:
  # K(t) cut at 200 s or 251 s leaves the time domain's A(w), B(w) 5 % or 2.5 % off the
  # database's at the RAO; at 400 s within 1.5 % (docs/offloading.md "Linearity").
  memory: 400.0
bodies:
  - name: flng                      # mass, inertia, COG: the loading condition (as the database's), following the transfer
    hydrodynamic_body: flng
    loading: {file: stability.yaml, ship: flng, time_h: 0.0}
    hull_box: {min: [-215.0, -33.0, -24.0], max: [215.0, 33.0, 12.0]}   # body axes about the COG
    viscous_damping:                # roll: 5 % of critical (assumed; docs/offloading.md)
      linear: [[0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],
               [0, 0, 0, 1.012e10, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0]]
  - name: lngc
    hydrodynamic_body: lngc
    loading: {file: stability.yaml, ship: lngc, time_h: 0.0}
    hull_box: {min: [-147.5, -23.2, -16.0], max: [147.5, 23.2, 10.2]}
    viscous_damping:
      linear: [[0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],
               [0, 0, 0, 9.867e8, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0]]
# Four marine loading arms 5 m apart along x (arm1 aft ... arm4 forward), docs/loading_arms.md:
# a riser slewing on the FLNG's port deck (deck 21 m above the waterline, 3 m in from the side:
# y = 30 m), inboard and outboard arms on horizontal hinges, the coupler on a swivel at the
# carrier's manifold (deck 14.7 m above the waterline plus a 1 m flange, 3 m in from the
# carrier's side: y = 40.5 m). Points are in each body's axes about its COG (FLNG COG 5.786 m,
# carrier COG 1.5 m above the waterline; carrier centreline y = 60.7 m). Masses, lengths and
# the counterweight are assumptions of the order of a 16" arm (vendor figures are not public).
loading_arms:
  count: 4
  spacing: [5.0, 0.0, 0.0]
  base: {body: flng, point: [-7.5, 30.0, 15.21]}
  manifold: {body: lngc, point: [-7.5, -20.2, 14.2]}
  riser_height: 6.0
  inboard_length: 15.0
  outboard_length: 15.0
  riser_mass: 8000.0
  inboard_mass: 6000.0
  outboard_mass: 5000.0                     # coupler included
  counterweight: {mass: 12000.0, distance: 4.0}
  envelope:                                 # assumed (no public vendor figures)
    slew_deg: {alarm: [-20, 20], disconnect: [-30, 30]}
    inboard_deg: {alarm: [0, 80], disconnect: [-10, 90]}
    outboard_deg: {alarm: [20, 150], disconnect: [10, 165]}
forces:
  # Hawsers (tension only; wire with a synthetic tail, MBL 1.37 MN assumed): elongation (m) -> N.
  # pretension sets each one's rest length at the initial geometry; mbl: the rated-load check
  # (WLL 0.55 MBL, OCIMF MEG4 steel wire) and the fatigue (six-strand wire T-N curve).
  - {type: hawser, name: breast_fwd, body1: flng, point1: [135.0, 30.0, 21.0], body2: lngc, point2: [125.0, 39.5, 14.7],
     curve: [[0.0, 0.0], [0.2, 1.0e5], [0.4, 2.5e5], [0.6, 4.5e5], [0.8, 7.0e5], [1.0, 1.0e6]], pretension: 1.0e5,
     mbl: 1.37e6, fatigue: {tn_curve: wire_six_strand}}
  - {type: hawser, name: spring_fwd, body1: flng, point1: [40.0, 30.0, 21.0], body2: lngc, point2: [90.0, 39.5, 14.7],
     curve: [[0.0, 0.0], [0.6, 1.0e5], [1.2, 2.5e5], [1.8, 4.5e5], [2.4, 7.0e5], [3.0, 1.0e6]], pretension: 1.0e5,
     mbl: 1.37e6, fatigue: {tn_curve: wire_six_strand}}
  - {type: hawser, name: spring_aft, body1: flng, point1: [-40.0, 30.0, 21.0], body2: lngc, point2: [-90.0, 39.5, 14.7],
     curve: [[0.0, 0.0], [0.6, 1.0e5], [1.2, 2.5e5], [1.8, 4.5e5], [2.4, 7.0e5], [3.0, 1.0e6]], pretension: 1.0e5,
     mbl: 1.37e6, fatigue: {tn_curve: wire_six_strand}}
  - {type: hawser, name: breast_aft, body1: flng, point1: [-135.0, 30.0, 21.0], body2: lngc, point2: [-125.0, 39.5, 14.7],
     curve: [[0.0, 0.0], [0.2, 1.0e5], [0.4, 2.5e5], [0.6, 4.5e5], [0.8, 7.0e5], [1.0, 1.0e6]], pretension: 1.0e5,
     mbl: 1.37e6, fatigue: {tn_curve: wire_six_strand}}
  # Floating pneumatic fenders 4.5 m x 9.0 m (compression only): the plane is the fender's
  # outer face on the FLNG side (y = 33 + 4.5 m, normal +y), the point on the carrier's side at
  # the waterline. Deflection (m) -> reaction (N), rated 6 MN at 60 % (assumed shape).
  - {type: fender, name: fender1, body1: flng, point1: [-90.0, 37.5, 0.0], body2: lngc, point2: [-90.0, 37.5, 0.0],
     normal: [0, 1, 0], curve: &fender [[0.0, 0.0], [0.45, 5.4e5], [0.9, 1.26e6], [1.35, 2.1e6], [1.8, 3.0e6], [2.25, 4.2e6], [2.7, 6.0e6]],
     preload: 4.0e4}
  - {type: fender, name: fender2, body1: flng, point1: [-30.0, 37.5, 0.0], body2: lngc, point2: [-30.0, 37.5, 0.0],
     normal: [0, 1, 0], curve: *fender, preload: 4.0e4}
  - {type: fender, name: fender3, body1: flng, point1: [30.0, 37.5, 0.0], body2: lngc, point2: [30.0, 37.5, 0.0],
     normal: [0, 1, 0], curve: *fender, preload: 4.0e4}
  - {type: fender, name: fender4, body1: flng, point1: [90.0, 37.5, 0.0], body2: lngc, point2: [90.0, 37.5, 0.0],
     normal: [0, 1, 0], curve: *fender, preload: 4.0e4}
# Spread mooring of the FLNG: 8 chains in 4 corner groups of 2, 5 deg either side of the
# diagonals. Studless R4 chain, 120 mm nominal: volume-equivalent diameter 1.8 d, 0.0199 d^2 kg/m,
# EA 0.854e8 d^2 kN, MBL 0.0274 d^2 (44 - 0.08 d) kN (d in mm; DNV-OS-E302, DNV-OS-E301).
line_types:
  - {name: chain, diameter: 0.216, mass_per_length: 286.6, EA: 1.23e9, EI: 0.0,
     Cd: 2.4, Ca: 1.0, Cd_axial: 1.15, Ca_axial: 0.5, mbl: 1.357e7}
seabed: {stiffness: 1.0e6, damping: 0.0, friction: 0.0}
line_settle: {time_step: 0.05, max_time: 600.0, speed_tolerance: 1.0e-6}
lines:   # pretension 1.5 MN (11 % MBL): each anchor placed on its bearing at the catenary's span
  - {name: L1, segments: [{type: chain, length: 600.0, elements: 20}], pretension: 1.5e6,
     fairlead: {body: flng, point: [165.0, 33.0, -10.0]}, anchor: [778.0, 547.0, -150.0]}      # bearing 40
  - {name: L2, segments: [{type: chain, length: 600.0, elements: 20}], pretension: 1.5e6,
     fairlead: {body: flng, point: [165.0, 33.0, -10.0]}, anchor: [679.0, 646.0, -150.0]}      # bearing 50
  - {name: L3, segments: [{type: chain, length: 600.0, elements: 20}], pretension: 1.5e6,
     fairlead: {body: flng, point: [-165.0, 33.0, -10.0]}, anchor: [-679.0, 646.0, -150.0]}    # bearing 130
  - {name: L4, segments: [{type: chain, length: 600.0, elements: 20}], pretension: 1.5e6,
     fairlead: {body: flng, point: [-165.0, 33.0, -10.0]}, anchor: [-778.0, 547.0, -150.0]}    # bearing 140
  - {name: L5, segments: [{type: chain, length: 600.0, elements: 20}], pretension: 1.5e6,
     fairlead: {body: flng, point: [-165.0, -33.0, -10.0]}, anchor: [-778.0, -547.0, -150.0]}  # bearing 220
  - {name: L6, segments: [{type: chain, length: 600.0, elements: 20}], pretension: 1.5e6,
     fairlead: {body: flng, point: [-165.0, -33.0, -10.0]}, anchor: [-679.0, -646.0, -150.0]}  # bearing 230
  - {name: L7, segments: [{type: chain, length: 600.0, elements: 20}], pretension: 1.5e6,
     fairlead: {body: flng, point: [165.0, -33.0, -10.0]}, anchor: [679.0, -646.0, -150.0]}    # bearing 310
  - {name: L8, segments: [{type: chain, length: 600.0, elements: 20}], pretension: 1.5e6,
     fairlead: {body: flng, point: [165.0, -33.0, -10.0]}, anchor: [778.0, -547.0, -150.0]}    # bearing 320
# Sea state (assumed operating limit of side-by-side offloading): JONSWAP Hs 2.5 m, Tp 10 s.
waves:
  type: irregular
  spectrum: {type: jonswap, hs: 2.5, tp: 10.0, gamma: 3.3}
  components: 200
  seed: 1
  heading_deg: 165
  band: [0.25, 1.2]                 # inside the coarse database (bem_coarse.yaml); the production bem.yaml reaches 1.6
  ramp: 30.0
output_points: [[0.0, 35.25]]        # wave gauge in the middle of the gap at midship
relative_motion:
  bodies: [flng, lngc]               # lngc relative to flng: the Yaw column is the relative yaw
  gaps:                              # hull side to hull side across the gap (4.5 m at rest)
    - {name: aft, point1: [-90.0, 33.0, 0.0], point2: [-90.0, 37.5, 0.0], direction: [0, 1, 0]}
    - {name: midship, point1: [0.0, 33.0, 0.0], point2: [0.0, 37.5, 0.0], direction: [0, 1, 0]}
    - {name: forward, point1: [90.0, 33.0, 0.0], point2: [90.0, 37.5, 0.0], direction: [0, 1, 0]}
