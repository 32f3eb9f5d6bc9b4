# The barge of examples/barge_time_domain.yaml floating in a JONSWAP sea (model scale:
# Hs 3 cm, Tp 1.0 s), heading 45 deg, held by soft horizontal springs (a mooring stand-in),
# with some roll damping. First write the database, then simulate:
#   abreast solve examples/barge_time_domain.yaml -o examples/barge_time_domain.nc
#   abreast simulate examples/floating_barge.yaml -o floating_barge.nc
# RUN.nc holds motion (time, body, dof), the force components, wave_elevation at the gauges,
# K(t) and the A_inf used; `abreast stats` on the database gives the spectral significant
# values to compare the record's with (docs/theory_timedomain.md §8).
simulation: {duration: 300.0, time_step: 0.005, output_step: 0.02}
hydrodynamics: {database: barge_time_domain.nc, radiation: convolution}
bodies:
  - name: barge
    hydrodynamic_body: barge        # mass, inertia and position from the database
    viscous_damping:
      linear: [[0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],
               [0, 0, 0, 10, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0]]
forces:
  - {type: linear, name: soft_mooring, bodies: [barge],
     stiffness: [[150, 0, 0, 0, 0, 0], [0, 150, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],
                 [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 75]],
     damping: [[150, 0, 0, 0, 0, 0], [0, 150, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],
               [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 70]]}
waves:
  type: irregular
  spectrum: {type: jonswap, hs: 0.03, tp: 1.0, gamma: 3.3}
  components: 200
  seed: 1
  heading_deg: 45
  ramp: 10.0
output_points: [[0.0, 0.0], [0.0, 1.0]]
