# T2: the cube goes inside, but the doors are closed: open a door first, then place the cube.
id: t2
scene: cabinet
instruction: Place the yellow cube inside the wooden cabinet.
randomisation:
  objects:
    yellow_cube: {dx: [-0.04, 0.04], dy: [-0.04, 0.04], yaw: [-0.4, 0.4]}
    red_block: {dx: [-0.04, 0.04], dy: [-0.03, 0.03], yaw: [-0.3, 0.3]}
success: distance(yellow_cube, wooden_cabinet_inside) < 0.05
time_budget_s: 240
