# taskgrasp stage configuration: what each stage runs with, defaults and the command line's values filled in
task: "approach.t_shape"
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
  name: "t_shape"
  collision:
    - {box_mm: [40, 40, 160], position_mm: [0, 0, 80], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
    - {box_mm: [40, 200, 40], position_mm: [0, 0, 180], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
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
  name: "t_shape"
  object_pose:
    position_mm: [720, 0, 501]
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
    - {box_mm: [200, 10, 250], position_mm: [550, -90, 626], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
    - {box_mm: [200, 10, 250], position_mm: [550, 90, 626], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
    - {box_mm: [100, 100, 300], position_mm: [740, -200, 651], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
    - {cylinder_mm: {radius: 40, length: 250}, position_mm: [740, 190, 626], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
    - {box_mm: [120, 300, 40], position_mm: [860, 0, 521], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
    - {box_mm: [40, 60, 60], position_mm: [520, -40, 531], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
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
  postures_sha256: 02d9917e9fc94696a69c6fee4f7b783c2819987f6e7ce3a3cb4879000428c841
  start:
    arm_rad: [0.33295471607370625, 0.02070833157491272, 1.6437964680888113, 0.2110207785416264, 0.44080559187144386, -0.2431906873143859]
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
      index.mcp.flexion: 0.12217304763960307
      index.pip: 1.0821041362364843
      middle.mcp.abduction: 0
      middle.mcp.flexion: 0.12217304763960307
      middle.pip: 0.9424777960769379
      ring.mcp.abduction: 0
      ring.mcp.flexion: 0.12217304763960307
      ring.pip: 1.0821041362364843
      thumb.base: 0
      thumb.mcp.abduction: 0
      thumb.mcp.flexion: 0
      thumb.pip: 0.06981317007977318
    palm_in_object:
      position_mm: [-122.8942, 0, 297.141]
      rotation:
        - [-0.5000000000000002, 2.28522203787226e-16, 0.8660254037844386]
        - [6.123233995736769e-17, 1, -2.28522203787226e-16]
        - [-0.8660254037844386, -6.123233995736769e-17, -0.5000000000000002]
    retreat_mm: 0
