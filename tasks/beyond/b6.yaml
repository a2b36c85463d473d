# B6: a cube put into an open bin over a rim twice its height. Not an RC task: a motion-suite
# test of places into containers entered from above.
id: b6
scene: bin
instruction: Put the red cube in the blue bin.
randomisation:
  objects:
    red_cube: {dx: [-0.03, 0.03], dy: [-0.03, 0.03], yaw: [-0.4, 0.4]}
success: distance(red_cube, blue_bin_inside) < 0.06
time_budget_s: 240
