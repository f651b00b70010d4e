# A classical guitar (scale length 650 mm, 19 frets, slotted headstock with three tuners a side),
# for the guitar tasks of thesis Table 3.2: tuning (turning one tuning key), playing (a chord:
# fingertips just behind given frets on given strings, thumb on the back of the neck) and
# holding (a whole-hand grasp on a part that cannot be damaged).
#
# Frame: origin on the fretboard's top surface at the nut, on the centre line; x along the
# strings towards the bridge (the saddle is at x = scale = 650 mm), z up out of the fretboard
# (the soundboard is at z = -6), y across: string 1 (high E, the "treble" side) at -y, string 6
# (low E, "bass") at +y.
#  - Fretboard: top z = 0, 6 mm thick, width W(x) = 52 + 10 x / 325 mm (52 at the nut, 62 at the
#    12th fret), from the nut to x = 440 mm, over the body beyond x = 330.
#  - Neck: from the nut to the body (x = 330); below the fretboard its back is a half ellipse of
#    half-width W(x)/2 and depth D(x) = 15 + 3 x / 300 mm (21..24 mm thick with the fretboard).
#    The heel is not modelled. Neck back patches: cubic Bezier arcs of that ellipse (affine images
#    of circle arcs, k = 4/3 tan(angle/4)), linear along x.
#  - Frets: fret n at x = scale (1 - 2^(-n/12)) (12th at 325 mm), crowns 2 mm wide, 1.2 mm high.
#  - Strings: y = (s - 3.5) g(x), spacing g from 8.4 mm at the nut to 11.6 mm at the saddle;
#    height 1.7 mm above the fretboard at the nut rising to 7 mm at the saddle (3.2 mm above the
#    12th fret's crown).
#  - Body: upper bout a 140 mm-radius circle centred at x = 470 mm, lower bout a 185 mm-radius
#    circle centred at x = 630 mm (485 mm long, 280 / 370 mm wide), 95 mm deep (z = -101..-6).
#    Bridge and saddle at x = 650 mm. Sound hole and bracing not modelled.
#  - Headstock: x = -190..-6, 75 mm wide, 20 mm thick; flat, not angled back. Tuner k (for
#    string k) turns about y; its button (14 x 18 x 5 mm plate, flats facing +-z) sits 21 mm out
#    of the headstock's side at x = -60, -95, -130 mm: strings 3 and 4 nearest the nut, 1 and 6
#    farthest; strings 1-3 on the treble (-y) side, 4-6 on the bass side.
# Strings and frets are contact patches only, not collision geometry: a fretting finger presses
# the string down and touches fret and fretboard, which a rigid collision test would reject
# (check_patches.py is told so below).
# check_patches: floating string? fret? fret??
#
# The template parameters set the scale length and string spacings (the neck's shape does not
# follow them).
kind: object
name: guitar
units: {length: mm, angle: deg}
parameters:
  scale: 650            # nut to saddle, mm
  nut_spacing: 8.4      # distance between adjacent strings at the nut, mm
  saddle_spacing: 11.6  # ... at the saddle, mm
