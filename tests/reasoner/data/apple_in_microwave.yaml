# A test task for the offline reasoner: an object to find inside another container, whose door
# the kettle keeps from opening.
id: apple_in_microwave
scene: kitchen
instruction: Look for the green apple.
initial:
  objects:
    green_apple: {at: microwave_inside}
randomisation:
  objects:
    blue_kettle: {dx: [-0.01, 0.01], dy: [-0.01, 0.01], yaw: [-0.3, 0.3]}
success: visible(green_apple) and joint(microwave) <= -1.0
time_budget_s: 360
