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
quality:  # evaluated by the quality stage at the solved grasp (quality.json)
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
  collision:
    - {link: "palm", shape: {box_mm: [40, 110, 150], position_mm: [-8, 0, 72], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}}
    - {link: "thumb.base", shape: {capsule_mm: {radius: 12, length: 130.4377}, position_mm: [48.5, 3, -43.5], rotation: [[-0.6676922441865023, -0.03424365087075477, 0.7436494062582409], [0, 0.9989414688154814, 0.04599936826488555], [-0.7444374164785058, 0.030713421427942804, -0.6669854711243697]]}}
    - {link: "ring.proximal", shape: {capsule_mm: {radius: 10, length: 67.8}, position_mm: [33.9, 0, 0], rotation: [[2.220446049250313e-16, 0, 1], [0, 1, 0], [-1, 0, 2.220446049250313e-16]]}}
    - {link: "ring.middle", shape: {capsule_mm: {radius: 10, length: 30}, position_mm: [15, 0, 0], rotation: [[2.220446049250313e-16, 0, 1], [0, 1, 0], [-1, 0, 2.220446049250313e-16]]}}
    - {link: "ring.distal", shape: {capsule_mm: {radius: 10, length: 30}, position_mm: [15, 0, 0], rotation: [[2.220446049250313e-16, 0, 1], [0, 1, 0], [-1, 0, 2.220446049250313e-16]]}}
    - {link: "middle.proximal", shape: {capsule_mm: {radius: 10, length: 67.8}, position_mm: [33.9, 0, 0], rotation: [[2.220446049250313e-16, 0, 1], [0, 1, 0], [-1, 0, 2.220446049250313e-16]]}}
    - {link: "middle.middle", shape: {capsule_mm: {radius: 10, length: 30}, position_mm: [15, 0, 0], rotation: [[2.220446049250313e-16, 0, 1], [0, 1, 0], [-1, 0, 2.220446049250313e-16]]}}
    - {link: "middle.distal", shape: {capsule_mm: {radius: 10, length: 30}, position_mm: [15, 0, 0], rotation: [[2.220446049250313e-16, 0, 1], [0, 1, 0], [-1, 0, 2.220446049250313e-16]]}}
    - {link: "index.proximal", shape: {capsule_mm: {radius: 10, length: 67.8}, position_mm: [33.9, 0, 0], rotation: [[2.220446049250313e-16, 0, 1], [0, 1, 0], [-1, 0, 2.220446049250313e-16]]}}
    - {link: "index.middle", shape: {capsule_mm: {radius: 10, length: 30}, position_mm: [15, 0, 0], rotation: [[2.220446049250313e-16, 0, 1], [0, 1, 0], [-1, 0, 2.220446049250313e-16]]}}
    - {link: "index.distal", shape: {capsule_mm: {radius: 10, length: 30}, position_mm: [15, 0, 0], rotation: [[2.220446049250313e-16, 0, 1], [0, 1, 0], [-1, 0, 2.220446049250313e-16]]}}
    - {link: "thumb.proximal", shape: {capsule_mm: {radius: 10, length: 67.8}, position_mm: [33.9, 0, 0], rotation: [[2.220446049250313e-16, 0, 1], [0, 1, 0], [-1, 0, 2.220446049250313e-16]]}}
    - {link: "thumb.middle", shape: {capsule_mm: {radius: 10, length: 30}, position_mm: [15, 0, 0], rotation: [[2.220446049250313e-16, 0, 1], [0, 1, 0], [-1, 0, 2.220446049250313e-16]]}}
    - {link: "thumb.distal", shape: {capsule_mm: {radius: 10, length: 30}, position_mm: [15, 0, 0], rotation: [[2.220446049250313e-16, 0, 1], [0, 1, 0], [-1, 0, 2.220446049250313e-16]]}}
object:
  name: "scalpel"
  collision:
    - {box_mm: [120, 9, 2.6], position_mm: [60, 0, 0], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
    - {mesh: "../../specs/objects/meshes/scalpel_blade.off", mesh_sha256: e3e113b86226450b43266e4ccb3179bc23e2539e066f7dd8beb52497c7c7fcc4, scale: 1, position_mm: [0, 0, 0], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
arm: null
scene: null
plan: null  # the task has no plan stage
