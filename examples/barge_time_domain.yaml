# The hydrodynamic database for examples/floating_barge.yaml (the time domain): the barge of
# examples/single_barge.yaml on 0.05 m panels over a wide band (0.2-14 rad/s) plus omega = inf,
# so that the retardation kernels see all of B(omega) that matters and A_inf is at hand.
#   abreast solve examples/barge_time_domain.yaml -o examples/barge_time_domain.nc   (about 2 s)
environment: {rho: 1000.0, g: 9.81, depth: inf}
bodies:
  - name: barge
    mesh: {box: {length: 2.47, beam: 0.6, draft: 0.1, panel_size: 0.05}}
    position: [0.0, 0.0, 0.0]
    center_of_gravity: [0.0, 0.0, 0.0]
    mass: displaced
    radii_of_gyration: [0.2, 0.7, 0.7]
frequencies: {start: 0.2, stop: 14.0, step: 0.2, include: [inf]}
headings_deg: [0, 45, 90]
