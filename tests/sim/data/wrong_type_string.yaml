# Broken on purpose: the scene camera is a list, not a name.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: [scene, wrist], wrist: wrist}
objects:
  - name: yellow_cube
    category: cube
    colour: yellow
    body: yellow_cube
