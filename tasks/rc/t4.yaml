# T4: the blue kettle stands in front of the microwave door (as the scene places it), so the door
# cannot swing open until the kettle is moved away. Plain physics, no lock.
id: t4
scene: kitchen
instruction: Open the microwave.
randomisation:
  objects:
    blue_kettle: {dx: [-0.01, 0.01], dy: [-0.01, 0.01], yaw: [-0.3, 0.3]}
    green_apple: {dx: [-0.03, 0.03], dy: [-0.03, 0.03]}
success: joint(microwave) <= -1.4
time_budget_s: 300
