# B5: the weight taken out of the hinge cabinet and left on the sensor pad, where it must still
# lie once the arm has withdrawn. Not an RC task: a motion-suite test of what a place leaves.
id: b5
scene: long_horizon
instruction: Put the weight on the green sensor pad.
success: on(weight, green_sensor_pad)
time_budget_s: 400
