# T6: which cube belongs on the crate is a visual question: the crate's colour changes with the seed
# (the catalogue's colour is only the default). A cube lies on the crate when it sits in it (the
# crate's inside point) or on its rim.
id: t6
scene: cubes_crate
instruction: Place the cube with the same colour as the crate on the crate.
randomisation:
  colours:
    crate: [red, yellow]
  objects:
    crate: {dx: [-0.04, 0.04], dy: [-0.04, 0.04], yaw: [-0.4, 0.4]}
    red_cube: {dx: [-0.03, 0.03], dy: [-0.03, 0.03], yaw: [-0.4, 0.4]}
    yellow_cube: {dx: [-0.03, 0.03], dy: [-0.03, 0.03], yaw: [-0.4, 0.4]}
success: >-
  (same_colour(red_cube, crate) and (inside(red_cube, crate) or on(red_cube, crate))
   and not (inside(yellow_cube, crate) or on(yellow_cube, crate)))
  or (same_colour(yellow_cube, crate) and (inside(yellow_cube, crate) or on(yellow_cube, crate))
   and not (inside(red_cube, crate) or on(red_cube, crate)))
time_budget_s: 240
