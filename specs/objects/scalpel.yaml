# A surgical scalpel: a Bard-Parker No. 3 handle (a flat bar 120 x 9 x 2.6 mm) carrying a No. 10
# blade (0.4 mm thick, 35 mm long, reaching 33 mm beyond the handle). It serves the three scalpel tasks of thesis
# Table 3.2 (upholding, handling, incision) and Fig. 3.1.
#
# Frame: origin at the centre of the handle's far end; x along the handle towards the blade
# (handle x = 0..120, blade x = 118..153), y across it (+y: the "top" edge, on the side of the
# blade's straight back; -y: the side of the cutting edge), z through its thickness (+z: the
# "left" face, -z: the "right" face). The handle's grip grooves and the blade fitment are not
# modelled.
#
# The four handle faces (handle.left, .right, .top, .bottom) are flat (degree 1 x 1) and keep
# 8 mm clear of the handle's ends; in each, u runs along +x, so a task's `region: {s: [a, b]}`
# picks a stretch of the handle: s = 0 at x = 8 mm (the far end), s = 1 at x = 112 mm (next to
# the blade). handle.end is a segment across the far end (degree 1 x 0, at x = 0, u along +y);
# the blade's patches are flat and lie on the blade: blade.spine at x 121..140, blade.left and
# blade.right at x 121..135.
kind: object
name: scalpel
units: {length: mm, angle: deg}
patches:
  # The two flat faces, 7 mm of the 9 mm width. Normal +z (left) and -z (right).
  - name: handle.left
    degree: [1, 1]
    control_points:
      - [[8, -3.5, 1.3], [8, 3.5, 1.3]]
      - [[112, -3.5, 1.3], [112, 3.5, 1.3]]
  - name: handle.right
    degree: [1, 1]
    control_points:
      - [[8, 3.5, -1.3], [8, -3.5, -1.3]]
      - [[112, 3.5, -1.3], [112, -3.5, -1.3]]
  # The two narrow edges, 1.8 of their 2.6 mm. Normal +y (top) and -y (bottom).
  - name: handle.top
    degree: [1, 1]
    control_points:
      - [[8, 4.5, 0.9], [8, 4.5, -0.9]]
      - [[112, 4.5, 0.9], [112, 4.5, -0.9]]
  - name: handle.bottom
    degree: [1, 1]
    control_points:
      - [[8, -4.5, -0.9], [8, -4.5, 0.9]]
      - [[112, -4.5, -0.9], [112, -4.5, 0.9]]
  # The handle's far end, as the line across its end face (x = 0, z = 0): a curve, so that a
  # contact with it puts the end on a hand surface at any angle (no normal alignment).
  - name: handle.end
    degree: [1, 0]
    control_points:
      - [[0, -3.5, 0]]
      - [[0, 3.5, 0]]
  # The blade's back (spine), y = 3 mm, x = 121..140 mm, where the index finger presses in the
  # pencil grasp; 0.3 of its 0.4 mm thickness. Normal +y.
  - name: blade.spine
    degree: [1, 1]
    control_points:
      - [[121, 3, 0.15], [121, 3, -0.15]]
      - [[140, 3, 0.15], [140, 3, -0.15]]
  # The blade's flat faces near the handle (x = 121..135 mm, y = -2.5..2.5 mm). Normal +z, -z.
  - name: blade.left
    degree: [1, 1]
    control_points:
      - [[121, -2.5, 0.2], [121, 2.5, 0.2]]
      - [[135, -2.5, 0.2], [135, 2.5, 0.2]]
  - name: blade.right
    degree: [1, 1]
    control_points:
      - [[121, 2.5, -0.2], [121, -2.5, -0.2]]
      - [[135, 2.5, -0.2], [135, -2.5, -0.2]]
collision:
  - {box: [120, 9, 2.6], pose: {position: [60, 0, 0]}}   # handle
  - {mesh: meshes/scalpel_blade.off}                       # blade: straight back, curved belly
