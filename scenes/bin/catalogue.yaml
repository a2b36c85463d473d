# The bin scene: every object an agent may name.
# Names: objects in snake_case; parts are exposed as <object>_<part>.
scene: bin
model: scene.xml
cameras:
  scene: scene      # fixed third-person camera the perceiver sees
  wrist: wrist      # camera on the hand
objects:
  - name: red_cube
    category: cube
    colour: red
    body: red_cube
  - name: blue_bin
    category: bin
    colour: blue
    description: an open bin on the counter with walls twice a cube's height
    body: blue_bin
    parts:
      - {name: inside, site: blue_bin_inside, enter: -z}
  - name: counter
    category: counter
    colour: white
    description: a kitchen counter with a low rail along its front edge
    body: counter
