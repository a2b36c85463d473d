# Broken on purpose: an articulation on a free joint.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: scene, wrist: wrist}
objects:
  - name: yellow_cube
    category: cube
    colour: yellow
    body: yellow_cube
    articulations:
      - {name: slide, joint: yellow_cube_free, closed: 0, open: 1}