patches:
  # ---- the chord-playing patches --------------------------------------------------------------
  # string<s>.fret<f>: the fretboard surface under string s, between frets f-1 and f (fret 0 is
  # the nut), from 45% of the way from fret f-1 up to 1.5 mm before fret f, where a fingertip
  # stops the string; 4 mm wide, centred on the string's position at fret f. Normal +z.
  - for: {s: [1, 6], f: [1, 12]}
    item:
      name: string${s}.fret${f}
      degree: [1, 1]
      control_points:
        - [["${scale*(1 - 0.55*2^(-(f - 1)/12) - 0.45*2^(-f/12))}",
            "${(s - 3.5)*(nut_spacing + (saddle_spacing - nut_spacing)*(1 - 2^(-f/12))) - 2}", 0],
           ["${scale*(1 - 0.55*2^(-(f - 1)/12) - 0.45*2^(-f/12))}",
            "${(s - 3.5)*(nut_spacing + (saddle_spacing - nut_spacing)*(1 - 2^(-f/12))) + 2}", 0]]
        - [["${scale*(1 - 2^(-f/12)) - 1.5}",
            "${(s - 3.5)*(nut_spacing + (saddle_spacing - nut_spacing)*(1 - 2^(-f/12))) - 2}", 0],
           ["${scale*(1 - 2^(-f/12)) - 1.5}",
            "${(s - 3.5)*(nut_spacing + (saddle_spacing - nut_spacing)*(1 - 2^(-f/12))) + 2}", 0]]
  # ---- neck -----------------------------------------------------------------------------------
  # The back of the neck, nut to body (x = 10..320 mm), the middle 120 deg of the half ellipse:
  # where the thumb rests while playing, and the palm while holding. u runs across the neck from
  # the treble to the bass side, v along +x (so region t selects a stretch along the neck).
  # Normal out of the neck (down at the middle).
  - name: neck.back
    degree: [3, 1]
    control_points:
      - [[10, -22.65, -13.55], [320, -26.78, -15.1]]
      - [[10, -12.58, -23.62], [320, -14.88, -27.23]]
      - [[10, 12.58, -23.62], [320, 14.88, -27.23]]
      - [[10, 22.65, -13.55], [320, 26.78, -15.1]]
  # The upper flanks of the neck's back (the remaining 30 deg each side, up to the fretboard).
  - name: neck.side.treble
    degree: [3, 1]
    control_points:
      - [[10, -26.15, -6], [320, -30.92, -6]]
      - [[10, -26.15, -8.65], [320, -30.92, -9.19]]
      - [[10, -24.95, -11.25], [320, -29.49, -12.33]]
      - [[10, -22.65, -13.55], [320, -26.78, -15.1]]
  - name: neck.side.bass
    degree: [3, 1]
    control_points:
      - [[10, 22.65, -13.55], [320, 26.78, -15.1]]
      - [[10, 24.95, -11.25], [320, 29.49, -12.33]]
      - [[10, 26.15, -8.65], [320, 30.92, -9.19]]
      - [[10, 26.15, -6], [320, 30.92, -6]]
  # The fretboard's side faces (z = -6..0, x = 0..320 mm), normals -y (treble) and +y (bass);
  # u along +x.
  - name: fretboard.edge.treble
    degree: [1, 1]
    control_points:
      - [[0, -26, -6], [0, -26, 0]]
      - [[320, -30.92, -6], [320, -30.92, 0]]
  - name: fretboard.edge.bass
    degree: [1, 1]
    control_points:
      - [[0, 26, 0], [0, 26, -6]]
      - [[320, 30.92, 0], [320, 30.92, -6]]
  # The whole fretboard top, nut to x = 440 mm. Normal +z.
  - name: fretboard
    degree: [1, 1]
    control_points:
      - [[0, -26, 0], [0, 26, 0]]
      - [[440, -32.77, 0], [440, 32.77, 0]]
  # ---- frets and strings (not collision geometry, see the top) ------------------------------
  # fret<n>: the crown of fret n, 2 mm along x, across the fretboard less 1 mm a side, at z = 1.2.
  - for: {n: [1, 19]}
    item:
      name: fret${n}
      degree: [1, 1]
      control_points:
        - [["${scale*(1 - 2^(-n/12)) - 1}", "${-25 - 5*scale*(1 - 2^(-n/12))/325}", 1.2],
           ["${scale*(1 - 2^(-n/12)) - 1}", "${25 + 5*scale*(1 - 2^(-n/12))/325}", 1.2]]
        - [["${scale*(1 - 2^(-n/12)) + 1}", "${-25 - 5*scale*(1 - 2^(-n/12))/325}", 1.2],
           ["${scale*(1 - 2^(-n/12)) + 1}", "${25 + 5*scale*(1 - 2^(-n/12))/325}", 1.2]]
  # string<s>: the top of string s, a 1 mm-wide ribbon from the nut to the saddle. Normal +z.
  - for: {s: [1, 6]}
    item:
      name: string${s}
      degree: [1, 1]
      control_points:
        - [[0, "${(s - 3.5)*nut_spacing - 0.5}", 1.7], [0, "${(s - 3.5)*nut_spacing + 0.5}", 1.7]]
        - [["${scale}", "${(s - 3.5)*saddle_spacing - 0.5}", 7], ["${scale}", "${(s - 3.5)*saddle_spacing + 0.5}", 7]]
  # ---- tuning keys ----------------------------------------------------------------------------
  # key<k>.top / key<k>.bottom: the two flats of the button of tuner k (for string k), 8 x 10 mm
  # of its 14 x 18 mm faces at z = -7.5 (normal +z) and z = -12.5 (normal -z).
  - for: {k: [1, 6]}
    item:
      name: key${k}.top
      degree: [1, 1]
      control_points:
        - [["${-60 - 35*(abs(k - 3.5) - 0.5) - 4}", "${58.5*(k - 3.5)/abs(k - 3.5) - 5}", -7.5],
           ["${-60 - 35*(abs(k - 3.5) - 0.5) - 4}", "${58.5*(k - 3.5)/abs(k - 3.5) + 5}", -7.5]]
        - [["${-60 - 35*(abs(k - 3.5) - 0.5) + 4}", "${58.5*(k - 3.5)/abs(k - 3.5) - 5}", -7.5],
           ["${-60 - 35*(abs(k - 3.5) - 0.5) + 4}", "${58.5*(k - 3.5)/abs(k - 3.5) + 5}", -7.5]]
  - for: {k: [1, 6]}
    item:
      name: key${k}.bottom
      degree: [1, 1]
      control_points:
        - [["${-60 - 35*(abs(k - 3.5) - 0.5) - 4}", "${58.5*(k - 3.5)/abs(k - 3.5) + 5}", -12.5],
           ["${-60 - 35*(abs(k - 3.5) - 0.5) - 4}", "${58.5*(k - 3.5)/abs(k - 3.5) - 5}", -12.5]]
        - [["${-60 - 35*(abs(k - 3.5) - 0.5) + 4}", "${58.5*(k - 3.5)/abs(k - 3.5) + 5}", -12.5],
           ["${-60 - 35*(abs(k - 3.5) - 0.5) + 4}", "${58.5*(k - 3.5)/abs(k - 3.5) - 5}", -12.5]]
  # ---- body -----------------------------------------------------------------------------------
  # The rim (side) of the upper bout on either side of the neck, 105-155 deg (bass) and
  # 205-255 deg (treble) about the upper bout's centre, z = -96..-11 mm; cubic arcs, u
  # counter-clockwise, v up. Normal out of the body.
  - name: body.upper_bout.bass
    degree: [3, 1]
    control_points:
      - [[433.77, 135.23, -96], [433.77, 135.23, -11]]
      - [[393.79, 124.52, -96], [393.79, 124.52, -11]]
      - [[360.61, 96.67, -96], [360.61, 96.67, -11]]
      - [[343.12, 59.17, -96], [343.12, 59.17, -11]]
  - name: body.upper_bout.treble
    degree: [3, 1]
    control_points:
      - [[343.12, -59.17, -96], [343.12, -59.17, -11]]
      - [[360.61, -96.67, -96], [360.61, -96.67, -11]]
      - [[393.79, -124.52, -96], [393.79, -124.52, -11]]
      - [[433.77, -135.23, -96], [433.77, -135.23, -11]]
