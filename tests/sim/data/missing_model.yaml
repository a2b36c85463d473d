# Broken on purpose: the model file does not exist.
scene: broken
model: no_such_scene.xml
cameras: {scene: scene, wrist: wrist}
objects:
  - name: yellow_cube
    category: cube
    colour: yellow
    body: yellow_cube
