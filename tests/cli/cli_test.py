#!/usr/bin/env python3
"""End-to-end tests of the taskgrasp CLI's solve verb: exit statuses, grasp.json against its
schema (grammar/schema/grasp.schema.json), determinism, and no artefacts on bad input.

Usage: cli_test.py TASKGRASP_BINARY SOURCE_DIR
"""
import hashlib
import json
import math
import os
import pathlib
import shutil
import subprocess
import tempfile

import jsonschema

from harness import check, exe, finish, root, run_verb, same_run, two_checkouts

schema = json.loads((root / "grammar/schema/grasp.schema.json").read_text())
quality_schema = json.loads((root / "grammar/schema/quality.schema.json").read_text())


def solve(spec, out, *extra):
    return run_verb("solve", spec, out, *extra)


with tempfile.TemporaryDirectory() as tmp:
    tmp = pathlib.Path(tmp)
    # Feasible: exit 0, schema-valid, every contact closed, a certificate named.
    r = solve("examples/default.yaml", tmp / "a")
    check(r.returncode == 0, f"default example exits 0 (got {r.returncode}: {r.stderr})")
    g = json.loads((tmp / "a/grasp.json").read_text())
    jsonschema.validate(g, schema)
    check(g["status"] == "feasible", "default example is feasible")
    check(all(c["gap"] < 1e-8 for c in g["contacts"]), "contact gaps below 1e-8 mm")
    check(g["certificate"]["kind"] != "none", "a certificate is named")
    check(set(g["joints"]) >= {"index.mcp.flexion", "thumb.base"}, "joints by name")
    # Deterministic: the same run twice writes the same bytes; only timings.json differs.
    solve("examples/default.yaml", tmp / "b")
    for n in ("grasp.json", "manifest.json"):
        check((tmp / "a" / n).read_bytes() == (tmp / "b" / n).read_bytes(), f"two runs with the same seed write the same {n}")
    check("seconds" not in g["stats"], "no time in grasp.json")
    t = json.loads((tmp / "a/timings.json").read_text())
    check([s["stage"] for s in t["stages"]] == ["solve"] and t["stages"][0]["solver_seconds"] >= 0,
          f"timings.json has the solve stage's times ({t})")
    check(not (tmp / "a/quality.json").exists(), "solve runs the solve stage only")
    # The quality stage (run): the task's criteria at the grasp (thesis ch.4). Two hard fingers
    # hold no torque about the line through them, so the pinch has no force closure, and the
    # object spins about that line with the joints still: both indices 0, each saying why.
    r = run_verb("run", "examples/default.yaml", tmp / "qa")
    run_verb("run", "examples/default.yaml", tmp / "qb")
    check((tmp / "qa/quality.json").read_bytes() == (tmp / "qb/quality.json").read_bytes(), "two runs write the same quality.json")
    q = json.loads((tmp / "qa/quality.json").read_text())
    jsonschema.validate(q, quality_schema)
    m = json.loads((tmp / "qa/manifest.json").read_text())
    check([(s["stage"], s["status"], s["inputs"], s["outputs"]) for s in m["stages"]] ==
          [("compile", "ok", [], ["system.eqs", "system.canonical.eqs", "planner.yaml", "summary.json"]), ("solve", "ok", [], ["grasp.json"]),
           ("quality", "ok", ["grasp.json"], ["quality.json"])], f"the manifest's stages ({m['stages']})")
    check([(c["index"], c["value"], c["reason"], c["meets_threshold"]) for c in q["criteria"]] ==
          [("force_closure", 0.0, "the primitive wrenches span 5 of 6 dimensions (no force closure)", True),
           ("manipulability", 0.0, "the object can move with the joints still (the contacts do not hold it)", True)],
          f"the pinch's indices ({q['criteria']})")
    check(q["criteria"][0]["parameters"] == {"cone_generators": 8, "mu": 1.0} and q["accepted"] and q["value"] == 0.0,
          f"force closure with the spec's cone, accepted at threshold 0 ({q})")
    check("quality: at the solved grasp: force_closure 0, manipulability 0; accepted, value 0" in r.stdout, f"the quality line ({r.stdout})")
    # The planar hand's three fingertips on the circles (thesis Figs. 4.7-4.9): a planar grasp,
    # its wrenches (fx, fy, torque) in 3 dimensions, with force closure.
    r = run_verb("run", "specs/tasks/planar/circles.yaml", tmp / "circles")
    q = json.loads((tmp / "circles/quality.json").read_text())
    jsonschema.validate(q, quality_schema)
    check(r.returncode == 0 and q["wrench_frame"]["dims"] == 3 and q["wrench_frame"]["plane_normal"] == [0.0, 0.0, 1.0],
          f"the circles grasp is planar ({r.stderr} {q['wrench_frame']})")
    fc = q["criteria"][0]
    check(fc["index"] == "force_closure" and 0 < fc["value"] <= math.sqrt(2) and fc["reason"] == "", f"the circles grasp has force closure ({fc})")
    check(q["accepted"] == all(c["meets_threshold"] for c in q["criteria"]), "accepted when every threshold is met")
    # A grasp below a threshold: exit 4 (nothing is claimed of the task: another grasp may meet
    # it), the manifest's status "rejected", quality.json beside grasp.json saying which.
    strict = (root / "examples/default.yaml").read_text().replace("../specs/", str(root / "specs") + "/")
    (tmp / "strict.yaml").write_text(strict.replace("{index: manipulability, threshold: 0,", "{index: manipulability, threshold: 0.5,"))
    r = run_verb("run", tmp / "strict.yaml", tmp / "strict")
    q = json.loads((tmp / "strict/quality.json").read_text())
    m = json.loads((tmp / "strict/manifest.json").read_text())
    check(r.returncode == 4 and m["stages"][-1]["stage"] == "quality" and m["stages"][-1]["status"] == "rejected"
          and not q["accepted"] and q["value"] is None and not q["criteria"][1]["meets_threshold"]
          and "manipulability 0 (below its threshold 0.5); not accepted" in r.stderr,
          f"a grasp below its threshold: exit 4, rejected ({r.returncode}: {r.stderr.strip()} {m['stages'][-1]})")
    # What no grasp of the task can give is refused before any stage, by validate as by run, at
    # the criterion: a hull index on a contact without a normal (a probe's point fingertip on the
    # scalpel's end line was an internal error after the solve), the planar cone on the SA hand,
    # a threshold above the index's largest value.
    pinch = strict.replace("{index: manipulability, threshold: 0.5,", "{index: manipulability, threshold: 0,")
    for label, text, why in (
            ("no_normal", "kind: task\nname: t\nhand: hands/planar2.yaml\nobject: objects/scalpel.yaml\ncontacts:\n"
             "  - {hand: f1.tip, object: handle.end}\n  - {hand: f2.tip, object: handle.left}\n"
             "quality:\n  criteria:\n    - {index: isotropy}\n    - {index: grasp_volume}\n",
             "no_normal.yaml:11:7: error: grasp_volume needs each contact's normal, and contact f1.tip~handle.end has none (neither of its patches is a surface)"),
            ("planar_cone", pinch.replace("cone_generators: 8", "cone_generators: 2"),
             "error: cone_generators 2 is the planar cone, and no grasp of this task is planar"),
            ("unreachable_threshold", pinch.replace("{index: manipulability, threshold: 0,", "{index: manipulability, threshold: 2,"),
             "error: threshold 2 can never be met: manipulability is at most 1")):
        (tmp / f"{label}.yaml").write_text(text)
        for verb in ("validate", "run"):
            args = [exe, "-I", str(root / "specs"), verb, str(tmp / f"{label}.yaml")] + (["-o", str(tmp / label)] if verb == "run" else [])
            r = subprocess.run(args, capture_output=True, text=True)
            check(r.returncode == 2 and why in r.stderr and not (tmp / label).exists(), f"{verb} {label}: exit 2 at the criterion ({r.returncode}: {r.stderr.strip()})")
    # A quality block without criteria runs nothing, and says so (a probe's `quality: {}` was
    # silent).
    (tmp / "empty_quality.yaml").write_text(pinch[:pinch.index("quality:")] + "quality: {combination: serial}\n" + pinch[pinch.index("stages:"):])
    r = subprocess.run([exe, "validate", str(tmp / "empty_quality.yaml")], capture_output=True, text=True)
    check(r.returncode == 0 and "warning: the quality block has no criteria: no quality stage runs" in r.stderr,
          f"an empty quality block warns ({r.returncode}: {r.stderr.strip()})")
    # A task without criteria has no quality stage.
    plain = (root / "examples/default.yaml").read_text().replace("../specs/", str(root / "specs") + "/")
    plain = plain[:plain.index("quality:")] + plain[plain.index("stages:"):]
    (tmp / "plain.yaml").write_text(plain)
    r = run_verb("run", tmp / "plain.yaml", tmp / "plain")
    check(r.returncode == 0 and not (tmp / "plain/quality.json").exists() and "quality" not in r.stdout,
          f"no quality.json without criteria ({r.stdout})")
    # --force replaces the run as written, never a change made to it since.
    grasp = tmp / "a/grasp.json"
    grasp.write_text(grasp.read_text().replace('"feasible"', '"edited"', 1))
    r = solve("examples/default.yaml", tmp / "a")
    check(r.returncode == 2 and "holds grasp.json changed since taskgrasp wrote it" in r.stderr,
          f"--force refuses to replace an edited artefact (got {r.returncode}: {r.stderr.strip()})")
    check('"edited"' in grasp.read_text(), "and the edit is still there")
    grasp.unlink()
    r = solve("examples/default.yaml", tmp / "a")
    check(r.returncode == 0, f"with the edited file moved away, --force replaces the run (got {r.returncode}: {r.stderr.strip()})")
    # The manifest too: it seals its own text (manifest_sha256), so an edit to it is an edit.
    manifest = tmp / "a/manifest.json"
    text = manifest.read_text()
    digest = json.loads(text)["manifest_sha256"]
    check(hashlib.sha256(text.replace(digest, "0" * 64).encode()).hexdigest() == digest, "manifest_sha256 is the digest of the manifest, zeroed")
    manifest.write_text(text.replace('"seed": null', '"seed": 5', 1))
    r = solve("examples/default.yaml", tmp / "a")
    check(r.returncode == 2 and "holds manifest.json changed since taskgrasp wrote it" in r.stderr and '"seed": 5' in manifest.read_text(),
          f"--force refuses to replace an edited manifest (got {r.returncode}: {r.stderr.strip()})")
    manifest.write_text(text)
    r = solve("examples/default.yaml", tmp / "a")
    check(r.returncode == 0, f"restored, the manifest is replaced again ({r.returncode}: {r.stderr.strip()})")
    # root_attempts: 0 skips root sampling: the grasp is the tree search's.
    (tmp / "no_roots.yaml").write_text((root / "examples/default.yaml").read_text().replace("../specs/", str(root / "specs") + "/")
                                       .replace("solve: {sigma: 0.1, order: depth_first}", "solve: {sigma: 0.1, order: depth_first, root_attempts: 0}"))
    r = solve(tmp / "no_roots.yaml", tmp / "no_roots")
    nr = json.loads((tmp / "no_roots/grasp.json").read_text()) if (tmp / "no_roots/grasp.json").exists() else {}
    check(r.returncode == 0 and nr.get("status") == "feasible" and nr["stats"]["root_attempt"] == -1 and "branch and prune" in r.stdout + r.stderr,
          f"root_attempts: 0 goes to the tree search ({r.returncode}: {r.stdout.strip()} {r.stderr.strip()})")
    # One and two threads: the same grasp.
    solve("examples/default.yaml", tmp / "c", "--threads", "1")
    k = json.loads((tmp / "c/grasp.json").read_text())
    check(k["joints"] == g["joints"], "1 and 2 threads give the same joints")
    # Infeasible: exit 3, status infeasible, a proof.
    for ex in sorted((root / "examples/infeasible").glob("*.yaml")):
        r = solve(ex.relative_to(root), tmp / "inf")
        check(r.returncode == 3, f"{ex.name} exits 3 (got {r.returncode}: {r.stderr.strip()})")
        d = json.loads((tmp / "inf/grasp.json").read_text())
        jsonschema.validate(d, schema)
        check(d["status"] == "infeasible" and d["certificate"]["kind"] == "proof-of-infeasibility",
              f"{ex.name} is proven infeasible")
    # A limit is a limit: exit 4, never "infeasible".
    r = solve("tests/cli/hard_scalpel.yaml", tmp / "lim", "--max-boxes", "2")
    check(r.returncode == 4, f"box limit exits 4 (got {r.returncode})")
    d = json.loads((tmp / "lim/grasp.json").read_text())
    check(d["status"] == "limit" and d["certificate"]["kind"] == "none", "box limit reports status limit")
    # interference: refuse. The guitar chord is found clear of the hand's collision geometry after
    # some refusals (the shipped task, which reports, keeps an overlapping grasp); the scalpel
    # pinch has only overlapping grasps, so the search ends at a limit that counts them.
    r = solve("examples/guitar_playing_clear.yaml", tmp / "clear")
    check(r.returncode == 0, f"guitar_playing_clear exits 0 (got {r.returncode}: {r.stderr.strip()})")
    d = json.loads((tmp / "clear/grasp.json").read_text())
    jsonschema.validate(d, schema)
    check(d["interference"]["checked"] and d["interference"]["pairs"] == [], "a refusing solve's grasp has no overlaps")
    check(d["stats"]["refused"] > 0, f"overlapping grasps were refused first ({d['stats'].get('refused')})")
    check(d["interference"]["rule"] == "refuse", "grasp.json says the rule it ran with")
    check("overlapping grasp" in r.stderr + r.stdout, "the solve line says grasps were refused")
    solve("specs/tasks/guitar/playing.yaml", tmp / "kept")
    d = json.loads((tmp / "kept/grasp.json").read_text())
    check(d["interference"]["pairs"] != [] and "refused" not in d["stats"] and d["interference"]["rule"] == "report",
          "the reporting task keeps an overlapping grasp")
    r = solve("tests/cli/refuse_scalpel.yaml", tmp / "refused", "--max-time", "1")
    check(r.returncode == 4, f"a search whose every grasp is refused exits 4 (got {r.returncode}: {r.stderr.strip()})")
    d = json.loads((tmp / "refused/grasp.json").read_text())
    jsonschema.validate(d, schema)
    check(d["status"] == "limit" and "were refused: the hand's collision geometry overlapped (first: hand:" in d["certificate"]["detail"],
          f"the limit says why: {d['certificate']['detail']}")
    check("grasps satisfied the equations but were refused" in r.stderr, f"and so does the message: {r.stderr.strip()}")
    # Errors name the file as the user would: relative to the working directory when it lies
    # under it (the loader resolves every path to an absolute one), else absolute.
    bad = "tests/bad_input/unknown_reach_rule.yaml"
    r = subprocess.run([exe, "validate", bad], capture_output=True, text=True, cwd=root)
    check(r.returncode == 2 and r.stderr.startswith(bad + ":8:18: error: unknown reach rule"), f"a relative location under the cwd ({r.stderr.strip()})")
    r = subprocess.run([exe, "validate", str(root / bad)], capture_output=True, text=True, cwd=tmp)
    check(r.returncode == 2 and r.stderr.startswith(str(root.resolve() / bad) + ":8:18: error:"), f"an absolute one outside it ({r.stderr.strip()})")
    # Warnings raised before an error are printed with it, as a compiler prints both.
    both = tmp / "warn_and_error.yaml"
    both.write_text("kind: task\nname: t\nunits: {length: mm, angle: deg}\n"
                    f"hand: {root}/specs/hands/sah.yaml\nobject: {root}/specs/objects/can.yaml\n"
                    "contacts:\n  - {hand: index.tip, object: side.q1}\n"
                    f"arm: {root}/specs/arms/tx90.yaml\nscene: {root}/specs/scenes/can_on_table.yaml\n"
                    "stages:\n  plan: {start: {hand: {index.dip: 10}}, goal: {retreat: -5}}\n")
    for verb in ("validate", "run"):
        args = [exe, verb, str(both)] + (["-o", str(tmp / "both")] if verb == "run" else [])
        r = subprocess.run(args, capture_output=True, text=True)
        lines = r.stderr.splitlines()
        check(r.returncode == 2 and len(lines) == 2 and lines[0].endswith("warning: index.dip follows index.pip (a coupling of hand 'sah'); the value written here is ignored")
              and "error: plan.goal.retreat must not be negative" in lines[1] and not (tmp / "both").exists(),
              f"{verb} prints the warning before the error ({r.returncode}: {r.stderr.strip()})")
    # Warnings and errors together in the order of the file (the warnings once came first, so a
    # warning at line 11 was read before an error at line 7).
    (tmp / "in_order.yaml").write_text(both.read_text().replace("object: side.q1}", "object: side.q1, region: {s: [0.8, 0.2]}}"))
    r = subprocess.run([exe, "validate", str(tmp / "in_order.yaml")], capture_output=True, text=True)
    kinds = [l.split(": ")[1] + " " + l.split(":")[1] for l in r.stderr.splitlines()]
    check(r.returncode == 2 and kinds == ["error 7", "warning 11", "error 11"], f"warnings among the errors, in the file's order ({r.stderr.strip()})")
    # Bad input: exit 2, file:line:col, no output directory.
    bad = tmp / "bad.yaml"
    bad.write_text("kind: task\nname: x\nhand: nowhere.yaml\n")
    r = subprocess.run([exe, "solve", str(bad), "-o", str(tmp / "nothing")], capture_output=True, text=True)
    check(r.returncode == 2, f"bad input exits 2 (got {r.returncode})")
    check("bad.yaml:3:" in r.stderr, f"bad input names file:line:col ({r.stderr.strip()})")
    check(not (tmp / "nothing").exists(), "no artefacts on bad input")

    # Two checkouts in different places write the same run directory: the files an artefact
    # names (the spec, the arm's URDF) are relative to the run directory, not absolute.
    a, b = two_checkouts(tmp / "co", "examples/default.yaml", "run")
    same_run(a, b, "run examples/default.yaml")
    manifest = json.loads((a / "manifest.json").read_text())
    check(manifest["spec"] == "../../examples/default.yaml", f"the manifest names the spec from the run ({manifest['spec']})")
    # -I before or after the verb, one directory per -I.
    own = tmp / "own_task.yaml"
    own.write_text((root / "examples/default.yaml").read_text().replace("../specs/", ""))  # hands/sah.yaml, via -I
    for args in (["-I", str(root / "specs"), "validate", str(own)], ["validate", "-I", str(root / "specs"), str(own)]):
        r = subprocess.run([exe, *args], capture_output=True, text=True)
        check(r.returncode == 0 and "ok (task)" in r.stdout, f"{args[:2]}: the spec is found ({r.returncode}: {r.stderr.strip()})")
    # Every verb reports every error of a spec, not just the first, in the order of the file.
    two = tmp / "two_errors.yaml"
    two.write_text((root / "examples/default.yaml").read_text().replace("../specs/", str(root / "specs") + "/")
                   .replace("object: handle.right", "object: handle.rigth").replace("order: depth_first", "order: deep"))
    for verb in (["validate", str(two)], ["compile", str(two), "-o", str(tmp / "two")]):
        r = subprocess.run([exe, *verb], capture_output=True, text=True)
        lines = [l for l in r.stderr.splitlines() if ": error: " in l]
        check(r.returncode == 2 and len(lines) == 2 and "handle.rigth" in lines[0] and "'deep'" in lines[1],
              f"{verb[0]}: both errors, in order ({r.returncode}: {r.stderr.strip()})")
    check(not (tmp / "two").exists(), "no artefacts for a spec with errors")
    # A trailing separator on -o is the same directory (shells complete directories with one).
    r = run_verb("compile", "examples/default.yaml", str(tmp / "slash") + "/")
    check(r.returncode == 0 and (tmp / "slash/system.eqs").exists(), f"-o DIR/ exits 0 and writes DIR ({r.stderr})")

    # validate passing means run will not reject the spec: a mesh that cannot be read, or a
    # plan block's posture set of another hand, are found by validate too.
    (tmp / "bad.off").write_text("garbage\n")
    (tmp / "meshobj.yaml").write_text("kind: object\nname: m\nunits: {length: mm, angle: deg}\npatches:\n"
                                      "  - {name: top, degree: [0, 0], control_points: [[[0, 0, 0]]]}\n"
                                      "collision:\n  - {mesh: bad.off}\n")
    r = subprocess.run([exe, "validate", str(tmp / "meshobj.yaml")], capture_output=True, text=True)
    check(r.returncode == 2 and "meshobj.yaml:7:" in r.stderr and "cannot read mesh" in r.stderr,
          f"validate reads the collision meshes ({r.returncode}: {r.stderr.strip()})")
    # A mistake inside an OFF file: at its line and column there, included from the `mesh:` value.
    r = subprocess.run([exe, "validate", "tests/fixtures/bad_mesh/object.yaml"], capture_output=True, text=True, cwd=root)
    check(r.returncode == 2 and r.stderr.splitlines()[:2] == ["tests/fixtures/bad_mesh/bad_face.off:11:7: error: mesh 'tests/fixtures/bad_mesh/bad_face.off': "
                                                              "face 3 names vertex '4', but the vertices are numbered 0 to 3",
                                                              "  included from tests/fixtures/bad_mesh/object.yaml:7:12"],
          f"an OFF file's mistake is told at its line ({r.returncode}: {r.stderr.strip()})")
    (tmp / "glove.csv").write_text("index.flexion,thumb.bend\n0,0\n10,20\n")
    box = (root / "specs/tasks/approach/can_in_box.yaml").read_text()
    box = box.replace("hand: hands/sah.yaml", f"hand: {root}/specs/hands/sah.yaml").replace("object: objects/can.yaml", f"object: {root}/specs/objects/can.yaml")
    box = box.replace("arm: arms/tx90.yaml", f"arm: {root}/specs/arms/tx90.yaml").replace("scene: scenes/can_in_box.yaml", f"scene: {root}/specs/scenes/can_in_box.yaml")
    check("  plan:\n" in box, "can_in_box has a plan block")
    (tmp / "glove_task.yaml").write_text(box.replace("  plan:\n", "  plan:\n    postures: glove.csv\n", 1))
    r = subprocess.run([exe, "validate", str(tmp / "glove_task.yaml")], capture_output=True, text=True)
    check(r.returncode == 2 and "glove.csv:1:" in r.stderr, f"validate reads the plan block's posture set ({r.returncode}: {r.stderr.strip()})")
    # A misspelt verb is named, with a hint; --threads has a bound; an artefact is not a spec.
    r = subprocess.run([exe, "valdate", "x.yaml"], capture_output=True, text=True)
    check(r.returncode == 2 and "unknown command 'valdate' (did you mean 'validate'?)" in r.stderr, f"a misspelt verb ({r.stderr.strip()})")
    r = solve("examples/default.yaml", tmp / "threads", "--threads", "5000")
    check(r.returncode == 2 and not (tmp / "threads").exists(), f"--threads 5000 is refused ({r.returncode}: {r.stderr.strip()})")
    run_verb("compile", "examples/default.yaml", tmp / "compiled")
    r = subprocess.run([exe, "diff", str(tmp / "compiled/planner.yaml"), str(tmp / "compiled/planner.yaml")], capture_output=True, text=True)
    check(r.returncode == 2 and "is a planner.yaml artefact, not a spec" in r.stderr, f"diff of two artefacts says why ({r.stderr.strip()})")
    r = subprocess.run([exe, "diff", str(root / "specs/objects/can.yaml"), str(root / "specs/objects/can.yaml")], capture_output=True, text=True)
    check(r.returncode == 2 and "can.yaml is an object (diff two tasks that use it)" in r.stderr, f"diff of two objects says why ({r.stderr.strip()})")
    # A task's name may be any text: the .eqs header and planner.yaml quote it (and escape '"' and
    # '\\'), the .eqs parser reads it back, and diff names it quoted.
    name = 'my "task": v2 # draft \\ x'
    default = (root / "examples/default.yaml").read_text().replace("../specs/", str(root / "specs") + "/")
    (tmp / "named.yaml").write_text(default.replace("name: default", "name: " + json.dumps(name), 1))
    run_verb("compile", tmp / "named.yaml", tmp / "named")
    eqs = (tmp / "named/system.eqs").read_text().splitlines()
    check(eqs[3] == 'task "my \\"task\\": v2 # draft \\\\ x"', f"the .eqs header quotes the task name ({eqs[3]})")
    planner_task = [l for l in (tmp / "named/planner.yaml").read_text().splitlines() if l.startswith("task: ")][0]
    check(json.loads(planner_task[len("task: "):]) == name, f"planner.yaml quotes the task name ({planner_task})")
    (tmp / "renamed.eqs").write_text("\n".join(eqs[:3] + ["task plain.name"] + eqs[4:]) + "\n")
    r = subprocess.run([exe, "diff", str(tmp / "named/system.eqs"), str(tmp / "renamed.eqs")], capture_output=True, text=True)
    check(r.returncode == 1 and r.stdout.splitlines()[0] == '~ task: "my \\"task\\": v2 # draft \\\\ x" -> plain.name',
          f"the .eqs parser reads a quoted name back, and diff quotes it ({r.returncode}: {r.stdout[:300]})")
    # A system.eqs edited by hand: validate reads it as diff does, a damaged line an error at its
    # column (it once passed as equal), and a renamed copy is still an equation file.
    r = subprocess.run([exe, "validate", str(tmp / "named/system.eqs")], capture_output=True, text=True)
    check(r.returncode == 0 and r.stdout.startswith(str(tmp / "named/system.eqs") + ": ok (equation system: "),
          f"validate reads an .eqs file ({r.returncode}: {r.stdout.strip()} {r.stderr.strip()})")
    damaged = eqs[:6] + [eqs[6] + " garbage"] + eqs[7:]
    (tmp / "damaged.txt").write_text("\n".join(damaged) + "\n")
    for verb in (["validate"], ["diff", str(tmp / "named/system.eqs")]):
        r = subprocess.run([exe, *verb, str(tmp / "damaged.txt")], capture_output=True, text=True)
        check(r.returncode == 2 and r.stderr.startswith(f"{tmp / 'damaged.txt'}:7:{len(eqs[6]) + 2}: error: unexpected text at end of line"),
              f"{verb[0]} refuses text after a line's end ({r.returncode}: {r.stderr.strip()})")
    # The same hand from URDF (metres) differs from the YAML one (millimetres) by rounding
    # only: diff says so exactly, and --tolerance 1e-12 calls them equal.
    (tmp / "d_urdf.yaml").write_text((root / "examples/default.yaml").read_text().replace("../specs/", str(root / "specs") + "/")
                                     .replace("hands/sah.yaml", "hands/sah_urdf.yaml"))
    (tmp / "d_yaml.yaml").write_text((root / "examples/default.yaml").read_text().replace("../specs/", str(root / "specs") + "/"))
    r = subprocess.run([exe, "diff", str(tmp / "d_yaml.yaml"), str(tmp / "d_urdf.yaml")], capture_output=True, text=True)
    r_tol = subprocess.run([exe, "diff", "--tolerance", "1e-12", str(tmp / "d_yaml.yaml"), str(tmp / "d_urdf.yaml")], capture_output=True, text=True)
    # Its collision geometry differs in form (each capsule a cylinder and two spheres), which
    # diff reports: the same solids, written otherwise, in planner.yaml's hand block only.
    tol_lines = r_tol.stdout.splitlines()
    check(r.returncode == 1 and r_tol.returncode == 1 and
          all(l[2:].startswith("planner.yaml (hand):") for l in tol_lines[:-1]) and "cylinder_mm" in r_tol.stdout,
          f"a URDF hand is the YAML hand within 1e-12 but for the form of its collision solids ({r.returncode}, {r_tol.returncode}: {r_tol.stdout[:300]})")
    # The object's collision geometry decides grasp.json's interference (and what refuse
    # accepts): a changed shape is a difference.
    (tmp / "d_fat.yaml").write_text((tmp / "d_yaml.yaml").read_text().replace(
        "object: " + str(root / "specs") + "/objects/scalpel.yaml",
        "object: {use: " + str(root / "specs") + "/objects/scalpel.yaml, override: {collision: [{box: ['10 mm', '10 mm', '10 mm']}]}}"))
    r = subprocess.run([exe, "diff", str(tmp / "d_yaml.yaml"), str(tmp / "d_fat.yaml")], capture_output=True, text=True)
    check(r.returncode == 1 and "planner.yaml (object)" in r.stdout and "box" in r.stdout,
          f"diff sees the object's collision geometry ({r.returncode}: {r.stdout[:300]})")
    # An arm alone: the meshes its URDF names are read too.
    arm = tmp / "arm"
    shutil.copytree(root / "specs/arms", arm)
    (arm / "meshes/tx90/link_3.off").write_text("garbage\n")
    r = subprocess.run([exe, "validate", str(arm / "tx90.yaml")], capture_output=True, text=True)
    check(r.returncode == 2 and "tx90.urdf:" in r.stderr and "cannot read mesh" in r.stderr, f"validate reads an arm's meshes ({r.returncode}: {r.stderr.strip()})")
    # diff sees what changes a run: the solve block (each key a line), and the same contacts
    # listed the other way round (the search follows the order).
    base = (root / "examples/default.yaml").read_text().replace("../specs/", str(root / "specs") + "/")
    (tmp / "d0.yaml").write_text(base)
    (tmp / "d1.yaml").write_text(base.replace("solve: {sigma: 0.1, order: depth_first}", "solve: {sigma: 5, order: depth_first}"))
    contacts = "  - {hand: index.tip, object: handle.left}\n  - {hand: thumb.tip, object: handle.right}\n"
    check(contacts in base, "the default example lists its two contacts")
    swapped = "".join(reversed(contacts.splitlines(keepends=True)))
    (tmp / "d2.yaml").write_text(base.replace(contacts, swapped))
    r = subprocess.run([exe, "diff", str(tmp / "d0.yaml"), str(tmp / "d1.yaml")], capture_output=True, text=True)
    check(r.returncode == 1 and r.stdout.splitlines()[:2] == ["- planner.yaml (solve):   sigma: 0.1", "+ planner.yaml (solve):   sigma: 5"],
          f"diff reports the solve block's sigma ({r.returncode}: {r.stdout})")
    r = subprocess.run([exe, "diff", str(tmp / "d0.yaml"), str(tmp / "d2.yaml")], capture_output=True, text=True)
    check(r.returncode == 1 and r.stdout.startswith("~ order: "), f"diff reports contacts in another order ({r.returncode}: {r.stdout})")
    # Not UTF-8 (a probe found exit 70, an internal error): a Latin-1 name in a spec is
    # refused at it; a path that an artefact would name, before the run.
    (tmp / "latin1_name.yaml").write_bytes(base.encode().replace(b"\nname: default\n", b"\nname: def\xc3ault\n"))
    r = subprocess.run([exe, "compile", str(tmp / "latin1_name.yaml"), "-o", str(tmp / "nu")], capture_output=True)
    check(r.returncode == 2 and b"latin1_name.yaml:5:10: error: not UTF-8: byte 0xC3" in r.stderr and not (tmp / "nu").exists(),
          f"a name not UTF-8 is refused at it ({r.returncode}: {r.stderr})")
    latin = bytes(tmp) + b"/lat\xe9n"
    os.mkdir(latin)
    with open(latin + b"/t.yaml", "w") as f:
        f.write(base)
    r = subprocess.run([exe, "run", latin + b"/t.yaml", "-o", str(tmp / "nu2")], capture_output=True)
    check(r.returncode == 2 and b"lat\\xE9n/t.yaml: this path is not UTF-8" in r.stderr and not (tmp / "nu2").exists(),
          f"a spec under a Latin-1 directory name is refused ({r.returncode}: {r.stderr})")
    # An unreadable spec or hand says why (as root, the check runs as nobody).
    ref = tmp / "ref"
    ref.mkdir()
    for n in ("hand.yaml", "object.yaml"):
        shutil.copy(root / "tests/bad_input/support" / n, ref / n)
    (ref / "task.yaml").write_text((root / "tests/bad_input/seed_too_large.yaml").read_text()
                                   .replace("support/", "").replace("4294967296", "7"))
    as_user = []
    if os.geteuid() == 0:
        as_user = ["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"]
        tmp.chmod(0o755)
        ref.chmod(0o755)
    r = subprocess.run(as_user + [exe, "validate", str(ref / "task.yaml")], capture_output=True, text=True)
    check(r.returncode == 0, f"the readable task validates ({r.returncode}: {r.stderr})")
    (ref / "hand.yaml").chmod(0)
    r = subprocess.run(as_user + [exe, "validate", str(ref / "task.yaml")], capture_output=True, text=True)
    check(r.returncode == 2 and f"task.yaml:3:7: error: cannot read '{ref / 'hand.yaml'}': Permission denied" in r.stderr,
          f"an unreadable hand: cannot read, and why ({r.returncode}: {r.stderr})")
    (ref / "task.yaml").chmod(0)
    r = subprocess.run(as_user + [exe, "validate", str(ref / "task.yaml")], capture_output=True, text=True)
    check(r.returncode == 2 and r.stderr == f"{ref / 'task.yaml'}: error: cannot read: Permission denied\n",
          f"an unreadable spec: cannot read, and why ({r.returncode}: {r.stderr})")
    tmp.chmod(0o700)
    # A pipe (validate <(cat spec)) and - (standard input) are read.
    rfd, wfd = os.pipe()
    os.write(wfd, base.encode())
    os.close(wfd)
    r = subprocess.run([exe, "validate", f"/dev/fd/{rfd}"], capture_output=True, text=True, pass_fds=(rfd,))
    os.close(rfd)
    check(r.returncode == 0 and r.stdout == f"/dev/fd/{rfd}: ok (task)\n", f"validate reads a pipe ({r.returncode}: {r.stderr})")
    r = subprocess.run([exe, "validate", "-"], input=base, capture_output=True, text=True)
    check(r.returncode == 0 and r.stdout == "-: ok (task)\n", f"validate - reads standard input ({r.returncode}: {r.stderr})")
    r = subprocess.run([exe, "compile", "-", "-o", str(tmp / "nu")], capture_output=True, text=True)
    check(r.returncode == 2 and "read by validate only" in r.stderr, f"compile - says validate alone reads stdin ({r.returncode}: {r.stderr})")
    # --max-boxes takes what the spec's max_boxes takes, with its words.
    r = solve("examples/default.yaml", tmp / "mb", "--max-boxes", "99999999999999999999")
    check(r.returncode == 2 and r.stderr.startswith("--max-boxes: must be a whole number of at most 1e9 in size, not '99999999999999999999'"),
          f"--max-boxes past 1e9 is refused ({r.returncode}: {r.stderr})")
    r = solve("examples/default.yaml", tmp / "mb", "--max-boxes", "2.5")
    check(r.returncode == 2 and r.stderr.startswith("--max-boxes: must be a whole number, not '2.5'"), f"--max-boxes 2.5 ({r.returncode}: {r.stderr})")
    r = solve("examples/default.yaml", tmp / "mb", "--max-boxes", "1e3")
    check(r.returncode == 0, f"--max-boxes 1e3 is 1000, as in a spec ({r.returncode}: {r.stderr})")
    # diff: a missing file first, not what kinds of file it compares.
    r = subprocess.run([exe, "diff", "nope.yaml", "a/system.eqs"], capture_output=True, text=True, cwd=tmp)
    check(r.returncode == 2 and r.stderr == "taskgrasp: error: nope.yaml: no such file\n", f"diff of a missing file ({r.returncode}: {r.stderr})")
    # An unknown option, or one of another verb, by name.
    r = subprocess.run([exe, "--bogus"], capture_output=True, text=True)
    check(r.returncode == 2 and r.stderr.startswith("taskgrasp: error: unknown option '--bogus'"), f"taskgrasp --bogus ({r.returncode}: {r.stderr})")
    r = subprocess.run([exe, "compile", "--seed", "3", str(root / "examples/default.yaml"), "-o", str(tmp / "cs")], capture_output=True, text=True)
    check(r.returncode == 2 and r.stderr.startswith("taskgrasp: error: compile takes no --seed (run, solve and plan take it)"),
          f"compile --seed ({r.returncode}: {r.stderr})")
    r = solve("examples/default.yaml", tmp / "cs", "--sed=3")
    check(r.returncode == 2 and "solve takes no --sed (did you mean '--seed'?)" in r.stderr, f"solve --sed ({r.returncode}: {r.stderr})")
    # Interrupted: SIGTERM, SIGINT, a closed terminal (SIGHUP), ^\ (SIGQUIT), a reader gone
    # (SIGPIPE) or `ulimit -f` (SIGXFSZ) during a solve leave no staging directory and no run.
    import resource, signal, time
    for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP, signal.SIGQUIT, signal.SIGPIPE, signal.SIGXFSZ):
        proc = subprocess.Popen([exe, "solve", str(root / "tests/cli/hard_scalpel.yaml"), "-o", str(tmp / "killed"), "--max-time", "60"],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_CORE, (0, 0)))  # SIGQUIT, SIGXFSZ dump core
        time.sleep(1.0)
        proc.send_signal(sig)
        proc.wait(timeout=30)
        left = [p.name for p in tmp.iterdir() if p.name.startswith(".killed.")]
        check(proc.returncode == -sig and left == [] and not (tmp / "killed").exists(),
              f"{sig.name}: killed by it, nothing left ({proc.returncode}, {left})")
    # An ignored SIGHUP (nohup) stays ignored: the run goes on through a hangup.
    proc = subprocess.Popen([exe, "solve", str(root / "tests/cli/hard_scalpel.yaml"), "-o", str(tmp / "nohup"), "--max-time", "60"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, preexec_fn=lambda: signal.signal(signal.SIGHUP, signal.SIG_IGN))
    time.sleep(1.0)
    proc.send_signal(signal.SIGHUP)
    time.sleep(0.5)
    alive = proc.poll() is None
    proc.send_signal(signal.SIGTERM)
    proc.wait(timeout=30)
    check(alive and proc.returncode == -signal.SIGTERM, f"an ignored SIGHUP does not end the run ({alive}, {proc.returncode})")
    # A run killed outright (SIGKILL) leaves its staging directory; the next run there removes it.
    dead = subprocess.Popen(["true"])
    dead.wait()
    stale = tmp / f".again.staging-{dead.pid}-1"
    stale.mkdir()
    (stale / "grasp.json").write_text("{}")
    r = run_verb("compile", "examples/default.yaml", tmp / "again")
    check(r.returncode == 0 and not stale.exists(), f"a dead run's staging directory is removed ({r.returncode}, {stale.exists()})")
    # A contact link whose solids cannot be shrunk by the 3 mm contact margin (the fixture's 6 mm
    # jaws) is not checked against the object: the solve line says so, as grasp.json does.
    r = run_verb("solve", root / "tests/fixtures/gripper/pinch.yaml", tmp / "thin")
    g = json.loads((tmp / "thin/grasp.json").read_text()) if (tmp / "thin/grasp.json").exists() else {}
    check(r.returncode == 0 and g.get("interference", {}).get("contact_links_unchecked") == ["jaw.l", "jaw.r"]
          and "2 contact links not checked against the object (jaw.l, ...: a mesh, or a solid at most 6 mm thick" in r.stdout + r.stderr,
          f"unchecked contact links are told ({r.returncode}: {r.stdout.strip()} {r.stderr.strip()})")

finish("cli tests")
