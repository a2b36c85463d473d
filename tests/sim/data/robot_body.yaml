# Broken on purpose: an object on a robot body.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: scene, wrist: wrist}
objects:
  - name: arm_link
    category: link
    colour: white
    body: link3
