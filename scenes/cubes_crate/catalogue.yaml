# The cubes and crate scene: every object an agent may name.
# Names: objects in snake_case; parts are exposed as <object>_<part>. The crate's colour is set
# by the task (its material `crate_colour` is recoloured at run time); red is the default.
scene: cubes_crate
model: scene.xml
cameras:
  scene: scene      # fixed third-person camera the perceiver sees
  wrist: wrist      # camera on the hand
objects:
  - name: crate
    category: crate
    colour: red
    description: a small open crate with low walls and room for one cube
    body: crate
    parts:
      - {name: inside, site: crate_inside}
      - {name: top, site: crate_top}
  - name: red_cube
    category: cube
    colour: red
    body: red_cube
  - name: yellow_cube
    category: cube
    colour: yellow
    body: yellow_cube
