# The default example (a scalpel pinch) with `interference: refuse`: every grasp the solver
# finds overlaps (the fingertip pads lie on their phalanges' capsules, so the phalanges behind
# a pad flat on the handle pass into it), so the solve stage must end at a limit that counts
# the refusals, never at "infeasible" and never at an overlapping "feasible".
kind: task
use: ../../examples/default.yaml
name: cli.refuse_scalpel
stages:
  solve: {interference: refuse}
