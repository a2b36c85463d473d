# B1: a round object carried into a small cabinet entered through its front, once its door is
# open. Not an RC task: a motion-suite test of carries beyond boxes.
id: b1
scene: small_cabinet
instruction: Put the green apple inside the small cabinet.
randomisation:
  objects:
    green_apple: {dx: [-0.03, 0.03], dy: [-0.03, 0.03]}
success: distance(green_apple, hinge_cabinet_inside) < 0.06
time_budget_s: 300
