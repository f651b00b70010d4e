# taskgrasp stage configuration: what each stage runs with, defaults and the command line's values filled in
task: "approach.sphere"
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
  interference: report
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
  name: "can"
  collision:
    - {mesh: "../../specs/objects/meshes/can.off", mesh_sha256: 8aff0d6b5b8f46c52c165d070ddeec7bd2145fbc4e4ae5decb0a842a3f2a2114, scale: 1, position_mm: [0, 0, 0], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
arm:
  name: "tx90"
  urdf: "../../specs/arms/tx90.urdf"
  urdf_sha256: f71f91c24344ee44565c01116720288b7e54623c5a1ceb3fa19bb061d0d3a576
  urdf_meshes:
    - {mesh: "../../specs/arms/meshes/tx90/base_link.off", mesh_sha256: cc3b5d6a0bb4591533c1dd28426f09f7be38a9fd7a046448988835e31ca85527}
    - {mesh: "../../specs/arms/meshes/tx90/link_1.off", mesh_sha256: f56a9065d3ff74491dd6cc7568438a6add85b51920cecb91f2cadaec80c9dbee}
    - {mesh: "../../specs/arms/meshes/tx90/link_2.off", mesh_sha256: 051f86850ac164189acdae98cb34c5cdb6af65ee93d14f2843bbc41c81e9442d}
    - {mesh: "../../specs/arms/meshes/tx90/link_3.off", mesh_sha256: 06236fa6c99391348ffc8c3f0b114e7e97ff91172e8516018eba6783e8c44644}
    - {mesh: "../../specs/arms/meshes/tx90/link_4.off", mesh_sha256: 16831c6b288d60a8d6502577e3c518f369b947ff55a8df602555e81ee798661c}
    - {mesh: "../../specs/arms/meshes/tx90/link_5.off", mesh_sha256: 8880d77167fc50ea0dff5b8d11b3d8fd7c468af73eeaaee6995689ddf8041837}
    - {mesh: "../../specs/arms/meshes/tx90/link_6.off", mesh_sha256: fcdde63d059617f7a4389a7cde8ce748f213adc972804779c0f7fa38d8857750}
  base_link: "base_link"
  flange_link: "flange"
  hand_mount:
    position_mm: [0, 0, 30]
    rotation:
      - [1, 0, 0]
      - [0, 1, 0]
      - [0, 0, 1]
scene:
  name: "sphere"
  object_pose:
    position_mm: [650, -150, 501]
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
    - {cylinder_mm: {radius: 30, length: 400}, position_mm: [560, 10, 701], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
    - {cylinder_mm: {radius: 30, length: 400}, position_mm: [600, -320, 701], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
    - {box_mm: [40, 420, 40], position_mm: [580, -155, 820], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
plan:
  strategy: sphere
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
  postures_sha256: 02d9917e9fc94696a69c6fee4f7b783c2819987f6e7ce3a3cb4879000428c841
  start:
    arm_rad: [-1.522656655366389, 0.43818061667644437, 1.6750064457729739, 1.2183148670498778, 1.640857333628453, 2.5538163760664108]
    hand_rad:
      index.mcp.abduction: 0
      index.mcp.flexion: 0.3490658503988659
      index.pip: 0.3490658503988659
      middle.mcp.abduction: 0
      middle.mcp.flexion: 0.3490658503988659
      middle.pip: 0.3490658503988659
      ring.mcp.abduction: 0
      ring.mcp.flexion: 0.3490658503988659
      ring.pip: 0.3490658503988659
      thumb.base: 0.3490658503988659
      thumb.mcp.abduction: 0
      thumb.mcp.flexion: 0.17453292519943295
      thumb.pip: 0.17453292519943295
  goal:
    hand_rad:
      index.mcp.abduction: 0
      index.mcp.flexion: 0.47123889803846897
      index.pip: 0.7853981633974483
      middle.mcp.abduction: 0
      middle.mcp.flexion: 0.6108652381980153
      middle.pip: 0.8203047484373349
      ring.mcp.abduction: 0
      ring.mcp.flexion: 0.7853981633974483
      ring.pip: 0.8203047484373349
      thumb.base: 0
      thumb.mcp.abduction: 0
      thumb.mcp.flexion: 0.2792526803190927
      thumb.pip: 0.33161255787892263
    palm_in_object:
      position_mm: [-117.4567, -101.6499, 108.8229]
      rotation:
        - [0.8829918355897886, -0.12148664319653749, 0.45339432485046954]
        - [-0.4693883448508025, -0.22853510372067087, 0.8529046183985676]
        - [-1.1102230246251565e-16, -0.9659258262890682, -0.2588190451025205]
    retreat_mm: 0
