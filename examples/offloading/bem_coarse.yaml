# The reference job's hydrodynamic database, coarse panels (make demo, tests; issue 14).
# FLNG and LNG carrier side by side, the carrier to port of the FLNG, a 4.5 m gap.
# Every number and its source: docs/offloading.md. Production mesh: bem.yaml.
#   abreast solve examples/offloading/bem_coarse.yaml -o examples/offloading/bem_coarse.nc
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
frequencies: {start: 0.1, stop: 1.2, step: 0.05, include: [inf]}   # coarse panels (~9 m) hold to ~1.2 rad/s (λ 43 m); 0.05 for the gap resonance near 0.7 rad/s
headings_deg: [0, 30, 60, 90, 120, 150, 165, 180]
damping_lid: {region: gap, epsilon: 0.02}   # the gap's free surface, damped (piston-mode peaks)
irregular_frequency_lid: auto               # waterplane lids: the FLNG's first irregular omega is near 0.9 rad/s
