# A test task for the offline reasoner: a colour described by negation.
id: not_red_cube
scene: cubes_crate
instruction: Put the cube that is not red on the crate.
randomisation:
  objects:
    crate: {dx: [-0.04, 0.04], dy: [-0.04, 0.04], yaw: [-0.4, 0.4]}
    red_cube: {dx: [-0.03, 0.03], dy: [-0.03, 0.03], yaw: [-0.4, 0.4]}
    yellow_cube: {dx: [-0.03, 0.03], dy: [-0.03, 0.03], yaw: [-0.4, 0.4]}
success: >-
  (inside(yellow_cube, crate) or on(yellow_cube, crate))
  and not (inside(red_cube, crate) or on(red_cube, crate))
time_budget_s: 240
