# The reference job's loading condition and cargo transfer (issue 14; docs/offloading.md):
#   abreast stability examples/offloading/stability.yaml [--json] [-o STAB.nc]
# Ship frames: origin on the keel at midship, x forward, z up. Hulls: the forms of bem*.yaml.
# Masses are assumptions chosen so that each ship floats near the BEM meshes' drafts at t = 0
# (FLNG 4.1132e8 kg at 14.90 m, LNG carrier 1.22308e8 kg at 11.48 m); tanks are boxes. The
# bodies of bem*.yaml and offloading.yaml take mass, COG and inertia from here (`loading:`),
# and a run of offloading.yaml gets this case's stability along the transfer in its file.
environment: {rho: 1025.0, g: 9.81}
ships:
  - name: flng
    hull: {ship: {length: 430.0, beam: 66.0, depth: 36.0, draft: 15.0, block_coefficient: 0.95,
                  bilge_radius: 3.0, parallel_midbody: 0.8}}
    lightship: {mass: 2.2e8, center_of_gravity: [0.0, 0.0, 32.0], radii_of_gyration: [23.1, 107.5, 107.5]}
    tanks:                          # LNG storage, 4 x 55,000 m3 (assumed)
      - {name: F1, box: {min: [-115, -22, 3], max: [-65, 22, 28]}, density: 470.0, fill: 0.8}
      - {name: F2, box: {min: [-55, -22, 3], max: [-5, 22, 28]}, density: 470.0, fill: 0.8}
      - {name: F3, box: {min: [5, -22, 3], max: [55, 22, 28]}, density: 470.0, fill: 0.8}
      - {name: F4, box: {min: [65, -22, 3], max: [115, 22, 28]}, density: 470.0, fill: 0.8}
    items: [{name: ballast_and_consumables, mass: 1.086e8, position: [0.0, 0.0, 4.0]}]
  - name: lngc
    hull: {ship: {length: 295.0, beam: 46.4, depth: 26.2, draft: 11.5, block_coefficient: 0.76, bilge_radius: 2.5}}
    lightship: {mass: 3.2e7, center_of_gravity: [0.0, 0.0, 17.0], radii_of_gyration: [16.2, 73.75, 73.75]}
    tanks:                          # membrane cargo tanks, 4 x 40,128 m3
      - {name: T1, box: {min: [-97, -19, 2], max: [-53, 19, 26]}, density: 470.0, fill: 0.7}
      - {name: T2, box: {min: [-47, -19, 2], max: [-3, 19, 26]}, density: 470.0, fill: 0.7}
      - {name: T3, box: {min: [3, -19, 2], max: [47, 19, 26]}, density: 470.0, fill: 0.7}
      - {name: T4, box: {min: [53, -19, 2], max: [97, 19, 26]}, density: 470.0, fill: 0.7}
    items: [{name: ballast_and_consumables, mass: 3.75e7, position: [0.0, 0.0, 13.25]}]
gz: {heel_deg: {start: 0, stop: 60, step: 2}, free_trim: true}
# 3 h of loading at 12,000 m3/h from the FLNG's tanks into the carrier's (about 36,000 m3).
transfer: {from: flng, to: lngc, rate_m3_per_h: 12000, density: 470.0, duration_h: 3.0, step_h: 0.5,
           from_tanks: [F1, F2, F3, F4], to_tanks: [T1, T2, T3, T4]}
