# Four marine loading arms 5 m apart (arm1 aft … arm4 forward) on a fixed deck (the ground)
# whose tips connect to a fixed manifold 12 m off, 2 m below the risers' feet: the
# `loading_arms` section (docs/loading_arms.md) makes per arm the bodies armK_riser,
# armK_inboard, armK_outboard and the joints armK_slew, armK_inboard, armK_outboard (hinges)
# and armK_swivel (spherical at the manifold), placed by closed-form inverse kinematics.
# Geometry and masses are assumptions of the order of a 16" arm (vendor figures are not
# public). RUN.nc gets arm_angles (time, arm, arm_angle) and the time beyond the envelope;
# joint_force/joint_torque per joint hold the hand statics of docs/loading_arms.md.
simulation: {duration: 2.0, time_step: 0.01, output_step: 0.1, gravity: [0, 0, -9.81]}
bodies: []
loading_arms:
  count: 4
  spacing: [5.0, 0.0, 0.0]                  # m, arm k at + (k − 1) spacing on both bodies
  base: {body: ground, point: [0.0, 0.0, 0.0]}
  manifold: {body: ground, point: [0.0, 12.0, -2.0]}
  riser_height: 6.0
  inboard_length: 15.0
  outboard_length: 15.0
  riser_mass: 5000.0
  inboard_mass: 4000.0
  outboard_mass: 3500.0                     # coupler included
  counterweight: {mass: 8000.0, distance: 4.0}
  envelope:
    slew_deg: {alarm: [-20, 20], disconnect: [-30, 30]}
    inboard_deg: {alarm: [0, 80], disconnect: [-10, 90]}
    outboard_deg: {alarm: [20, 150], disconnect: [10, 165]}
