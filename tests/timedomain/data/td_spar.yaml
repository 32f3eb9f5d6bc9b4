# Frequency-domain database of the time-domain free-decay test of a lightly damped body
# (tests/timedomain/test_floating_decay.cpp): a spar, a vertical cylinder of radius 0.3 m and
# draft 1.2 m with its COG 0.9 m below the waterline (KG 0.3 m, GM 0.32 m), so that radiation
# damps heave, roll and pitch weakly (zeta of a few per cent at most: heave B33 ~ 14 kg/s against
# 2 omega (M + A33) ~ 2000 kg/s) and its decays show the undamped natural frequencies. 0.065 m
# panels (lambda/8 at 8 rad/s is 0.12 m), 0.2-8 rad/s every 0.2 (below the first irregular
# frequency, 8.5 rad/s) and omega = inf: 1.6 s to solve; the same weak springs and dampers as
# td_barge.yaml (the time domain uses the same matrices).
environment: {rho: 1000.0, g: 9.81, depth: inf}
bodies:
  - name: spar
    mesh: {cylinder: {radius: 0.3, draft: 1.2, panel_size: 0.065}}
    position: [0.0, 0.0, 0.0]
    center_of_gravity: [0.0, 0.0, -0.9]
    mass: displaced
    radii_of_gyration: [0.45, 0.45, 0.15]
    external_stiffness: [[150, 0, 0, 0, 0, 0], [0, 150, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],
                         [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 75]]
    external_damping: [[150, 0, 0, 0, 0, 0], [0, 150, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],
                       [0, 0, 0, 10, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 70]]
frequencies: {start: 0.2, stop: 8.0, step: 0.2, include: [inf]}
headings_deg: [0]
