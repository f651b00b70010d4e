# taskgrasp stage configuration: what each stage runs with, defaults and the command line's values filled in
task: "scalpel.upholding"
spec: golden
solve:
  sigma: 0.1
  order: depth_first
  seed: 1
  max_time_s: 60
  max_boxes: 1000000
  threads: 2
  root_attempts: 16
  lp: true
  eliminate_positions: false
  interference: report
quality:  # read by no stage yet (the optimize stage, thesis ch.4, has not landed)
  combination: serial
  criteria:
    - {index: force_closure, parameters: {cone_generators: 8, mu: 1}, threshold: 0, weight: 0}
    - {index: manipulability, parameters: {}, threshold: 0, weight: 1}
hand:
  name: "sah"
  root: "palm"
  joints:
    - "ring.mcp.abduction"
    - "ring.mcp.flexion"
    - "ring.pip"
    - "ring.dip"
    - "middle.mcp.abduction"
    - "middle.mcp.flexion"
    - "middle.pip"
    - "middle.dip"
    - "index.mcp.abduction"
    - "index.mcp.flexion"
    - "index.pip"
    - "index.dip"
    - "thumb.base"
    - "thumb.mcp.abduction"
    - "thumb.mcp.flexion"
    - "thumb.pip"
    - "thumb.dip"
object:
  name: "scalpel"
arm: null
scene: null
plan: null  # the task has no plan stage
