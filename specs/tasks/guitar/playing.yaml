# Thesis Table 3.2, guitar "playing" (3 contacts, moderately constrained; thesis 307 variables,
# 298 equations, dimension 19): two fingertips stop given strings just behind given frets,
# making a chord, while the thumb rests on the back of the neck (the largest object patch of
# the thesis's tests, ~90 fingertip areas).
#
# Three contacts, as in the thesis: each further finger in contact adds about 69 variables
# (teapot service, 288, minus lid lifting, 219), and 307 is one finger chain above the two-finger
# tasks, not two; so the chord is fretted with two fingers. A template: `chord.first` and `chord.second` each give the finger (index, middle or
# ring), the string (1 = high E ... 6 = low E) and the fret (1..12) it stops. Default: E minor
# (0 2 2 0 0 0 from the low E string: A and D strings at the 2nd fret), fretted with index and
# middle. See examples/guitar_g_major.yaml for another chord.
kind: task
name: guitar.playing
description: "Playing: the fingertips must be at specified strings and frets to perform a chord, while the thumb contacts the guitar neck."
parameters:
  chord:
    first: {finger: index, string: 5, fret: 2}
    second: {finger: middle, string: 4, fret: 2}
hand: hands/sah.yaml
object: objects/guitar.yaml
contacts:
  - {hand: "${chord.first.finger}.tip", object: "string${chord.first.string}.fret${chord.first.fret}"}
  - {hand: "${chord.second.finger}.tip", object: "string${chord.second.string}.fret${chord.second.fret}"}
  - {hand: thumb.tip, object: neck.back}
quality:
  combination: serial
  criteria:
    - {index: force_closure, parameters: {mu: 1, cone_generators: 8}, threshold: 0.2, weight: 0}
    - {index: manipulability, threshold: 0, weight: 1}
stages:
  solve: {sigma: 0.1, order: depth_first}
