# A test task: the cube's range reaches 3.5 cm into the cabinet's base; those draws are redrawn.
id: crowded_cube
scene: cabinet
instruction: Place the yellow cube inside the wooden cabinet.
randomisation:
  objects:
    yellow_cube: {dx: [-0.03, 0.03], dy: [-0.03, 0.03]}
initial:
  objects:
    yellow_cube: {pos: [0.585, 0.0, 0.03], yaw: 0}
success: distance(yellow_cube, wooden_cabinet_inside) < 0.05
time_budget_s: 60
