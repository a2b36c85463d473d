# Broken on purpose: an articulation value that is not a number.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: scene, wrist: wrist}
objects:
  - name: wooden_cabinet
    category: cabinet
    colour: brown
    body: wooden_cabinet
    articulations:
      - {name: right_door, joint: wooden_cabinet_right_hinge, closed: shut, open: 1.5}
