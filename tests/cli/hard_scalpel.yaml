# A hard case for the CLI tests: a four-contact scalpel grasp for which the solver neither
# finds a grasp nor proves there is none within a few boxes. With --max-boxes 2 the solve stage
# must report a limit (exit 4), never "infeasible".
kind: task
name: cli.hard_scalpel
hand: ../../specs/hands/sah.yaml
object: ../../specs/objects/scalpel.yaml
contacts:
  - {hand: index.tip, object: handle.right, region: {s: [0.8, 1]}}
  - {hand: middle.tip, object: handle.right, region: {s: [0.5, 0.7]}}
  - {hand: thumb.tip, object: handle.left, region: {s: [0.5, 1]}}
  - {hand: palm.center, object: handle.end}
stages:
  solve: {root_attempts: 1}
