# taskgrasp stage configuration: what each stage runs with, defaults and the command line's values filled in
task: "approach.can_on_table"
spec: golden
solve:  # run skips this stage (the plan block gives its goal); taskgrasp solve reads it
  sigma: 0.1
  order: depth_first
  seed: 1
  max_time_s: 60
  max_boxes: 1000000
  threads: 2
  root_attempts: 16
  lp: true
  eliminate_positions: false
quality: null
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
    - {link: "thumb.base", shape: {capsule_mm: {radius: 12, length: 97}, position_mm: [48.5, 3, -43.5], rotation: [[2.220446049250313e-16, 0, 1], [0, 1, 0], [-1, 0, 2.220446049250313e-16]]}}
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
  name: "can"
  collision:
    - {mesh: "../../specs/objects/meshes/can.off", scale: 1, position_mm: [0, 0, 0], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
arm:
  name: "tx90"
  urdf: "../../specs/arms/tx90.urdf"
  base_link: "base_link"
  flange_link: "flange"
  hand_mount:
    position_mm: [0, 0, 30]
    rotation:
      - [1, 0, 0]
      - [0, 1, 0]
      - [0, 0, 1]
scene:
  name: "can_on_table"
  object_pose:
    position_mm: [700, 0, 501]
    rotation:
      - [1, 0, 0]
      - [0, 1, 0]
      - [0, 0, 1]
  arm_base:
    position_mm: [0, 0, 0]
    rotation:
      - [1, 0, 0]
      - [0, 1, 0]
      - [0, 0, 1]
  obstacles:
    - {box_mm: [3000, 3000, 20], position_mm: [500, 0, -10], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
    - {box_mm: [800, 1200, 30], position_mm: [900, 0, 485], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
    - {box_mm: [40, 40, 470], position_mm: [520, -580, 235], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
    - {box_mm: [40, 40, 470], position_mm: [520, 580, 235], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
    - {box_mm: [40, 40, 470], position_mm: [1280, -580, 235], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
    - {box_mm: [40, 40, 470], position_mm: [1280, 580, 235], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
plan:
  strategy: linear
  seed: 1
  max_time_s: 10
  samples: 100000
  rho_a: 0.04
  neighbours: 10
  n_a: 10
  n_h: 10
  pmds: 2
  instances: 2
  postures: "../../specs/postures/sah_free_motion.csv"
  start:
    arm_rad: [-0.11783241378989316, 0.36333042637541557, 1.7734482515732102, -1.4519027528197908, 1.261028309833935, -2.6212908049485115]
    hand_rad:
      index.mcp.abduction: 0
      index.mcp.flexion: 0.8726646259971648
      index.pip: 0.8726646259971648
      middle.mcp.abduction: 0
      middle.mcp.flexion: 0.8726646259971648
      middle.pip: 0.8726646259971648
      ring.mcp.abduction: 0
      ring.mcp.flexion: 0.8726646259971648
      ring.pip: 0.8726646259971648
      thumb.base: 1.0471975511965976
      thumb.mcp.abduction: 0
      thumb.mcp.flexion: 0.5235987755982988
      thumb.pip: 0.5235987755982988
  goal:
    hand_rad:
      index.mcp.abduction: 0
      index.mcp.flexion: 0.33161255787892263
      index.pip: 0.9773843811168246
      middle.mcp.abduction: 0
      middle.mcp.flexion: 0.22689280275926285
      middle.pip: 0.9075712110370514
      ring.mcp.abduction: 0
      ring.mcp.flexion: 0.17453292519943295
      ring.pip: 0.8028514559173916
      thumb.base: 0
      thumb.mcp.abduction: 0
      thumb.mcp.flexion: 0.4188790204786391
      thumb.pip: 0.33161255787892263
    palm_in_object:
      position_mm: [-121.2581, 114.0252, 112.7051]
      rotation:
        - [0.8660254037844386, 0.1294095225512604, 0.4829629131445341]
        - [0.5, -0.22414386804201336, -0.8365163037378079]
        - [-2.7755575615628914e-17, 0.9659258262890683, -0.25881904510252074]
    retreat_mm: 0
