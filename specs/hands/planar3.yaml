# The planar three-finger hand of thesis sec. 4.4.1 (Fig. 4.6, Eqs. 4.19-4.22): three fingers of
# two phalanges each, all joint axes parallel to z, fingers moving in the xy plane, each touching
# the object with its fingertip point h_i = a_i + l_i1 v_i1 + l_i2 v_i2, whose contact normal is
# the direction of the distal phalanx, m_i = v_i2 (Eq. 4.22).
#
# The thesis gives no numbers for this hand, so the geometry below is ours:
#  - As in Fig. 4.6, the absolute (palm) frame OXY sits at the base of finger 1. The three finger
#    bases a_i are the corners of an equilateral triangle of side 150 mm:
#    a_1 = (0, 0), a_2 = (150, 0), a_3 = (75, 129.904) mm; its centre, where the object goes, is
#    c = (75, 43.301) mm, 86.603 mm from each base.
#  - Phalanges l_i1 = l_i2 = 50 mm, along the x axis of their link frames (frame origin at the
#    joint carrying the link, as everywhere in taskgrasp).
#  - At zero angles every finger is stretched straight towards c (its proximal x axis points at
#    c: at 30, 150 and 270 deg from the palm's x axis); stretched, a finger (100 mm) reaches 13.4 mm
#    past the centre. Positive angles turn counter-clockwise (about +z) for all fingers, which keeps
#    the hand invariant under a 120-degree turn about c, like the 3-RRR manipulator the thesis
#    compares it with.
#  - Limits: base joints [-90, 90] deg, inter-phalangeal joints [-120, 120] deg. With these, a
#    fingertip can press along the inward normal of any circle about c of radius up to 50 mm
#    (radius 25 mm: base -60 deg and inter-phalangeal +95 deg, or the other elbow, +60 and -95).
#  - The thesis's fingertip *point* contact with normal v_i2 is modelled by a tiny flat pad
#    f<i>.tip at the end of the distal phalanx (x = 50 mm), 4 mm across (y) and extruded 8 mm
#    along z so that it is a surface with a normal: its normal is +x of the distal link, which
#    is exactly v_i2. Objects for this hand should likewise be extruded along z (circular arcs
#    of Eq. 4.23 as cylinder patches); the z coordinates of the contacts then add freedoms the
#    planar problem of the thesis does not have.
#  - Collision: a 5 mm-radius cylinder along each phalanx (flat ends, so the pad lies on the end
#    face of the distal one). The palm is the plane of the bases and has no collision geometry.
kind: hand
name: planar3
units: {length: mm, angle: deg}
root: palm
links:
  - palm
  - f1.proximal
  - f1.distal
  - f2.proximal
  - f2.distal
  - f3.proximal
  - f3.distal
joints:
  - name: f1.base
    type: revolute
    parent: palm
    child: f1.proximal
    point: [0, 0, 0]
    axis: [0, 0, 1]
    reference: {x: [0.8660254037844386, 0.5, 0], y: [-0.5, 0.8660254037844386, 0]}   # x at 30 deg
    limits: [-90, 90]
  - name: f1.ip
    type: revolute
    parent: f1.proximal
    child: f1.distal
    point: [50, 0, 0]
    axis: [0, 0, 1]
    limits: [-120, 120]
  - name: f2.base
    type: revolute
    parent: palm
    child: f2.proximal
    point: [150, 0, 0]
    axis: [0, 0, 1]
    reference: {x: [-0.8660254037844386, 0.5, 0], y: [-0.5, -0.8660254037844386, 0]}  # x at 150 deg
    limits: [-90, 90]
  - name: f2.ip
    type: revolute
    parent: f2.proximal
    child: f2.distal
    point: [50, 0, 0]
    axis: [0, 0, 1]
    limits: [-120, 120]
  - name: f3.base
    type: revolute
    parent: palm
    child: f3.proximal
    point: [75, 129.9038105676658, 0]   # 150 sin 60
    axis: [0, 0, 1]
    reference: {x: [0, -1, 0], y: [1, 0, 0]}                                         # x at 270 deg
    limits: [-90, 90]
  - name: f3.ip
    type: revolute
    parent: f3.proximal
    child: f3.distal
    point: [50, 0, 0]
    axis: [0, 0, 1]
    limits: [-120, 120]
patches:
  # Fingertip pads at x = 50 mm of each distal link. Rows (u) run along +y, columns (v) along +z,
  # so p_u x p_v = (0, 4, 0) x (0, 0, 8) = (32, 0, 0): the normal is +x, out of the fingertip.
  - name: f1.tip
    link: f1.distal
    degree: [1, 1]
    control_points:
      - [[50, -2, -4], [50, -2, 4]]
      - [[50, 2, -4], [50, 2, 4]]
  - name: f2.tip
    link: f2.distal
    degree: [1, 1]
    control_points:
      - [[50, -2, -4], [50, -2, 4]]
      - [[50, 2, -4], [50, 2, 4]]
  - name: f3.tip
    link: f3.distal
    degree: [1, 1]
    control_points:
      - [[50, -2, -4], [50, -2, 4]]
      - [[50, 2, -4], [50, 2, 4]]
collision:
  - {link: f1.proximal, cylinder: {radius: 5, length: 50}, pose: {position: [25, 0, 0], rpy: [0, 90, 0]}}
  - {link: f1.distal, cylinder: {radius: 5, length: 50}, pose: {position: [25, 0, 0], rpy: [0, 90, 0]}}
  - {link: f2.proximal, cylinder: {radius: 5, length: 50}, pose: {position: [25, 0, 0], rpy: [0, 90, 0]}}
  - {link: f2.distal, cylinder: {radius: 5, length: 50}, pose: {position: [25, 0, 0], rpy: [0, 90, 0]}}
  - {link: f3.proximal, cylinder: {radius: 5, length: 50}, pose: {position: [25, 0, 0], rpy: [0, 90, 0]}}
  - {link: f3.distal, cylinder: {radius: 5, length: 50}, pose: {position: [25, 0, 0], rpy: [0, 90, 0]}}
