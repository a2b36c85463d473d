# Broken on purpose: an offscreen buffer no GPU can allocate (a copy of the cabinet scene).
scene: wide_offscreen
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
  - name: yellow_cube
    category: cube
    colour: yellow
    body: yellow_cube
  - name: red_block
    category: block
    colour: red
    description: a long red wooden block
    body: red_block
    parts:
      - {name: right_side, site: red_block_right_side, grasp: frame}
      - {name: left_side, site: red_block_left_side, grasp: frame}
