# Cans on a shelf: the third problem of thesis Fig. 7.6 / Table 7.3 ("a rectilinear path to the
# goal more obstructed by the presence of the T-shaped object and of the shelf itself"). The
# target can stands on the lower board of a shelf, under a second board 300 mm higher, between
# other cans; a T-shaped post stands in front of the shelf, beside the straight approach.
#
# Layout assumed (the thesis has pictures only): a shelf 300 mm deep (x 650..950) and 800 mm
# wide inside (y -400..400), boards with top surfaces at z = 500, 820 and 1200, side panels and
# a back panel; the target can (specs/objects/can.yaml) at (760, 0) on the lower board; three
# other cans (obstacles of the can's size) beside it and on the board above; the T-shaped post
# (boxes) on the floor at (520, 220). World frame as in can_on_table.yaml.
kind: scene
name: cans_on_shelf
description: "Cans on a shelf behind a T-shaped post (thesis Fig. 7.6, problem 3). Object: objects/can.yaml."
units: {length: mm, angle: deg}
arm_base: {position: [0, 0, 0]}
object_pose: {position: [760, 0, 501]}
obstacles:
  - {box: [3000, 3000, 20], pose: {position: [500, 0, -10]}}       # floor
  # The shelf.
  - {box: [300, 800, 20], pose: {position: [800, 0, 490]}}         # lower board, top at z = 500
  - {box: [300, 800, 20], pose: {position: [800, 0, 810]}}         # middle board, z 800..820
  - {box: [300, 800, 20], pose: {position: [800, 0, 1190]}}        # top board, z 1180..1200
  - {box: [300, 20, 1200], pose: {position: [800, -410, 600]}}     # side panels
  - {box: [300, 20, 1200], pose: {position: [800, 410, 600]}}
  - {box: [20, 840, 1200], pose: {position: [960, 0, 600]}}        # back panel
  # Other cans: beside the target on the lower board, and on the middle board.
  - {cylinder: {radius: 33, length: 122}, pose: {position: [760, -140, 562]}}
  - {cylinder: {radius: 33, length: 122}, pose: {position: [760, 140, 562]}}
  - {cylinder: {radius: 33, length: 122}, pose: {position: [760, 0, 882]}}
  # The T-shaped post in front of the shelf: a 40 x 40 stem up to z = 560, a 300 mm crossbar.
  - {box: [40, 40, 560], pose: {position: [520, 220, 280]}}
  - {box: [40, 300, 40], pose: {position: [520, 220, 580]}}
