# The base of null_removes_inherited.yaml: a task with a description, quality, a solve block and
# a plan block with a goal.
kind: task
name: accepted.base
description: touch the block
units: {length: mm, angle: deg}
hand: ../../bad_input/support/hand.yaml
object: ../../bad_input/support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top, region: {s: [0, 0.5]}}
quality:
  criteria:
    - {index: force_closure, parameters: {mu: 1}, threshold: 0.2}
stages:
  solve: {max_time: 5, sigma: 0.5, order: breadth_first}
  plan: {goal: {retreat: 30}, max_time: 3}
