#!/usr/bin/env python3
"""End-to-end tests of the taskgrasp CLI's plan verb (issue 4): path.json as a ROS
JointTrajectory (joint_names, points with positions and time_from_start) plus statistics,
exit statuses 0 / 2 / 4, determinism for a seed, and no artefacts on bad input.

Usage: plan_test.py TASKGRASP_BINARY SOURCE_DIR
"""
import json
import jsonschema
import math
import pathlib
import shutil
import subprocess
import tempfile

from harness import check, exe, finish, root, run_verb, same_run, two_checkouts


def plan(spec, out, *extra):
    return run_verb("plan", spec, out, *extra)


with tempfile.TemporaryDirectory() as tmp:
    tmp = pathlib.Path(tmp)
    # The pre-grasp form of can_in_box: its start is written out below, and the grasp.json test
    # further down reuses can_on_table_pregrasp's palm pose, whose open hand survives the retreat.
    r = plan("specs/tasks/approach/can_in_box_pregrasp.yaml", tmp / "a")
    check(r.returncode == 0, f"can_in_box exits 0 (got {r.returncode}: {r.stderr})")
    j = json.loads((tmp / "a/path.json").read_text())
    check(j["status"] == "solved", "status solved")
    names = j["joint_names"]
    check(names[:6] == [f"joint_{i}" for i in range(1, 7)], "arm joints first")
    check(len(names) == 6 + 17, f"6 arm + 17 hand angles (got {len(names)})")
    pts = j["points"]
    check(len(pts) >= 2, "at least two points")
    check(all(len(p["positions"]) == len(names) for p in pts), "one position per joint name")
    times = [p["time_from_start"]["sec"] + 1e-9 * p["time_from_start"]["nanosec"] for p in pts]
    check(times[0] == 0 and all(b > a for a, b in zip(times, times[1:])), "time_from_start starts at 0 and increases")
    # Starts at the spec's start (degrees in the spec).
    start_arm = [-8.11647, 21.6063, 26.5844, -45.4212, 76.5349, 56.7887]
    check(all(abs(p - math.radians(s)) < 1e-9 for p, s in zip(pts[0]["positions"][:6], start_arm)), "starts at the requested arm angles")
    tb = names.index("thumb.base")
    check(abs(pts[0]["positions"][tb] - math.radians(20)) < 1e-12, "starts at the requested thumb base")
    check(abs(pts[-1]["positions"][tb]) < 1e-12, "ends at the goal's thumb base")
    # Coupled followers follow.
    for p in pts:
        check(abs(p["positions"][names.index("index.dip")] - p["positions"][names.index("index.pip")]) < 1e-12, "dip = pip")
    st = j["statistics"]
    for k in ("samples", "prm_nodes", "pmds_used", "collision_checks"):
        check(k in st, f"statistics has {k}")
    check(not any(k.endswith("seconds") for k in st), f"no time in path.json (timings.json has them): {sorted(st)}")
    plan_times = json.loads((tmp / "a/timings.json").read_text())["stages"][-1]
    check(plan_times["stage"] == "plan" and all(plan_times[k] >= 0 for k in ("seconds", "planner_seconds", "solution_seconds", "smoothing_seconds")),
          f"timings.json has the plan stage's times ({plan_times})")
    check(st["prm_nodes"] > 2, "a roadmap was built (the straight motion collides)")
    check(st["instances"] == 2 and st["winner"] in (0, 1), "a portfolio of two instances by default")
    check(j["check"]["ok"], "re-check recorded")
    b = j.get("goal_ik_branch", {})
    check(0 <= b.get("index", -1) <= 7 and b["index"] == 4 * b["shoulder"] + 2 * b["elbow"] + b["wrist"],
          f"a palm goal's IK branch is recorded ({b})")
    # The manifest names every library that shaped the artefacts, each with a version.
    deps = json.loads((tmp / "a/manifest.json").read_text())["dependencies"]
    check(set(deps) >= {"eigen", "yaml-cpp", "urdfdom", "clp", "ompl", "fcl"}, f"manifest names the libraries (got {sorted(deps)})")
    check(all(v and v[0].isdigit() for v in deps.values()), f"every library has a version (got {deps})")
    # Deterministic for a seed.
    r2 = plan("specs/tasks/approach/can_in_box_pregrasp.yaml", tmp / "b")
    j2 = json.loads((tmp / "b/path.json").read_text())
    check(r2.returncode == 0 and (tmp / "a/path.json").read_bytes() == (tmp / "b/path.json").read_bytes(), "same seed, same path.json bytes")
    r3 = plan("specs/tasks/approach/can_in_box_pregrasp.yaml", tmp / "c", "--seed", "7")
    j3 = json.loads((tmp / "c/path.json").read_text())
    check(r3.returncode == 0 and j3["seed"] == 7, "--seed 7 is used")
    r = plan("specs/tasks/approach/can_in_box_pregrasp.yaml", tmp / "c_octal", "--seed", "010")
    check(r.returncode == 0 and json.loads((tmp / "c_octal/path.json").read_text())["seed"] == 10, "--seed 010 is ten, not octal eight")
    m3 = json.loads((tmp / "c/manifest.json").read_text())
    check(m3["seed"] == 7 and m3["stages"][0]["seed"] == 7, f"the manifest records seed 7 ({m3['seed']}, {m3['stages'][0]})")
    # run --seed reaches the plan stage (over the block's seed: 1) and gives plan --seed's path.
    r4 = run_verb("run", "specs/tasks/approach/can_in_box_pregrasp.yaml", tmp / "c2", "--seed", "7")
    j4 = json.loads((tmp / "c2/path.json").read_text())
    check(r4.returncode == 0 and j4["seed"] == 7 and j4 == j3, "run --seed 7 plans plan --seed 7's path")
    # planner.yaml says what ran: the command line's seed and time limit, not the block's.
    r5 = run_verb("run", "specs/tasks/approach/can_in_box_pregrasp.yaml", tmp / "c3", "--seed", "7", "--max-time", "3")
    plan_lines = (tmp / "c3/planner.yaml").read_text().split("\nplan:\n", 1)[-1].splitlines()
    check(r5.returncode == 0 and "  seed: 7" in plan_lines and "  max_time_s: 3" in plan_lines,
          f"planner.yaml gives the plan stage's seed 7 and max_time 3 ({plan_lines[:4]})")
    # Without --seed, the block's seed; the manifest's own seed is null (each stage has its own).
    m = json.loads((tmp / "a/manifest.json").read_text())
    check(m["seed"] is None and m["stages"][0]["seed"] == 1, f"no --seed: the block's seed 1 ({m['seed']}, {m['stages'][0]})")
    # Command-line limits that mean nothing are refused before anything is written.
    for bad_arg in (["--max-time", "0"], ["--max-time", "-1"], ["--max-time", "inf"], ["--seed", "-1"], ["--seed", "0x10"]):
        r = plan("specs/tasks/approach/can_on_table.yaml", tmp / "bad_arg", *bad_arg)
        check(r.returncode == 2 and not (tmp / "bad_arg").exists(), f"{bad_arg}: exit 2, nothing written ({r.returncode}: {r.stderr.strip()})")
    # Another task.
    r = plan("specs/tasks/approach/can_on_table.yaml", tmp / "d")
    check(r.returncode == 0, f"can_on_table exits 0 ({r.stderr})")
    # A limit: exit 4, path.json with status limit and no points.
    r = plan("specs/tasks/approach/cans_on_shelf.yaml", tmp / "e", "--max-time", "0.001")
    check(r.returncode == 4, f"time limit exits 4 (got {r.returncode}: {r.stderr})")
    if (tmp / "e/path.json").exists():
        j = json.loads((tmp / "e/path.json").read_text())
        check(j["status"] == "limit" and j["points"] == [] and "reason" in j, "limit: status, no points, a reason")
    else:
        check(False, "limit writes path.json")
    # Bad input: a task without arm and scene exits 2 and writes nothing.
    r = plan("examples/default.yaml", tmp / "f")
    check(r.returncode == 2, f"no arm: exit 2 (got {r.returncode})")
    check(not (tmp / "f").exists(), "no arm: no output directory")
    # A malformed start block: exit 2 with file:line:col.
    bad = tmp / "bad.yaml"
    text = (root / "specs/tasks/approach/can_on_table_pregrasp.yaml").read_text()
    text = text.replace("hand: hands/sah.yaml", f"hand: {root}/specs/hands/sah.yaml")
    text = text.replace("object: objects/can.yaml", f"object: {root}/specs/objects/can.yaml")
    text = text.replace("arm: arms/tx90.yaml", f"arm: {root}/specs/arms/tx90.yaml")
    text = text.replace("scene: scenes/can_on_table.yaml", f"scene: {root}/specs/scenes/can_on_table.yaml")
    text = text.replace("start: {arm: [", "start: {arm: [1000, ")
    bad.write_text(text)
    r = subprocess.run([exe, "plan", str(bad), "-o", str(tmp / "g")], capture_output=True, text=True)
    check(r.returncode == 2 and "bad.yaml:" in r.stderr and "error:" in r.stderr, f"bad start: exit 2 with a location ({r.stderr})")
    check(not (tmp / "g").exists(), "bad start: no output directory")
    # validate checks the plan block's angles against the hand, at the value (the arm's limits
    # are its URDF's, checked by the plan stage as above).
    typo = tmp / "typo.yaml"
    typo.write_text(text.replace("start: {arm: [1000, ", "start: {arm: [").replace("hand: {thumb.base: 60, index.mcp.flexion:", "hand: {thumb.base: 60, index.mcp.flexon:"))
    line = next(i for i, l in enumerate(typo.read_text().splitlines(), 1) if "index.mcp.flexon" in l)
    col = typo.read_text().splitlines()[line - 1].index("index.mcp.flexon") + 1
    r = subprocess.run([exe, "validate", str(typo)], capture_output=True, text=True)
    check(r.returncode == 2 and f"typo.yaml:{line}:{col}: error: hand 'sah' has no angle 'index.mcp.flexon' (did you mean 'index.mcp.flexion'?)" in r.stderr,
          f"validate: a misspelt start angle at its key ({r.stderr.strip()})")

    # The goal from a grasp artefact (--grasp): the task without a goal, the grasp's object pose
    # in the palm frame the inverse of can_on_table's palm pose in the object frame.
    def rot(r, p, y):
        r, p, y = map(math.radians, (r, p, y))
        cz, sz, cy, sy, cx, sx = math.cos(y), math.sin(y), math.cos(p), math.sin(p), math.cos(r), math.sin(r)
        return [[cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx],
                [sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx],
                [-sy, cy * sx, cy * cx]]
    R = rot(45, 120, 90)
    pos = [-70.7107, 23.4265, 242.997]
    Rt = [[R[c][r] for c in range(3)] for r in range(3)]
    inv_pos = [-sum(Rt[r][c] * pos[c] for c in range(3)) for r in range(3)]
    # A grasp.json names every angle of the hand, the coupled ones following their leaders
    # (the SA hand's dip = pip): full() writes the rest as the solve stage would.
    def full(joints):
        out = {}
        for f in ("ring", "middle", "index", "thumb"):
            out |= {f + ".mcp.abduction": 0.0, f + ".mcp.flexion": 0.0, f + ".pip": 0.1}
        out |= {"thumb.base": 0.0} | joints
        for f in ("ring", "middle", "index", "thumb"):
            out[f + ".dip"] = out[f + ".pip"]
        return out
    grasp = {"status": "feasible", "task": "x", "joints": full({}), "object_pose": {"position": inv_pos, "rotation": Rt},
             "certificate": {"kind": "none", "detail": ""}, "stats": {}}
    (tmp / "grasp.json").write_text(json.dumps(grasp))
    lines = [l for l in text.splitlines() if not l.strip().startswith(("goal:", "hand: {thumb.base: 0", "palm:"))]
    nogoal = tmp / "nogoal.yaml"
    nogoal.write_text("\n".join(lines).replace("start: {arm: [1000, ", "start: {arm: [") + "\n")
    r = subprocess.run([exe, "plan", str(nogoal), "-o", str(tmp / "h"), "--grasp", str(tmp / "grasp.json")], capture_output=True, text=True)
    check(r.returncode == 0, f"--grasp: exit 0 ({r.stderr})")
    if r.returncode == 0:
        j = json.loads((tmp / "h/path.json").read_text())
        check(j["goal_source"] == "grasp.json", "goal from grasp.json")
        check(abs(j["points"][-1]["positions"][names.index("index.pip")] - 0.1) < 1e-12, "ends at the grasp's hand angles")
        # A goal block with only `retreat` still takes the grasp (retreat 50 is the default).
        retreat = tmp / "retreat.yaml"
        retreat.write_text(nogoal.read_text().replace("    start:", "    goal: {retreat: 50}\n    start:", 1))
        r = subprocess.run([exe, "plan", str(retreat), "-o", str(tmp / "h2"), "--grasp", str(tmp / "grasp.json")], capture_output=True, text=True)
        check(r.returncode == 0, f"goal: {{retreat: 50}} with --grasp: exit 0 ({r.stderr})")
        if r.returncode == 0:
            j2 = json.loads((tmp / "h2/path.json").read_text())
            check(j2["goal_source"] == "grasp.json" and j2["points"] == j["points"], "the same path as without the goal block")
    # A grasp of another object, or --grasp for a task that gives its goal: refused, not ignored.
    (tmp / "other_grasp.json").write_text(json.dumps(dict(grasp, object="scalpel")))
    r = subprocess.run([exe, "plan", str(nogoal), "-o", str(tmp / "h3"), "--grasp", str(tmp / "other_grasp.json")], capture_output=True, text=True)
    check(r.returncode == 2 and "a grasp of object 'scalpel'" in r.stderr and not (tmp / "h3").exists(),
          f"--grasp of another object's grasp: exit 2 and why ({r.returncode}: {r.stderr.strip()})")
    r = subprocess.run([exe, "plan", str(root / "specs/tasks/approach/can_on_table.yaml"), "-o", str(tmp / "h4"), "--grasp",
                        str(tmp / "grasp.json")], capture_output=True, text=True)
    check(r.returncode == 2 and "gives its goal's configuration in its plan block" in r.stderr and not (tmp / "h4").exists(),
          f"--grasp for a task that gives its goal: exit 2 and why ({r.returncode}: {r.stderr.strip()})")
    # A grasp the arm cannot reach is an outcome, not bad input, and proves nothing of the task
    # (another grasp may do): exit 4, path.json says why, beside the grasp.
    far = dict(grasp, object_pose={"position": [p * 40 for p in inv_pos], "rotation": Rt})
    (tmp / "far_grasp.json").write_text(json.dumps(far))
    r = subprocess.run([exe, "plan", str(nogoal), "-o", str(tmp / "h5"), "--grasp", str(tmp / "far_grasp.json")], capture_output=True, text=True)
    far_path = json.loads((tmp / "h5/path.json").read_text()) if (tmp / "h5/path.json").exists() else {}
    check(r.returncode == 4 and far_path.get("status") == "unreachable" and "out of the arm's reach" in far_path.get("reason", ""),
          f"an unreachable grasp: exit 4 and path.json says why ({r.returncode}: {r.stderr.strip()}, {far_path})")
    check((tmp / "h5/grasp.json").read_text() == (tmp / "far_grasp.json").read_text(), "the run keeps a copy of the grasp it was given")
    m5 = json.loads((tmp / "h5/manifest.json").read_text())
    check(m5["stages"][0]["outputs"] == ["grasp.json", "path.json"], f"the manifest lists what the plan stage wrote ({m5['stages']})")
    check(m5["stages"][0]["status"] == "unreachable", f"the manifest's status is path.json's ({m5['stages'][0]['status']})")
    # The plan ends at the pre-grasp, 50 mm back; the hand's straight way in to the grasp must
    # be free too. A 6 mm cube 5 mm back from the palm's grasp pose, on that way, makes the
    # same grasp unreachable, and the reason says where.
    x_axis = [R[r][0] for r in range(3)]
    cube = [[700, 0, 501][r] + pos[r] - 5 * x_axis[r] for r in range(3)]
    blocked_scene = tmp / "blocked_scene.yaml"
    blocked_scene.write_text((root / "specs/scenes/can_on_table.yaml").read_text() +
                             "  - {box: [6, 6, 6], pose: {position: [%.4f, %.4f, %.4f]}}\n" % tuple(cube))
    blocked = tmp / "blocked.yaml"
    blocked.write_text(nogoal.read_text().replace(f"{root}/specs/scenes/can_on_table.yaml", str(blocked_scene)))
    r = subprocess.run([exe, "plan", str(blocked), "-o", str(tmp / "blocked_run"), "--grasp", str(tmp / "grasp.json")], capture_output=True, text=True)
    bp = json.loads((tmp / "blocked_run/path.json").read_text()) if (tmp / "blocked_run/path.json").exists() else {}
    check(r.returncode == 4 and "the hand's last 50 mm in, from the pre-grasp" in bp.get("reason", "") and "obstacle:" in bp.get("reason", ""),
          f"a blocked way in from the pre-grasp is unreachable ({r.returncode}: {bp.get('reason')})")
    # A retreat longer than the arm (50 under length: m is 50 m): a units slip, exit 2.
    (tmp / "long_retreat.yaml").write_text(nogoal.read_text().replace("    start:", "    goal: {retreat: 5000}\n    start:", 1))
    r = subprocess.run([exe, "validate", str(tmp / "long_retreat.yaml")], capture_output=True, text=True)
    at = next(f"{i + 1}:{l.index('5000') + 1}" for i, l in enumerate((tmp / "long_retreat.yaml").read_text().splitlines()) if "retreat: 5000" in l)
    check(r.returncode == 2 and f"long_retreat.yaml:{at}: error: plan.goal.retreat is 5000 mm, longer than the arm's whole reach "
          "(1511 mm): is it in the task's units?" in r.stderr, f"a retreat longer than the arm: exit 2, at the value ({r.returncode}: {r.stderr.strip()})")
    # A grasp whose hand collides with itself (the thumb curled into the palm) is unreachable
    # whatever the arm does, and the reason says that rather than blame the arm's IK.
    curled = dict(grasp, joints=full({"thumb.base": 0.45, "thumb.mcp.flexion": math.radians(74), "thumb.pip": math.radians(74)}))
    (tmp / "curled_grasp.json").write_text(json.dumps(curled))
    r = subprocess.run([exe, "plan", str(nogoal), "-o", str(tmp / "curled"), "--grasp", str(tmp / "curled_grasp.json")], capture_output=True, text=True)
    curled_path = json.loads((tmp / "curled/path.json").read_text()) if (tmp / "curled/path.json").exists() else {}
    check(r.returncode == 4 and "the goal's hand posture collides with itself (hand:palm / hand:thumb." in curled_path.get("reason", "")
          and "whatever the arm does" in curled_path.get("reason", ""), f"a self-colliding grasp says so ({r.returncode}: {curled_path})")
    # A grasp outside the hand's limits (one tightened since it was solved) is refused.
    bent = dict(grasp, joints=full({"index.pip": 100.0}))
    (tmp / "bent_grasp.json").write_text(json.dumps(bent))
    r = subprocess.run([exe, "plan", str(nogoal), "-o", str(tmp / "h6"), "--grasp", str(tmp / "bent_grasp.json")], capture_output=True, text=True)
    check(r.returncode == 2 and "'index.pip' = 100 rad is outside the hand's limits" in r.stderr and not (tmp / "h6").exists(),
          f"a grasp outside the limits: exit 2 and why ({r.returncode}: {r.stderr.strip()})")
    # An angle left out, or a coupled one that does not follow its leader: edited or stale, refused
    # (the first was planned with the angle at its lower limit, the second silently recomputed).
    missing = dict(grasp, joints={k: v for k, v in grasp["joints"].items() if k != "index.pip"})
    unfollowed = dict(grasp, joints=dict(grasp["joints"], **{"index.dip": 1.2}))
    for label, g, why in (("missing", missing, "it has no angle 'index.pip' of hand 'sah'"),
                          ("unfollowed", unfollowed, "its angle 'index.dip' = 1.2 rad does not follow its coupling to 'index.pip' (0.1 rad)")):
        (tmp / f"{label}_grasp.json").write_text(json.dumps(g))
        r = subprocess.run([exe, "plan", str(nogoal), "-o", str(tmp / label), "--grasp", str(tmp / f"{label}_grasp.json")], capture_output=True, text=True)
        check(r.returncode == 2 and why in r.stderr and not (tmp / label).exists(), f"a grasp with an angle {label}: exit 2 ({r.returncode}: {r.stderr.strip()})")
    grasp["status"] = "limit"
    (tmp / "grasp.json").write_text(json.dumps(grasp))
    r = subprocess.run([exe, "plan", str(nogoal), "-o", str(tmp / "i"), "--grasp", str(tmp / "grasp.json")], capture_output=True, text=True)
    check(r.returncode == 2 and not (tmp / "i").exists(), f"--grasp of an infeasible grasp: exit 2 ({r.returncode})")
    for bad_grasp in ("[]", '{"status": 1}', '{"status": "feasible", "joints": {"index.pip": "x"}}'):
        (tmp / "bad_grasp.json").write_text(bad_grasp)
        r = subprocess.run([exe, "plan", str(nogoal), "-o", str(tmp / "j"), "--grasp", str(tmp / "bad_grasp.json")], capture_output=True, text=True)
        check(r.returncode == 2 and "bad_grasp.json:" in r.stderr and not (tmp / "j").exists(),
              f"--grasp {bad_grasp}: exit 2 naming the file ({r.returncode}: {r.stderr.strip()})")

    # The whole pipeline from a solved grasp (examples/pick_can.yaml): the solve stage keeps a
    # grasp the arm reaches (reach: refuse, the default for a task that plans from its grasp),
    # and the path ends at the arm angles grasp.json gives for it.
    grasp_schema = json.loads((root / "grammar/schema/grasp.schema.json").read_text())
    r = run_verb("run", "examples/pick_can.yaml", tmp / "pick")
    check(r.returncode == 0, f"run pick_can: exit 0 ({r.returncode}: {r.stderr.strip()})")
    if r.returncode == 0:
        g = json.loads((tmp / "pick/grasp.json").read_text())
        jsonschema.validate(g, grasp_schema)
        reach = g["reach"]
        check(reach["rule"] == "refuse" and reach["reachable"] and reach["free_solutions"] >= 1 and g["stats"]["refused"] > 0,
              f"grasps out of reach were refused first ({reach}, {g['stats'].get('refused')})")
        check("unreachable grasps refused first" in r.stdout + r.stderr, f"the solve line says so ({r.stdout})")
        p = json.loads((tmp / "pick/path.json").read_text())
        check(p["goal_source"] == "grasp.json" and p["points"][-1]["positions"][:6] == list(reach["goal_arm_rad"].values()),
              "the path ends at grasp.json's goal arm angles")
        # That grasp edited (a probe found both planned towards): the can moved 30 mm, or a
        # finger turned within its limits. Its contacts no longer hold, so it is not a grasp of
        # the task: exit 2, re-verified on the task's equations, nothing written.
        moved = json.loads(json.dumps(g))
        moved["object_pose"]["position"][0] += 30
        turned = json.loads(json.dumps(g))
        turned["joints"]["index.mcp.flexion"] += 0.2
        for label, edited, gap in (("moved", moved, "largest gap 30 mm"), ("turned", turned, "largest gap ")):
            (tmp / f"{label}_pick.json").write_text(json.dumps(edited))
            r = subprocess.run([exe, "plan", "examples/pick_can.yaml", "-o", str(tmp / f"{label}_pick"), "--grasp", str(tmp / f"{label}_pick.json")],
                               capture_output=True, text=True, cwd=root)
            check(r.returncode == 2 and "its contacts do not hold at its configuration (" + gap in r.stderr
                  and "not a grasp of task 'pick_can'" in r.stderr and not (tmp / f"{label}_pick").exists(),
                  f"a solved grasp {label} by hand: exit 2 ({r.returncode}: {r.stderr.strip()})")
        r = subprocess.run([exe, "plan", "examples/pick_can.yaml", "-o", str(tmp / "replan"), "--grasp", str(tmp / "pick/grasp.json")],
                           capture_output=True, text=True, cwd=root)
        check(r.returncode == 0 and json.loads((tmp / "replan/path.json").read_text())["points"] == p["points"],
              f"the grasp as solved plans as in the run ({r.returncode}: {r.stderr.strip()})")
    # reach: report keeps the first grasp (this seed's is out of reach), says why, and the plan
    # stage then has no goal: exit 4, as before the rule existed.
    report = tmp / "pick_report.yaml"
    report.write_text((root / "examples/pick_can.yaml").read_text().replace("../specs/", f"{root}/specs/")
                      .replace("solve: {max_time: 30}", "solve: {max_time: 30, reach: report}"))
    r = subprocess.run([exe, "run", str(report), "-o", str(tmp / "pick_r")], capture_output=True, text=True)
    g = json.loads((tmp / "pick_r/grasp.json").read_text()) if (tmp / "pick_r/grasp.json").exists() else {}
    check(r.returncode == 4 and g.get("reach", {}).get("rule") == "report" and not g["reach"]["reachable"]
          and g["reach"]["kind"] in ("out_of_reach", "in_collision", "hand_self_collision")
          and g["reach"]["reason"] and "refused" not in g["stats"], f"reach: report keeps an unreachable grasp ({r.returncode}: {g.get('reach')})")
    check("but the arm cannot reach it in the scene" in r.stdout + r.stderr, f"and the solve line says so ({r.stdout})")
    # A can 1.8 m away, just inside the bound below: every grasp is refused, and the limit says why.
    far_scene = tmp / "far_scene.yaml"
    far_scene.write_text((root / "specs/scenes/can_on_table.yaml").read_text().replace("object_pose: {position: [700, 0, 501]}",
                                                                                      "object_pose: {position: [1800, 0, 501]}"))
    far_task = tmp / "pick_far.yaml"
    far_task.write_text(report.read_text().replace(", reach: report", "").replace(f"{root}/specs/scenes/can_on_table.yaml", str(far_scene)))
    r = subprocess.run([exe, "run", str(far_task), "-o", str(tmp / "pick_far"), "--max-time", "1"], capture_output=True, text=True)
    g = json.loads((tmp / "pick_far/grasp.json").read_text()) if (tmp / "pick_far/grasp.json").exists() else {}
    check(r.returncode == 4 and g.get("status") == "limit" and
          "out of the arm's reach; first: the grasp's palm pose, 50 mm back along its -x, is out of the arm's reach"
          in g["certificate"]["detail"] and "were refused as unreachable, the plan stage having no goal at them (" in g["certificate"]["detail"],
          f"a can out of reach: a limit that says why ({r.returncode}: {g.get('certificate')})")
    check(not (tmp / "pick_far/path.json").exists(), "no plan without a grasp")
    # 2.7 m away, beyond what the arm, the hand's contact patches and the can's patches can
    # span together: a spec that cannot be, refused by validate at the scene's object_pose.
    (tmp / "farther_scene.yaml").write_text(far_scene.read_text().replace("[1800, 0, 501]", "[2700, 0, 501]"))
    (tmp / "pick_farther.yaml").write_text(far_task.read_text().replace(str(far_scene), str(tmp / "farther_scene.yaml")))
    r = subprocess.run([exe, "validate", str(tmp / "pick_farther.yaml")], capture_output=True, text=True)
    check(r.returncode == 2 and "farther_scene.yaml:" in r.stderr and "the object is 2746 mm from the arm's base, and no grasp of it can be reached"
          in r.stderr, f"an object beyond any grasp's reach: exit 2 at object_pose ({r.returncode}: {r.stderr.strip()})")
    # A scene that cannot be (the can sunk into the table) is refused by run and solve as by
    # validate, before the solve stage (whose reach check sets the approach up) runs: exit 2,
    # nothing written. It ended the process from a worker thread before (exit 134).
    sunk_scene = tmp / "sunk_scene.yaml"
    sunk_scene.write_text(far_scene.read_text().replace("[1800, 0, 501]", "[700, 0, 480]"))
    sunk_task = tmp / "pick_sunk.yaml"
    sunk_task.write_text(far_task.read_text().replace(str(far_scene), str(sunk_scene)))
    for verb in ("run", "solve", "compile"):
        r = subprocess.run([exe, verb, str(sunk_task), "-o", str(tmp / f"sunk_{verb}")], capture_output=True, text=True)
        check(r.returncode == 2 and "sunk_scene.yaml:" in r.stderr and "passes into the object 'can'" in r.stderr
              and not (tmp / f"sunk_{verb}").exists() and not any(p.name.startswith(f".sunk_{verb}") for p in tmp.iterdir()),
              f"{verb} of a sunk can: exit 2 at the obstacle, nothing written ({r.returncode}: {r.stderr.strip()})")

    # diff sees the plan block and the scene, not only the equations: a seed, a moved obstacle.
    co = tmp / "co_diff"
    shutil.copytree(root / "specs", co / "specs")
    task = co / "specs/tasks/approach/can_in_box.yaml"
    seeded = task.with_name("seeded.yaml")
    seeded.write_text(task.read_text().replace("    seed: 1\n", "    seed: 7\n"))
    r = subprocess.run([exe, "diff", str(task), str(seeded)], capture_output=True, text=True)
    check(r.returncode == 1 and r.stdout.splitlines()[:2] == ["- planner.yaml (plan):   seed: 1", "+ planner.yaml (plan):   seed: 7"],
          f"diff reports the plan block's seed ({r.returncode}: {r.stdout})")
    scene = co / "specs/scenes/can_in_box.yaml"
    before = task.read_text()
    r0 = subprocess.run([exe, "diff", str(task), str(task)], capture_output=True, text=True)
    check(r0.returncode == 0 and r0.stdout == "", f"a task against itself: equal ({r0.stdout})")
    moved = co / "specs/tasks/approach/moved.yaml"
    scene.with_name("moved_box.yaml").write_text(scene.read_text().replace("position: [805, 0, 556]", "position: [815, 0, 556]"))
    moved.write_text(before.replace("scene: scenes/can_in_box.yaml", "scene: scenes/moved_box.yaml"))
    r = subprocess.run([exe, "diff", str(task), str(moved)], capture_output=True, text=True)
    check(r.returncode == 1 and "+ planner.yaml (scene):     - {box_mm: [10, 220, 110], position_mm: [815, 0, 556]" in r.stdout,
          f"diff reports a moved obstacle ({r.returncode}: {r.stdout})")
    # The object's collision geometry (what the plan stage checks) and a solve block that only
    # `taskgrasp solve` reads are in the diff too.
    wider = co / "specs/tasks/approach/wider.yaml"
    wider.write_text("use: can_in_box.yaml\nobject:\n  use: ../../objects/can.yaml\n  override:\n    collision:\n"
                     "      - {cylinder: {radius: 40, length: 200}, pose: {position: [0, 0, 100]}}\n")
    r = subprocess.run([exe, "diff", str(task), str(wider)], capture_output=True, text=True)
    check(r.returncode == 1 and any(l.startswith("+ planner.yaml (object):     - {cylinder_mm: {radius: 40") for l in r.stdout.splitlines()),
          f"diff reports the object's collision geometry ({r.returncode}: {r.stdout[:400]})")
    solving = co / "specs/tasks/approach/solving.yaml"
    solving.write_text(before.replace("stages:\n", "stages:\n  solve: {max_boxes: 1}\n", 1))
    r = subprocess.run([exe, "diff", str(task), str(solving)], capture_output=True, text=True)
    check(r.returncode == 1 and "+ planner.yaml (solve):   max_boxes: 1" in r.stdout, f"diff reports a solve block run skips ({r.returncode}: {r.stdout})")
    # A default written out is no change: goal: {retreat: 50} is what no goal means.
    (tmp / "nogoal_50.yaml").write_text(nogoal.read_text().replace("    start:", "    goal: {retreat: 50}\n    start:", 1))
    r = subprocess.run([exe, "diff", str(nogoal), str(tmp / "nogoal_50.yaml")], capture_output=True, text=True)
    check(r.returncode == 0, f"goal: {{retreat: 50}} is no goal written out ({r.returncode}: {r.stdout})")
    # So is the start's default (the arm's zero, the hand's angles at 0 within their limits),
    # and a hand angle left out of a start is the one written as 0.
    nostart = "\n".join(l for l in nogoal.read_text().splitlines() if not l.strip().startswith("start:")) + "\n"
    (tmp / "nostart.yaml").write_text(nostart)
    (tmp / "zerostart.yaml").write_text(nostart.replace("  plan:\n", "  plan:\n    start: {arm: [0, 0, 0, 0, 0, 0], hand: {thumb.base: 0}}\n", 1))
    r = subprocess.run([exe, "diff", str(tmp / "nostart.yaml"), str(tmp / "zerostart.yaml")], capture_output=True, text=True)
    check(r.returncode == 0, f"start: the default written out is no start ({r.returncode}: {r.stdout})")
    r = subprocess.run([exe, "diff", str(nogoal), str(tmp / "nostart.yaml")], capture_output=True, text=True)
    check(r.returncode == 1 and "- planner.yaml (plan):       thumb.base: 1.0471975511965976" in r.stdout
          and "+ planner.yaml (plan):       thumb.base: 0" in r.stdout, f"diff of a start and none names the angles ({r.returncode}: {r.stdout})")
    r = subprocess.run([exe, "diff", str(scene), str(scene.with_name("moved_box.yaml"))], capture_output=True, text=True)
    check(r.returncode == 2 and "diff compares two tasks or two .eqs files" in r.stderr, f"diff of two scenes: exit 2 and why ({r.stderr})")

    # Two checkouts in different places plan the same run directory (path.json names its
    # posture set, planner.yaml the arm's URDF, both relative to the run).
    a, b = two_checkouts(tmp / "co", "specs/tasks/approach/can_on_table.yaml", "run")
    same_run(a, b, "run can_on_table")
    check("/" + str(tmp) not in (a / "planner.yaml").read_text(), "planner.yaml names no absolute path")
    urdf = [l.split('"')[1] for l in (a / "planner.yaml").read_text().splitlines() if l.strip().startswith("urdf:")][0]
    check((a / urdf).resolve() == (a.parent.parent / "specs/arms/tx90.urdf").resolve(), f"the URDF is found from the run ({urdf})")
    # diff of one task in the two checkouts: equal (its planner.yaml names files relative to each
    # task file), run from either checkout, from neither, and with one side a relative path.
    ca, cb = a.parent.parent, b.parent.parent
    task = "specs/tasks/approach/can_in_box.yaml"
    for cwd in (ca, cb, tmp, pathlib.Path("/")):
        r = subprocess.run([exe, "diff", str(ca / task), str(cb / task)], cwd=cwd, capture_output=True, text=True)
        check(r.returncode == 0 and r.stdout == "", f"diff of {task} in two checkouts from {cwd}: equal ({r.returncode}: {r.stdout[:400]})")
    r = subprocess.run([exe, "diff", task, str(cb / task)], cwd=ca, capture_output=True, text=True)
    check(r.returncode == 0 and r.stdout == "", f"diff of {task} and the other checkout's, one relative: equal ({r.returncode}: {r.stdout[:400]})")
    # What a referenced file holds is part of the task: edited in place in one checkout (the
    # URDF's joint_1 limit, the can's mesh scaled, a posture), diff names the file, exit 1, and
    # the spec's hash changes.
    def diff_names(what, key):
        r = subprocess.run([exe, "diff", str(ca / task), str(cb / task)], capture_output=True, text=True)
        changed = [l for l in r.stdout.splitlines() if l.startswith("+ planner.yaml")]
        check(r.returncode == 1 and changed and all(key in l for l in changed),
              f"diff of the checkouts after {what}: exit 1, the {key} line only ({r.returncode}: {r.stdout[:600]})")
    urdf_b = cb / "specs/arms/tx90.urdf"
    urdf_b.write_text(urdf_b.read_text().replace('upper="3.141592653589793"', 'upper="0.5"', 1))
    diff_names("a URDF edit", "urdf_sha256: ")
    r = subprocess.run([exe, "compile", "specs/tasks/approach/can_on_table.yaml", "-o", "out/c"], cwd=cb, capture_output=True, text=True)
    spec_hash = lambda d, f: json.loads((d / f).read_text())["spec_hash"]
    check(r.returncode == 0 and spec_hash(cb / "out/c", "summary.json") != spec_hash(a, "manifest.json"),
          f"the spec hash covers the URDF ({r.returncode}: {r.stderr})")
    urdf_b.write_text((ca / "specs/arms/tx90.urdf").read_text())
    mesh_b = cb / "specs/objects/meshes/can.off"
    mesh_b.write_text(mesh_b.read_text().replace("\n0 0 0\n", "\n0 0 0.001\n", 1))
    diff_names("a mesh edit", "mesh_sha256: ")
    mesh_b.write_text((ca / "specs/objects/meshes/can.off").read_text())
    csv_b = cb / "specs/postures/sah_free_motion.csv"
    csv_b.write_text(csv_b.read_text().replace("SYNTHETIC", "Synthetic", 1))
    diff_names("a posture set edit", "postures_sha256: ")
    csv_b.write_text((ca / "specs/postures/sah_free_motion.csv").read_text())
    r = subprocess.run([exe, "diff", str(ca / task), str(cb / task)], capture_output=True, text=True)
    check(r.returncode == 0 and r.stdout == "", f"the files restored: equal again ({r.returncode}: {r.stdout[:400]})")

finish("plan_test")
