# The small-cabinet scene: every object an agent may name.
# Names: objects in snake_case; parts are exposed as <object>_<part>; articulations as
# <object>_<articulation>, and the object's own name stands for its first articulation.
scene: small_cabinet
model: scene.xml
cameras:
  scene: scene      # fixed third-person camera the perceiver sees
  wrist: wrist      # camera on the hand
objects:
  - name: green_apple
    category: apple
    colour: green
    body: green_apple
  - name: hinge_cabinet
    category: cabinet
    colour: brown
    description: a small wooden cabinet on the counter with one hinged door
    body: hinge_cabinet
    parts:
      - {name: handle, site: hinge_cabinet_handle, grasp: frame}
      - {name: inside, site: hinge_cabinet_inside, enter: x}
    articulations:
      - {name: door, joint: hinge_cabinet_hinge, closed: 0.0, open: 1.5}
  - name: counter
    category: counter
    colour: white
    description: a kitchen counter with a low rail along its front edge
    body: counter