collision:
  - {mesh: meshes/guitar_neck.off}   # neck with fretboard, and the fretboard over the body
  - {box: [184, 75, 20], pose: {position: [-98, 0, -10]}}           # headstock
  - {box: [6, 52, 2.5], pose: {position: [-3, 0, 1.25]}}            # nut
  - {cylinder: {radius: 140, length: 95}, pose: {position: [470, 0, -53.5]}}   # upper bout
  - {cylinder: {radius: 185, length: 95}, pose: {position: [630, 0, -53.5]}}   # lower bout
  - {box: [28, 180, 9], pose: {position: [654, 0, -1.5]}}           # bridge
  - {box: [3, 78, 4], pose: {position: [650, 0, 5]}}                # saddle
  - for: {k: [1, 6]}                                                 # tuner shafts, along y
    item: {cylinder: {radius: 3, length: 12},
           pose: {position: ["${-60 - 35*(abs(k - 3.5) - 0.5)}", "${43.5*(k - 3.5)/abs(k - 3.5)}", -10],
                  rpy: [90, 0, 0]}}
  - for: {k: [1, 6]}                                                 # tuner buttons
    item: {box: [14, 18, 5],
           pose: {position: ["${-60 - 35*(abs(k - 3.5) - 0.5)}", "${58.5*(k - 3.5)/abs(k - 3.5)}", -10]}}
