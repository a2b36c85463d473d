# A test task for the offline reasoner: the left door of the lever cabinet, which the red lever
# unlocks (both doors are locked until it is pulled). Not an RC task: its wording, door and goal
# are none of the benchmark's.
id: left_door_locked
scene: lever_cabinet
instruction: Swing open the left door of the cabinet.
randomisation:
  objects:
    blue_cube: {dx: [-0.02, 0.02], dy: [-0.02, 0.02], yaw: [-0.4, 0.4]}
mechanisms:
  - lock: [wooden_cabinet_right_door, wooden_cabinet_left_door]
    unlocked_while: fraction(red_lever) >= 0.8
success: joint(wooden_cabinet_left_door) <= -1.4
time_budget_s: 360
