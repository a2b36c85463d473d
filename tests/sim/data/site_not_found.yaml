# Broken on purpose: a part whose site is not in the MJCF.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: scene, wrist: wrist}
objects:
  - name: wooden_cabinet
    category: cabinet
    colour: brown
    body: wooden_cabinet
    parts:
      - {name: right_handle, site: cab_handle, grasp: frame}
