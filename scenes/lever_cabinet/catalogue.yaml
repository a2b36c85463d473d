# The lever cabinet scene: every object an agent may name.
# Names: objects in snake_case; parts are exposed as <object>_<part>; articulations as
# <object>_<articulation>, and the object's own name stands for its first articulation.
scene: lever_cabinet
model: scene.xml
cameras:
  scene: scene      # fixed third-person camera the perceiver sees
  wrist: wrist      # camera on the hand
objects:
  - name: wooden_cabinet
    category: cabinet
    colour: brown
    description: a wooden cabinet with two hinged doors that open towards the robot
    body: wooden_cabinet
    parts:
      - {name: right_handle, site: wooden_cabinet_right_handle, grasp: frame}
      - {name: left_handle, site: wooden_cabinet_left_handle, grasp: frame}
      - {name: inside, site: wooden_cabinet_inside, enter: x}
    articulations:
      - {name: right_door, joint: wooden_cabinet_right_hinge, closed: 0.0, open: 1.5}
      - {name: left_door, joint: wooden_cabinet_left_hinge, closed: 0.0, open: -1.5}
  - name: red_lever
    category: lever
    colour: red
    description: a red lever on the front of the cabinet's base; it is pulled towards the robot
    body: red_lever
    parts:
      - {name: handle, site: red_lever_handle, grasp: frame}
    articulations:
      - {name: lever, joint: red_lever_hinge, closed: 0.0, open: 1.2}
  - name: blue_cube
    category: cube
    colour: blue
    body: blue_cube
