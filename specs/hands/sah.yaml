# The Schunk Anthropomorphic (SA) hand, thesis Table 3.3 (mm) and §3.4.1 (limits, couplings).
#
# Frames: each link frame has its origin at the joint point carrying it (q = 0). The palm frame is
# the absolute frame: z runs from the wrist towards the finger bases, y across the palm (ring side
# negative, index and thumb side positive), x out of the palm's grasping face. Fingers lie along
# their link's x axis; positive flexion turns x towards the palm side (-z of the finger link,
# +x of the palm at the reference configuration), so the palmar side of every phalanx is its -z.
#
# One deviation from the printed table, on purpose: Table 3.3 gives u10 = (0, 0, -1) for the
# thumb-base joint with v10 = (1, 0, 0) on the thumb base. Read literally (R_0 u10 = R_10 v10),
# that aligns the thumb base's x axis with the palm's -z and puts the thumb's MCP joint 97 mm
# *below* the wrist, out of reach of every fingertip; Fig. 3.6 shows it in front of the palm,
# 97 mm up. We use u10 = (0, 0, 1), which is the table's axis with the opposite sense of
# rotation: the thumb is opposed at 0 deg and swings out sideways, into the palm plane, at 90 deg.
# The table leaves the thumb MCP's reference orientation open (only u11 and v11 are given); we
# take the thumb proximal's y axis as the thumb base's -y, so that the thumb's palmar side (its
# -z, like every finger's) faces the palm and flexion curls the thumb towards the fingers. With
# +y instead, the thumb pad faces away from the palm and the index and thumb pads can meet only
# with every joint at a limit (multi-start search found no pinch for scalpel upholding).
kind: hand
name: sah
units: {length: mm, angle: deg}
root: palm
postures: ../postures/sah_free_motion.csv  # free-motion postures: the plan stage's default set (thesis §6.1)
links:
  - palm
  - ring.proximal
  - ring.middle
  - ring.distal
  - middle.proximal
  - middle.middle
  - middle.distal
  - index.proximal
  - index.middle
  - index.distal
  - thumb.base
  - thumb.proximal
  - thumb.middle
  - thumb.distal
