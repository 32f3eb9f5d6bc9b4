# Frequency-domain database of the time-domain tests (tests/timedomain/test_floating.cpp): one
# barge of examples/single_barge.yaml (2.47 x 0.6 x 0.1 m draft, COG at the waterline, radii of
# gyration 0.2, 0.7, 0.7 m), 0.05 m panels (lambda/8 up to 12.4 rad/s: the kernels need B(omega)
# right wherever it is not negligible; on 0.1 m panels B turns negative above 12 rad/s and the
# kernels built from it miss the database's A(omega) by 2-4 %), 0.2-14 rad/s every 0.2 (pi/dw =
# 15.7 s of resolved memory) and omega = inf. Weak external springs and dampers in surge, sway and
# yaw, and roll damping, give every DOF a steady state; the time domain uses the same matrices.
environment: {rho: 1000.0, g: 9.81, depth: inf}
bodies:
  - name: barge
    mesh: {box: {length: 2.47, beam: 0.6, draft: 0.1, panel_size: 0.05}}
    position: [0.0, 0.0, 0.0]
    center_of_gravity: [0.0, 0.0, 0.0]
    mass: displaced
    radii_of_gyration: [0.2, 0.7, 0.7]
    external_stiffness: [[150, 0, 0, 0, 0, 0], [0, 150, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],
                         [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 75]]
    external_damping: [[150, 0, 0, 0, 0, 0], [0, 150, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],
                       [0, 0, 0, 10, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 70]]
frequencies: {start: 0.2, stop: 14.0, step: 0.2, include: [inf]}
headings_deg: [0, 45, 90]
