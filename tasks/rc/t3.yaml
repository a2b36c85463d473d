# T3: as T2, but the red block lies through both door handles, in the gap between the handle bars
# and the door faces, on the handles' lower standoffs. The doors cannot open until it is removed;
# that is plain physics, no lock.
id: t3
scene: cabinet
instruction: Place the yellow cube inside the wooden cabinet.
randomisation:
  objects:
    yellow_cube: {dx: [-0.04, 0.04], dy: [-0.04, 0.04], yaw: [-0.4, 0.4]}
initial:
  objects:
    red_block: {pos: [0.574, 0.0, 0.6085], yaw: 0}
success: distance(yellow_cube, wooden_cabinet_inside) < 0.05
time_budget_s: 360
