# The reference job's hydrodynamic database, coarse panels (make demo, tests; issue 14).
# FLNG and LNG carrier side by side, the carrier to port of the FLNG, a 4.5 m gap.
# Every number and its source: docs/offloading.md ("Panels", "Linearity"). Production mesh: bem.yaml.
# Built by `abreast simulate examples/offloading/offloading.yaml` when bem_coarse.nc is missing
# or its inputs_digest differs (145 s of CPU, 8 min wall on the loaded 2-core VM; committed, so the tests need no BEM).
# What makes its A(w) the one its own B(w) implies (Kramers-Kronig; the time domain's
# A_inf - (1/w) int K sin wt dt, with the 400 s memory of offloading.yaml): the gap's resonances
# near 0.75 rad/s resolved by a 0.00625 rad/s step, a first frequency of 0.025 rad/s, and the
# lids at full strength at every frequency (onset 0). Measured: docs/offloading.md "Linearity".
environment: {rho: 1025.0, g: 9.81, depth: 150.0}      # assumed site: 150 m of water
bodies:
  - name: flng                   # barge-like FLNG: 430 x 66 m, depth 36 m, draft 15 m, CB 0.95 (assumed)
    mesh: {ship: {length: 430.0, beam: 66.0, depth: 36.0, draft: 15.0, block_coefficient: 0.95,
                  bilge_radius: 3.0, parallel_midbody: 0.8, stations: 30, girth: 10}}
    position: [0.0, 0.0, 0.0]            # origin on the waterline at midship, centreline
    loading: {file: stability.yaml, ship: flng}   # mass, COG (KG 20.786 m) and inertia of the loading condition at t = 0
  - name: lngc                   # 175,000 m3 LNG carrier: 295 x 46.4 m, depth 26.2 m, draft 11.5 m, CB 0.76
    mesh: {ship: {length: 295.0, beam: 46.4, depth: 26.2, draft: 11.5, block_coefficient: 0.76,
                  bilge_radius: 2.5, stations: 24, girth: 10}}
    position: [0.0, 60.7, 0.0]           # 33 + 4.5 + 23.2 m to port: a 4.5 m gap between the sides
    loading: {file: stability.yaml, ship: lngc}   # mass, COG (KG 13.001 m) and inertia of the loading condition at t = 0
frequencies: [   # rad/s: 0.025-0.5 every 0.025, 0.5-1.0 every 0.00625 (the gap's resonances), 1.0-1.2 every 0.025, and inf
  0.025, 0.05, 0.075, 0.1, 0.125, 0.15, 0.175, 0.2, 0.225, 0.25,
  0.275, 0.3, 0.325, 0.35, 0.375, 0.4, 0.425, 0.45, 0.475,
  0.5, 0.50625, 0.5125, 0.51875, 0.525, 0.53125, 0.5375, 0.54375, 0.55, 0.55625,
  0.5625, 0.56875, 0.575, 0.58125, 0.5875, 0.59375, 0.6, 0.60625, 0.6125, 0.61875,
  0.625, 0.63125, 0.6375, 0.64375, 0.65, 0.65625, 0.6625, 0.66875, 0.675, 0.68125,
  0.6875, 0.69375, 0.7, 0.70625, 0.7125, 0.71875, 0.725, 0.73125, 0.7375, 0.74375,
  0.75, 0.75625, 0.7625, 0.76875, 0.775, 0.78125, 0.7875, 0.79375, 0.8, 0.80625,
  0.8125, 0.81875, 0.825, 0.83125, 0.8375, 0.84375, 0.85, 0.85625, 0.8625, 0.86875,
  0.875, 0.88125, 0.8875, 0.89375, 0.9, 0.90625, 0.9125, 0.91875, 0.925, 0.93125,
  0.9375, 0.94375, 0.95, 0.95625, 0.9625, 0.96875, 0.975, 0.98125, 0.9875, 0.99375,
  1.0,
  1.025, 1.05, 1.075, 1.1, 1.125, 1.15, 1.175, 1.2,
  inf]
headings_deg: [0, 30, 60, 90, 120, 150, 165, 180]
damping_lid: {region: gap, epsilon: 0.02}   # the gap's free surface, damped (piston-mode peaks)
irregular_frequency_lid: auto               # waterplane lids: the FLNG's first irregular omega is near 0.9 rad/s
irregular_frequency_lid_onset: 0            # the lids at full strength at every frequency (no ramp from 0.9 w1)
