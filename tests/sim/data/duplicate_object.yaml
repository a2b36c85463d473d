# Broken on purpose: two objects share a name.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: scene, wrist: wrist}
objects:
  - name: yellow_cube
    category: cube
    colour: yellow
    body: yellow_cube
  - name: yellow_cube
    category: block
    colour: red
    body: red_block
