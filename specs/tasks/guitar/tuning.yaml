# Thesis Table 3.2, guitar "tuning" (2 contacts, slightly constrained; thesis 219 variables, 209
# equations, dimension 17): index and thumb pinch the button of one tuner by its two flats.
# A template: `key` picks the tuner (1 = high E ... 6 = low E), e.g.
#   use: tasks/guitar/tuning.yaml
#   with: {key: 1}
kind: task
name: guitar.tuning
description: "Tuning: grasp a given key using the index finger and the thumb to tune the tension of its string."
parameters:
  key: 6
hand: hands/sah.yaml
object: objects/guitar.yaml
contacts:
  - {hand: index.tip, object: "key${key}.top"}
  - {hand: thumb.tip, object: "key${key}.bottom"}
quality:
  # A two-point pinch: force closure reported, not required (see scalpel/upholding.yaml).
  combination: serial
  criteria:
    - {index: force_closure, parameters: {mu: 1, cone_generators: 8}, threshold: 0, weight: 0}
    - {index: manipulability, threshold: 0, weight: 1}
stages:
  solve: {sigma: 0.1, order: depth_first}
