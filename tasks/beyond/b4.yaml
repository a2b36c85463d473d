# B4: one cube stacked on the other, on open ground. Not an RC task: a motion-suite test of
# stacking.
id: b4
scene: cubes_crate
instruction: Stack the yellow cube on the red cube.
randomisation:
  objects:
    red_cube: {dx: [-0.03, 0.03], dy: [-0.03, 0.03], yaw: [-0.4, 0.4]}
    yellow_cube: {dx: [-0.03, 0.03], dy: [-0.03, 0.03], yaw: [-0.4, 0.4]}
success: on(yellow_cube, red_cube)
time_budget_s: 240
