# A test task: the cube starts inside the cabinet's base whatever the draw.
id: buried_cube
scene: cabinet
instruction: Place the yellow cube inside the wooden cabinet.
randomisation:
  objects:
    yellow_cube: {dx: [-0.01, 0.01]}
initial:
  objects:
    yellow_cube: {pos: [0.64, 0.0, 0.03], yaw: 0}
success: distance(yellow_cube, wooden_cabinet_inside) < 0.05
time_budget_s: 60
