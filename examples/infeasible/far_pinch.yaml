# Infeasible on purpose: the two faces of this bar are 600 mm apart, more than the SA hand can
# span between index fingertip and thumb pad: the joint-to-joint lengths from one pad to the
# other (index MCP to thumb base 146 mm, thumb base 130 mm, the phalanges, the pads) add up to
# about 532 mm, and a search over the joint ranges finds no more than about 230 mm. The solve
# stage must prove it (exit status 3), not merely fail to find a grasp.
kind: task
name: infeasible.far_pinch
description: pinch a 600 mm wide bar between index and thumb
units: {length: mm, angle: deg}
hand: ../../specs/hands/sah.yaml
object:
  name: wide_bar
  patches:
    - name: left
      degree: [1, 1]
      control_points:          # x = -300 face, normal -x (out of the bar)
        - [[-300, -10, -10], [-300, 10, -10]]
        - [[-300, -10, 10], [-300, 10, 10]]
    - name: right
      degree: [1, 1]
      control_points:          # x = +300 face, normal +x
        - [[300, -10, -10], [300, -10, 10]]
        - [[300, 10, -10], [300, 10, 10]]
contacts:
  - {hand: index.tip, object: left}
  - {hand: thumb.tip, object: right}
stages:
  solve: {sigma: 0.1, order: depth_first}
