# A T-shaped block, the object of the fourth planning benchmark of thesis Fig. 7.6 ("T-shape
# object in a complex scene"). The thesis gives no dimensions; these are our assumption: a
# square stem 40 x 40 mm, 160 mm tall, standing on its end, with a 200 mm crossbar (40 x 40)
# along y on top. z up, origin at the centre of the stem's foot.
# Patches: the four sides of the stem between z = 20 and 140, flat, normals outwards.
kind: object
name: t_shape
units: {length: mm, angle: deg}
collision:
  - {box: [40, 40, 160], pose: {position: [0, 0, 80]}}   # stem
  - {box: [40, 200, 40], pose: {position: [0, 0, 180]}}  # crossbar
patches:
  - name: stem.front        # +x face; u along +y, v up
    degree: [1, 1]
    control_points:
      - [[20, -20, 20], [20, -20, 140]]
      - [[20, 20, 20], [20, 20, 140]]
  - name: stem.back         # -x face; u along -y, v up
    degree: [1, 1]
    control_points:
      - [[-20, 20, 20], [-20, 20, 140]]
      - [[-20, -20, 20], [-20, -20, 140]]
  - name: stem.left         # +y face; u along -x, v up
    degree: [1, 1]
    control_points:
      - [[20, 20, 20], [20, 20, 140]]
      - [[-20, 20, 20], [-20, 20, 140]]
  - name: stem.right        # -y face; u along +x, v up
    degree: [1, 1]
    control_points:
      - [[-20, -20, 20], [-20, -20, 140]]
      - [[20, -20, 20], [20, -20, 140]]
