# T8: the slide door is locked until a weight lies on the green weight sensor; the weight is
# hidden in the hinge cabinet, and the microwave is a distractor.
id: t8
scene: long_horizon
instruction: Open the slide cabinet.
mechanisms:
  - lock: slide_cabinet
    unlocked_while: on(weight, green_sensor_pad)
success: joint(slide_cabinet) >= 0.35
time_budget_s: 600
