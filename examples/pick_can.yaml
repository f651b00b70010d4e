# The whole pipeline on one task: solve a fingertip grasp of the can on the table (thumb
# against index and middle finger), then plan the TX90's approach to it. The plan block gives
# no goal, so `taskgrasp run` solves first and plans to the grasp it solved, carried 50 mm back
# along the palm's -x. The solve stage keeps only a grasp the arm can reach in the scene
# (`reach: refuse`, the default for such a task): most grasps of the can come from a side the
# arm cannot take or retreat through the table, and are refused (grasp.json's stats.refused;
# its `reach` gives the goal's arm angles). Self-contained: it names the specs relative to it.
kind: task
name: pick_can
description: "Pick the can off the table between the thumb and the index and middle fingertips, and plan the arm's approach to it."
units: {length: mm, angle: deg}
hand: ../specs/hands/sah.yaml
object: ../specs/objects/can.yaml
contacts:
  - {hand: thumb.tip, object: side.q1}
  - {hand: index.tip, object: side.q3}
  - {hand: middle.tip, object: side.q3}
arm: ../specs/arms/tx90.yaml
scene: ../specs/scenes/can_on_table.yaml
stages:
  solve: {max_time: 30}
  plan:
    strategy: linear
    max_time: 10
