# Broken on purpose: a part whose site belongs to another object.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: scene, wrist: wrist}
objects:
  - name: yellow_cube
    category: cube
    colour: yellow
    body: yellow_cube
    parts:
      - {name: side, site: red_block_right_side}
