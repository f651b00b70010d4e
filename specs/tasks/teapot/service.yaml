# Thesis Table 3.2, teapot "service" (3 contacts, moderately constrained; thesis 288 variables,
# 278 equations, dimension 19): pouring tea, the hand holds the handle with the thumb on top and
# the index and middle fingers through the loop, against its inner side. On the handle patches
# v (region t) runs round the half tube between its outer side (the top of the upper half) and
# the inner side of the loop: on the right (-y) halves from outer (t = 0) to inner (t = 1), on
# the left (+y) halves the other way round (objects/teapot.yaml).
kind: task
name: teapot.service
description: "Service: hold the teapot by its handle, the thumb on top, the index and middle fingers embracing it."
hand: hands/sah.yaml
object: objects/teapot.yaml
contacts:
  - {hand: thumb.tip, object: handle.upper.left, region: {t: [0.6, 1]}}
  - {hand: index.tip, object: handle.upper.right, region: {t: [0.6, 1]}}
  - {hand: middle.tip, object: handle.lower.right, region: {t: [0.6, 1]}}
quality:
  combination: serial
  criteria:
    - {index: force_closure, parameters: {mu: 1, cone_generators: 8}, threshold: 0.2, weight: 0}
    - {index: manipulability, threshold: 0, weight: 1}
stages:
  solve: {sigma: 0.1, order: depth_first}
