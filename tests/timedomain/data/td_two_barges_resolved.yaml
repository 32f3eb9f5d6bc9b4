# Frequency-domain database of the pair's "time domain = frequency domain" tests
# (tests/timedomain/test_floating.cpp, issue 11 "Done when" 1): td_two_barges.yaml (the two
# barges of examples/two_barges.yaml, 0.12 m gap, 0.05 m panels, the damping lid on the gap, the
# same weak springs and dampers) tabulated every 0.1 rad/s over 0.1-14 rad/s, every 0.05 over the
# gap modes (5.45-8 rad/s), and omega = inf. The step must resolve the kernels' memory (26.4 s by
# the decay criterion): K(t) from B tabulated every dw is resolved to pi/dw only. With 0.2 outside
# the gap modes (td_two_barges.yaml: 15.7 s) the time domain misses that database's own RAO by
# 3.2 % and 0.023 rad (barge1 sway at 6 rad/s, convolution); here (31.4 s) by 0.98 % and 0.0066 rad
# (barge2 yaw at 10 rad/s); every 0.05 everywhere (281 frequencies) the kernels' RAO is within
# 0.86 % and 0.0066 rad of the database's (predicted, not run). The damping lid's constant epsilon
# (hysteretic, not causal) is not the cause: with epsilon(omega) = 0.05 x 7/omega on that 0.05 grid,
# 0.90 % and 0.0092 rad (branch wt-causal-lid). A separate file, not a new grid for
# td_two_barges.yaml: on this grid the pair's default state-space fit (passivity margin -8.5e-4,
# within its 1e-3 tolerance) lets the energy rise by 1.1e-8 E0 in 78 steps of the free decay of
# test_floating_energy.cpp, which asserts none (td_two_barges.yaml's fit: none).
environment: {rho: 1000.0, g: 9.81, depth: inf}
bodies:
  - name: barge1
    mesh: {box: {length: 2.47, beam: 0.6, draft: 0.1, panel_size: 0.05}}
    position: [0.0, -0.36, 0.0]
    center_of_gravity: [0.0, 0.0, 0.0]
    mass: displaced
    radii_of_gyration: [0.2, 0.7, 0.7]
    external_stiffness: [[150, 0, 0, 0, 0, 0], [0, 150, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],
                         [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 75]]
    external_damping: [[150, 0, 0, 0, 0, 0], [0, 150, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],
                       [0, 0, 0, 10, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 70]]
  - name: barge2
    mesh: {box: {length: 2.47, beam: 0.6, draft: 0.1, panel_size: 0.05}}
    position: [0.0, 0.36, 0.0]
    center_of_gravity: [0.0, 0.0, 0.0]
    mass: displaced
    radii_of_gyration: [0.2, 0.7, 0.7]
    external_stiffness: [[150, 0, 0, 0, 0, 0], [0, 150, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],
                         [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 75]]
    external_damping: [[150, 0, 0, 0, 0, 0], [0, 150, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],
                       [0, 0, 0, 10, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 70]]
frequencies: {list: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6,
                     1.7, 1.8, 1.9, 2, 2.1, 2.2, 2.3, 2.4, 2.5, 2.6, 2.7, 2.8, 2.9, 3, 3.1, 3.2,
                     3.3, 3.4, 3.5, 3.6, 3.7, 3.8, 3.9, 4, 4.1, 4.2, 4.3, 4.4, 4.5, 4.6, 4.7, 4.8,
                     4.9, 5, 5.1, 5.2, 5.3, 5.4, 5.45, 5.5, 5.55, 5.6, 5.65, 5.7, 5.75, 5.8, 5.85,
                     5.9, 5.95, 6, 6.05, 6.1, 6.15, 6.2, 6.25, 6.3, 6.35, 6.4, 6.45, 6.5, 6.55,
                     6.6, 6.65, 6.7, 6.75, 6.8, 6.85, 6.9, 6.95, 7, 7.05, 7.1, 7.15, 7.2, 7.25,
                     7.3, 7.35, 7.4, 7.45, 7.5, 7.55, 7.6, 7.65, 7.7, 7.75, 7.8, 7.85, 7.9, 7.95,
                     8, 8.1, 8.2, 8.3, 8.4, 8.5, 8.6, 8.7, 8.8, 8.9, 9, 9.1, 9.2, 9.3, 9.4, 9.5,
                     9.6, 9.7, 9.8, 9.9, 10, 10.1, 10.2, 10.3, 10.4, 10.5, 10.6, 10.7, 10.8, 10.9,
                     11, 11.1, 11.2, 11.3, 11.4, 11.5, 11.6, 11.7, 11.8, 11.9, 12, 12.1, 12.2,
                     12.3, 12.4, 12.5, 12.6, 12.7, 12.8, 12.9, 13, 13.1, 13.2, 13.3, 13.4, 13.5,
                     13.6, 13.7, 13.8, 13.9, 14, inf]}
headings_deg: [0, 45, 90]
# The lid at full strength at every frequency (the former lid): with the default onset (0.9 of the
# first irregular frequency, 10.36 rad/s) the lid's strength ramps over 9.33-10.36 rad/s and the
# database's A(omega) and B(omega) are less consistent there (docs/theory_bem.md §9): the kernels'
# state-space fit misses B by 1.3 % over the band (criterion 1 %) and loses passivity (the energy
# rises by 2e-9 E0 in a step). These tests check the time domain against a consistent database.
irregular_frequency_lid_onset: 0
# The gap modes damped as in examples/two_barges_fixed_damped.yaml (a damping lid on the gap):
# without it they ring for more than the 31 s the frequency step resolves.
damping_lid: {region: gap, epsilon: 0.05}
