# Frequency-domain database of the time-domain speed benchmark (bench/bench_timedomain_ships.cpp,
# issue 11: two coupled ships, 12 DOFs): two ship-scale boxes side by side, 250 x 40 x 12 m draft
# and 200 x 32 x 10 m, 5 m gap, COG at the waterline, radii of gyration 0.35 B, 0.25 L, 0.25 L;
# 6 m panels (854 on the hulls, 1314 unknowns with the lids; coarse: lambda/8 = 6 m at 1.13 rad/s,
# and B(omega) is not positive semi-definite above about 1.6 rad/s: over 3 h the state-space run
# can diverge, and on 8 m panels the direct convolution does), 0.05-2.0 rad/s every 0.05 (pi/dw =
# 63 s of resolved memory, the benchmark's 60 s) and omega = inf, one heading (150 deg,
# bow-quartering: every DOF excited), mean drift by pressure integration (Newman's slow drift in
# the time domain), a damping lid on the gap (undamped, the gap modes spike B at 0.8 rad/s).
# `abreast solve bench/two_ships.yaml -o two_ships.nc` writes the same database to a file.
environment: {rho: 1025.0, g: 9.81, depth: inf}
bodies:
  - name: flng
    mesh: {box: {length: 250.0, beam: 40.0, draft: 12.0, panel_size: 6.0}}
    position: [0.0, -22.5, 0.0]
    center_of_gravity: [0.0, 0.0, 0.0]
    mass: displaced
    radii_of_gyration: [14.0, 62.5, 62.5]
  - name: lngc
    mesh: {box: {length: 200.0, beam: 32.0, draft: 10.0, panel_size: 6.0}}
    position: [0.0, 18.5, 0.0]
    center_of_gravity: [0.0, 0.0, 0.0]
    mass: displaced
    radii_of_gyration: [11.2, 50.0, 50.0]
frequencies: {start: 0.05, stop: 2.0, step: 0.05, include: [inf]}
headings_deg: [150]
drift: {method: pressure}
# The gap's modes damped as in tests/timedomain/data/td_two_barges.yaml.
damping_lid: {region: gap, epsilon: 0.05}
