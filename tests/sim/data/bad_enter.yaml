# Broken on purpose: a way in that is not an axis of the part's site.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: scene, wrist: wrist}
objects:
  - name: wooden_cabinet
    category: cabinet
    colour: brown
    body: wooden_cabinet
    parts:
      - {name: inside, site: wooden_cabinet_inside, enter: front}
