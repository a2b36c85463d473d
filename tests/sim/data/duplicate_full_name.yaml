# Broken on purpose: an object named like another object's part.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: scene, wrist: wrist}
objects:
  - name: red_block
    category: block
    colour: red
    body: red_block
    parts:
      - {name: right_side, site: red_block_right_side}
  - name: red_block_right_side
    category: cube
    colour: yellow
    body: yellow_cube
