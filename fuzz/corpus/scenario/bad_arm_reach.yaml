simulation: {duration: 0.1, time_step: 0.01}
bodies: []
loading_arms:
  arms: [{name: aft}, {name: fwd, manifold: {body: ground, point: [40, 0, 0]}}]
  base: {body: ground, point: [0, 0, 0]}
  manifold: {body: ground, point: [10, 0, 0]}
  riser_height: 6.0
  inboard_length: 15.0
  outboard_length: 12.0
  riser_mass: 1.0
  inboard_mass: 1.0
  outboard_mass: 1.0
  envelope: {slew_deg: {alarm: [-20, 20]}}
