# Thesis Table 3.2, guitar "holding" (4 contacts, highly constrained; thesis 331 variables, 324
# equations, dimension 18): carrying the guitar by its neck next to the body, where a firm
# grip does no harm (away from strings, frets and tuners): the palm against the neck's bass-side
# flank, index and middle fingers round to its treble-side flank, the thumb under its back.
# With the palm under the back of the neck instead (the fingertips would have to face the palm
# 21-24 mm from it; the SA hand's pads face the palm only about 55 mm in front of it), the
# search found no grasp in 30 s (not proven infeasible).
# On the neck patches v (region t) runs along the neck, from x = 10 mm (t = 0) to x = 320 mm at
# the body (t = 1); the regions keep the grip on the last third and the fingers apart.
kind: task
name: guitar.holding
description: "Holding: a whole-hand grasp on a specific region where the guitar cannot be damaged while being transported."
hand: hands/sah.yaml
object: objects/guitar.yaml
contacts:
  - {hand: palm.center, object: neck.side.bass, region: {t: [0.6, 1]}}
  - {hand: index.tip, object: neck.side.treble, region: {t: [0.6, 0.8]}}
  - {hand: middle.tip, object: neck.side.treble, region: {t: [0.8, 1]}}
  - {hand: thumb.tip, object: neck.back, region: {t: [0.6, 1]}}
quality:
  combination: serial
  criteria:
    - {index: force_closure, parameters: {mu: 1, cone_generators: 8}, threshold: 0.2, weight: 0}
    - {index: manipulability, threshold: 0, weight: 1}
stages:
  solve: {sigma: 0.1, order: depth_first}
