# Broken on purpose: an open value beyond the hinge range.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: scene, wrist: wrist}
objects:
  - name: wooden_cabinet
    category: cabinet
    colour: brown
    body: wooden_cabinet
    articulations:
      - {name: right_door, joint: wooden_cabinet_right_hinge, closed: 0, open: 2.0}
