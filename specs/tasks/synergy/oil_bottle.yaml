# Thesis sec. 4.4.2, SA hand and a (Marquina-style) oil bottle (Figs. 4.10-4.11): to dispense
# oil properly the index finger touches the top of the bottle along a curve, and the two other
# fingers touch patches of the middle and bottom sections: three disjoint patches of different
# sizes and orientations. Here the middle finger takes the middle section (facing +x, +y) and
# the opposed thumb the bottom section on the other side.
# All 13 joints independent; with the contacts 133 equations in 142 variables, t = 9, reduced
# to k = 2 (the thesis also ran k = 3: synergies: 3, 12800 charts, nearly the same optimum).
kind: task
name: synergy.oil_bottle
description: "Hold an oil bottle for pouring: index finger along a curve on the top, middle finger on the middle section, thumb on the bottom section."
hand: {use: hands/sah.yaml, override: {couplings: []}}
object: objects/oil_bottle.yaml
contacts:
  - {hand: index.tip, object: lid.line}
  - {hand: middle.tip, object: body.middle.q1}
  - {hand: thumb.tip, object: body.bottom.q3}
quality:
  # As for the can: force closure (Fig. 4.10) here; manipulability (Fig. 4.11) with weights 0, 1.
  combination: serial
  criteria:
    - {index: force_closure, parameters: {mu: 1, cone_generators: 8}, threshold: 0, weight: 1}
    - {index: manipulability, threshold: 0, weight: 0}
stages:
  solve: {sigma: 0.1, order: depth_first}
  optimize: {synergies: 2, atlas_radius: 1, epsilon: 0.5}   # k = 2; the thesis got 400 charts