joints:
  - name: ring.mcp
    type: universal
    parent: palm
    child: ring.proximal
    point: [-4.30, -40.16, 145.43]
    axis: [1, 0, 0]
    child_axis: [0, 1, 0]
    reference: {x: [0, 0, 1], y: [0, 1, 0]}
    angles:
      - {name: abduction, limits: [-15, 15]}
      - {name: flexion, limits: [-4, 75]}
  - name: ring.pip
    type: revolute
    parent: ring.proximal
    child: ring.middle
    point: [67.80, 0, 0]
    axis: [0, 1, 0]
    limits: [4, 75]
  - name: ring.dip
    type: revolute
    parent: ring.middle
    child: ring.distal
    point: [30, 0, 0]
    axis: [0, 1, 0]
    limits: [4, 75]
  - name: middle.mcp
    type: universal
    parent: palm
    child: middle.proximal
    point: [-4.30, 0.00, 145.43]
    axis: [1, 0, 0]
    child_axis: [0, 1, 0]
    reference: {x: [0, 0, 1], y: [0, 1, 0]}
    angles:
      - {name: abduction, limits: [-15, 15]}
      - {name: flexion, limits: [-4, 75]}
  - name: middle.pip
    type: revolute
    parent: middle.proximal
    child: middle.middle
    point: [67.80, 0, 0]
    axis: [0, 1, 0]
    limits: [4, 75]
  - name: middle.dip
    type: revolute
    parent: middle.middle
    child: middle.distal
    point: [30, 0, 0]
    axis: [0, 1, 0]
    limits: [4, 75]
  - name: index.mcp
    type: universal
    parent: palm
    child: index.proximal
    point: [-4.30, 40.16, 145.43]
    axis: [1, 0, 0]
    child_axis: [0, 1, 0]
    reference: {x: [0, 0, 1], y: [0, 1, 0]}
    angles:
      - {name: abduction, limits: [-15, 15]}
      - {name: flexion, limits: [-4, 75]}
  - name: index.pip
    type: revolute
    parent: index.proximal
    child: index.middle
    point: [67.80, 0, 0]
    axis: [0, 1, 0]
    limits: [4, 75]
  - name: index.dip
    type: revolute
    parent: index.middle
    child: index.distal
    point: [30, 0, 0]
    axis: [0, 1, 0]
    limits: [4, 75]
  - name: thumb.base
    type: revolute
    parent: palm
    child: thumb.base
    point: [-3, 27.10, 0]
    axis: [0, 0, 1]           # Table 3.3: (0, 0, -1); see the note at the top
    child_axis: [1, 0, 0]
    reference: {x: [0, 0, 1], y: [0, 1, 0]}
    limits: [0, 90]
  - name: thumb.mcp
    type: universal
    parent: thumb.base
    child: thumb.proximal
    point: [97, 6, -87]
    axis: [0.573576436351046, 0, 0.819152044288992]
    child_axis: [0, 1, 0]
    reference: {x: [0.819152044288992, 0, -0.573576436351046], y: [0, -1, 0]}
    angles:
      - {name: abduction, limits: [-15, 15]}
      - {name: flexion, limits: [-4, 75]}
  - name: thumb.pip
    type: revolute
    parent: thumb.proximal
    child: thumb.middle
    point: [67.80, 0, 0]
    axis: [0, 1, 0]
    limits: [4, 75]
  - name: thumb.dip
    type: revolute
    parent: thumb.middle
    child: thumb.distal
    point: [30, 0, 0]
    axis: [0, 1, 0]
    limits: [4, 75]
couplings:
  - {leader: ring.pip, follower: ring.dip}
  - {leader: middle.pip, follower: middle.dip}
  - {leader: index.pip, follower: index.dip}
  - {leader: thumb.pip, follower: thumb.dip}
patches:
  # Fingertip pads: about 40% of the distal phalanx, on its palmar (-z) side, normals outwards.
  - name: ring.tip
    link: ring.distal
    degree: [2, 2]
    control_points:
      - [[8, 8, -7], [8, 0, -9], [8, -8, -7]]
      - [[18, 8, -8], [18, 0, -10], [18, -8, -8]]
      - [[28, 8, -7], [28, 0, -9], [28, -8, -7]]
  - name: middle.tip
    link: middle.distal
    degree: [2, 2]
    control_points:
      - [[8, 8, -7], [8, 0, -9], [8, -8, -7]]
      - [[18, 8, -8], [18, 0, -10], [18, -8, -8]]
      - [[28, 8, -7], [28, 0, -9], [28, -8, -7]]
  - name: index.tip
    link: index.distal
    degree: [2, 2]
    control_points:
      - [[8, 8, -7], [8, 0, -9], [8, -8, -7]]
      - [[18, 8, -8], [18, 0, -10], [18, -8, -8]]
      - [[28, 8, -7], [28, 0, -9], [28, -8, -7]]
  - name: thumb.tip
    link: thumb.distal
    degree: [2, 2]
    control_points:
      - [[8, 8, -7], [8, 0, -9], [8, -8, -7]]
      - [[18, 8, -8], [18, 0, -10], [18, -8, -8]]
      - [[28, 8, -7], [28, 0, -9], [28, -8, -7]]
  # The palm's grasping face (x = 12 mm), normal +x; the web between thumb and index on it.
  - name: palm.center
    link: palm
    degree: [1, 1]
    control_points:
      - [[12, 30, 40], [12, -30, 40]]
      - [[12, 30, 120], [12, -30, 120]]
  - name: palm.web
    link: palm
    degree: [1, 1]
    control_points:
      - [[12, 55, 95], [12, 25, 95]]
      - [[12, 55, 140], [12, 25, 140]]
  # Added for scalpel incision (the pencil grasp of Fig. 3.1, see specs/tasks/scalpel/incision.yaml):
  # the radial side of the middle finger's distal phalanx, where the middle finger supports a
  # pencil in the tripod grip; a half round from dorsal-radial (v = 0, normal ~(0, .76, .65))
  # over the radial side (v = 0.5, normal +y) to palmar-radial (v = 1, normal ~(0, .8, -.6)).
  - name: middle.radial
    link: middle.distal
    degree: [1, 2]
    control_points:
      - [[8, 5, 7], [8, 11, 0], [8, 5, -8]]
      - [[28, 5, 7], [28, 11, 0], [28, 5, -8]]
  # Also for incision: the palmar side of the thumb's proximal phalanx (its capsule, r = 10),
  # x = 4..64 mm, a half round from the +y side (v = 0) over palmar -z (v = 0.5) to the -y side
  # (v = 1), bulging 1.5 mm along x; normals outwards. A pencil's rear rests against the thumb.
  - name: thumb.web
    link: thumb.proximal
    degree: [2, 2]
    control_points:
      - [[4, 10, -3], [4, 0, -17], [4, -10, -3]]
      - [[34, 11, -3], [34, 0, -19], [34, -11, -3]]
      - [[64, 10, -3], [64, 0, -17], [64, -10, -3]]
