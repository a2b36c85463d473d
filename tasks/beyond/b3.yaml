# B3: a microwave door standing on the slide cabinet. Not an RC task: a motion-suite test of
# articulations beyond the RC ones.
id: b3
scene: long_horizon
instruction: Open the microwave.
success: joint(microwave) <= -1.4
time_budget_s: 240