collision:
  - {link: palm, box: [40, 110, 150], pose: {position: [-8, 0, 72]}}
  # The thumb base from its joint (the link's origin) to the thumb MCP joint at (97, 6, -87):
  # the axis Ry(131.8892) Rx(-2.6365) z is (97, 6, -87) / 130.4377 to 2e-6 (a capsule along x
  # left both joints 43.6 mm from its axis, and 20 mm of the thumb unchecked).
  - {link: thumb.base, capsule: {radius: 12, length: 130.4377}, pose: {position: [48.5, 3, -43.5], rpy: [-2.6365, 131.8892, 0]}}
  - {link: ring.proximal, capsule: {radius: 10, length: 67.8}, pose: {position: [33.9, 0, 0], rpy: [0, 90, 0]}}
  - {link: ring.middle, capsule: {radius: 10, length: 30}, pose: {position: [15, 0, 0], rpy: [0, 90, 0]}}
  - {link: ring.distal, capsule: {radius: 10, length: 30}, pose: {position: [15, 0, 0], rpy: [0, 90, 0]}}
  - {link: middle.proximal, capsule: {radius: 10, length: 67.8}, pose: {position: [33.9, 0, 0], rpy: [0, 90, 0]}}
  - {link: middle.middle, capsule: {radius: 10, length: 30}, pose: {position: [15, 0, 0], rpy: [0, 90, 0]}}
  - {link: middle.distal, capsule: {radius: 10, length: 30}, pose: {position: [15, 0, 0], rpy: [0, 90, 0]}}
  - {link: index.proximal, capsule: {radius: 10, length: 67.8}, pose: {position: [33.9, 0, 0], rpy: [0, 90, 0]}}
  - {link: index.middle, capsule: {radius: 10, length: 30}, pose: {position: [15, 0, 0], rpy: [0, 90, 0]}}
  - {link: index.distal, capsule: {radius: 10, length: 30}, pose: {position: [15, 0, 0], rpy: [0, 90, 0]}}
  - {link: thumb.proximal, capsule: {radius: 10, length: 67.8}, pose: {position: [33.9, 0, 0], rpy: [0, 90, 0]}}
  - {link: thumb.middle, capsule: {radius: 10, length: 30}, pose: {position: [15, 0, 0], rpy: [0, 90, 0]}}
  - {link: thumb.distal, capsule: {radius: 10, length: 30}, pose: {position: [15, 0, 0], rpy: [0, 90, 0]}}
