#!/usr/bin/env python3
"""Checks the object, hand and task specs numerically (a stand-in for, not a copy of, the loader).

    python3 specs/objects/tools/check_patches.py            # every spec under specs/ and examples/
    python3 specs/objects/tools/check_patches.py FILE...    # just these

For every object patch: the row/column counts match `degree`; the normal p_u x p_v does not
vanish on a 33 x 33 grid of [0,1]^2 (and is not tiny relative to its largest value); and it points
out of the object: on a 7 x 7 grid, p + e n is outside and p - e n inside the object's collision
geometry (primitives and OFF meshes; e = 0.3, 0.1 or 0.03 mm, the first that decides). A sample
with both sides inside is "buried" (e.g. where the teapot's spout enters the body): reported, not
an error. "reversed" (normal points in) and "floating" (patch off the collision surface) fail.
For every task: hand and object resolve, each contact names an existing hand and object patch,
regions lie in [0,1]; it prints the contacts. Templates (`use:`/`with:`/`parameters:`, `for:`,
`${...}`), inheritance and overrides follow docs/spec-language.md. Needs PyYAML
(apt-get install python3-yaml). Exit status 1 if anything failed.
"""
import glob
import math
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # keep the source tree clean
sys.path.insert(0, HERE)
import geom as g  # noqa: E402

try:
    import yaml
except ImportError:  # pragma: no cover
    sys.exit("check_patches.py needs PyYAML: apt-get install -y python3-yaml")

ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
failures = []


def fail(msg):
    failures.append(msg)
    print("  FAIL " + msg)


# ---- expressions ---------------------------------------------------------------------------

FUNCS = {n: getattr(math, n) for n in ("sin", "cos", "tan", "asin", "acos", "atan", "sqrt", "floor", "ceil")}
FUNCS.update(abs=abs, min=min, max=max, atan2=math.atan2, round=lambda x: math.floor(x + 0.5))
TOKEN = re.compile(r"\s*(?:(\d+\.?\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?)|([A-Za-z_][A-Za-z0-9_.]*)|(.))")


def evaluate(expr, lookup):
    toks = [(m.group(1), m.group(2), m.group(3)) for m in TOKEN.finditer(expr) if m.group(0).strip()]
    pos = [0]

    def peek():
        return toks[pos[0]] if pos[0] < len(toks) else (None, None, None)

    def eat(c):
        if peek()[2] == c:
            pos[0] += 1
            return True
        return False

    def s():
        v = t()
        while True:
            if eat("+"):
                v += t()
            elif eat("-"):
                v -= t()
            else:
                return v

    def t():
        v = un()
        while True:
            if eat("*"):
                v *= un()
            elif eat("/"):
                v /= un()
            else:
                return v

    def un():
        if eat("-"):
            return -un()
        if eat("+"):
            return un()
        return pw()

    def pw():
        b = atom()
        if eat("^"):
            return b ** un()
        return b

    def atom():
        num, name, ch = peek()
        pos[0] += 1
        if num is not None:
            return float(num)
        if name is not None:
            if eat("("):
                args = [s()]
                while eat(","):
                    args.append(s())
                if not eat(")"):
                    raise ValueError("missing ) in " + expr)
                return float(FUNCS[name](*args))
            if name == "pi":
                return math.pi
            x = lookup(name)
            if x is None:
                raise ValueError("unknown parameter '%s' in '%s'" % (name, expr))
            return float(x)
        if ch == "(":
            v = s()
            if not eat(")"):
                raise ValueError("missing ) in " + expr)
            return v
        raise ValueError("bad expression '%s'" % expr)

    v = s()
    if pos[0] != len(toks):
        raise ValueError("trailing text in '%s'" % expr)
    return v


def fmt_num(x):
    return str(int(x)) if float(x).is_integer() and abs(x) < 1e15 else repr(float(x))


def find_path(params, path):
    v = params
    for part in path.split("."):
        if not isinstance(v, dict) or part not in v:
            return None
        v = v[part]
    return v


def substitute(v, params, loops):
    if isinstance(v, dict):
        return {k: substitute(x, params, loops) for k, x in v.items()}
    if isinstance(v, list):
        out = []
        for item in v:
            if isinstance(item, dict) and set(item) == {"for", "item"}:
                out += expand_for(item, params, loops)
            else:
                out.append(substitute(item, params, loops))
        return out
    if isinstance(v, str) and "${" in v:
        whole = re.fullmatch(r"\$\{([A-Za-z_][A-Za-z0-9_.]*)\}", v)
        if whole and whole.group(1) not in loops:
            p = find_path(params, whole.group(1))
            if isinstance(p, (list, dict)):
                return p

        def lookup(name):
            if name in loops:
                return loops[name]
            p = find_path(params, name)
            return p if isinstance(p, (int, float)) and not isinstance(p, bool) else None

        def repl(m):
            e = m.group(1)
            if e not in loops:
                p = find_path(params, e)
                if isinstance(p, str):
                    return p
            return fmt_num(evaluate(e, lookup))

        out = re.sub(r"\$\{([^}]*)\}", repl, v)
        try:
            return float(out) if re.fullmatch(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?", out) else out
        except ValueError:
            return out
    return v


def expand_for(item, params, loops):
    names = list(item["for"])
    ranges = []
    for n in names:
        r = substitute(item["for"][n], params, loops)
        if isinstance(r, dict):
            ranges.append([float(x) for x in r["values"]])
        else:
            a, b = int(r[0]), int(r[1])
            ranges.append([float(k) for k in range(a, b + 1)])
    out = []

    def rec(k, env):
        if k == len(names):
            out.append(substitute(item["item"], params, env))
            return
        for x in ranges[k]:
            e = dict(env)
            e[names[k]] = x
            rec(k + 1, e)

    rec(0, dict(loops))
    return out


# ---- documents -------------------------------------------------------------------------------

def resolve(name, from_file):
    if os.path.isabs(name):
        return name
    d = os.path.dirname(os.path.abspath(from_file))
    explicit = name.startswith("./") or name.startswith("../")
    while True:
        c = os.path.normpath(os.path.join(d, name))
        if os.path.isfile(c):
            return c
        if explicit or os.path.dirname(d) == d:
            break
        d = os.path.dirname(d)
    raise FileNotFoundError("cannot find '%s' from %s" % (name, from_file))


def all_named(seq):
    return isinstance(seq, list) and seq and all(isinstance(i, dict) and "name" in i for i in seq)


def deep_merge(base, over):
    if isinstance(base, dict) and isinstance(over, dict):
        out = dict(base)
        for k, v in over.items():
            out[k] = deep_merge(base[k], v) if k in base else v
        return out
    if all_named(base) and all_named(over):
        out = list(base)
        for item in over:
            for i, b in enumerate(out):
                if b["name"] == item["name"]:
                    out[i] = deep_merge(b, item)
                    break
            else:
                out.append(item)
        return out
    return over


def absolutize(doc, path):
    """File references inside a document are relative to the file they are written in."""
    def fix(v, key=None):
        if isinstance(v, dict):
            out = {}
            for k, x in v.items():
                if k in ("hand", "object", "arm", "scene") and isinstance(x, str) and key is None:
                    out[k] = ("@", resolve(x, path))
                elif k in ("hand", "object") and isinstance(x, dict) and "use" in x and key is None:
                    y = dict(x)
                    y["use"] = resolve(x["use"], path)
                    out[k] = y
                elif k == "mesh" and isinstance(x, str):
                    out[k] = resolve(x, path)
                else:
                    out[k] = fix(x, key if key else (k if k in ("contacts", "patches") else None))
            return out
        if isinstance(v, list):
            return [fix(x, key) for x in v]
        return v
    return fix(doc)


def raw(path):
    with open(path) as f:
        doc = yaml.safe_load(f)
    doc = absolutize(doc, path)
    units = doc.get("units")
    if "use" not in doc:
        return doc, units
    base, bunits = raw(resolve(doc["use"], path))
    args = doc.get("with", {})
    d = {k: v for k, v in doc.items() if k not in ("use", "with")}
    merged = deep_merge(base, d)
    for k in args:
        if k not in merged.get("parameters", {}):
            raise KeyError("%s: '%s' has no parameter '%s'" % (path, doc["use"], k))
    if args:
        merged["parameters"] = deep_merge(merged["parameters"], args)
    return merged, units or bunits


def load(path, with_args=None, override=None):
    doc, units = raw(path)
    params = doc.pop("parameters", {}) or {}
    for k in (with_args or {}):
        if k not in params:
            raise KeyError("%s: no parameter '%s' to set" % (path, k))
    if with_args:
        params = deep_merge(params, with_args)
    doc = substitute(doc, params, {})
    if override:
        doc = deep_merge(doc, override)
    doc["_units"] = units
    doc["_file"] = path
    return doc


def reference(v):
    if isinstance(v, tuple):
        return load(v[1])
    if isinstance(v, dict) and "use" in v:
        return load(v["use"], v.get("with"), v.get("override"))
    raise ValueError("inline documents are not checked")


UNIT_MM = {"mm": 1.0, "cm": 10.0, "m": 1000.0}


def length(x, units):
    if isinstance(x, str):
        m = re.fullmatch(r"\s*([-+.\deE]+)\s*(mm|cm|m)\s*", x)
        return float(m.group(1)) * UNIT_MM[m.group(2)]
    return float(x) * UNIT_MM[(units or {}).get("length", "mm")]


def angle(x, units):
    if isinstance(x, str):
        m = re.fullmatch(r"\s*([-+.\deE]+)\s*(deg|rad)\s*", x)
        return math.radians(float(m.group(1))) if m.group(2) == "deg" else float(m.group(1))
    return math.radians(float(x)) if (units or {}).get("angle", "deg") == "deg" else float(x)


def patches_mm(doc):
    u = doc["_units"]
    out = []
    for p in doc.get("patches", []) or []:
        M, N = p["degree"]
        rows = p["control_points"]
        if len(rows) != M + 1 or any(len(r) != N + 1 for r in rows):
            fail("%s: patch %s: rows/points do not match degree %s" % (doc["name"], p["name"], p["degree"]))
            continue
        out.append((p["name"], [[tuple(length(c, u) for c in q) for q in r] for r in rows]))
    return out


# ---- inside tests ----------------------------------------------------------------------------

def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    # R = Rz(y) Ry(p) Rx(r)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


class Solid:
    def __init__(self, geom_spec, units):
        self.kind = None
        pose = geom_spec.get("pose", {}) or {}
        self.t = tuple(length(c, units) for c in pose.get("position", [0, 0, 0]))
        if "rotation" in pose:
            self.R = [[float(c) for c in row] for row in pose["rotation"]]
        else:
            self.R = rpy_matrix(*[angle(a, units) for a in pose.get("rpy", [0, 0, 0])])
        if "box" in geom_spec:
            self.kind = "box"
            self.size = [length(c, units) for c in geom_spec["box"]]
        elif "cylinder" in geom_spec or "capsule" in geom_spec:
            self.kind = "cylinder" if "cylinder" in geom_spec else "capsule"
            c = geom_spec[self.kind]
            self.r, self.len = length(c["radius"], units), length(c["length"], units)
        elif "sphere" in geom_spec:
            self.kind = "sphere"
            s = geom_spec["sphere"]
            self.r = length(s["radius"] if isinstance(s, dict) else s, units)
        elif "mesh" in geom_spec:
            self.kind = "mesh"
            scale = float(geom_spec.get("scale", 1.0))   # mesh units -> mm (as the loader's mesh_scale)
            m = g.read_off(geom_spec["mesh"])
            self.mesh_file = geom_spec["mesh"]
            self.tris = [tuple(tuple(scale * c for c in p) for p in t) for t in m.triangles()]
            self.vol = sum(g.dot(a, g.cross(b, c)) for a, b, c in self.tris) / 6.0
            # edge check: in a closed, consistently oriented mesh every directed edge (between
            # distinct vertex positions) appears once and its reverse once
            key = lambda i: tuple(round(c, 6) for c in m.vertices[i])
            edges = {}
            for f in m.faces:
                for a, b in zip(f, f[1:] + f[:1]):
                    ka, kb = key(a), key(b)
                    if ka != kb:
                        edges[(ka, kb)] = edges.get((ka, kb), 0) + 1
            self.inconsistent = sum(1 for e, n in edges.items() if n > 1)
            self.open_edges = sum(1 for (a, b) in edges if (b, a) not in edges)
            self._grids = {}
        elif "patches" in geom_spec:
            self.kind = "patches"

    def local(self, p):
        d = g.sub(p, self.t)
        return tuple(sum(self.R[i][k] * d[i] for i in range(3)) for k in range(3))  # R^T d

    def inside(self, p):
        q = self.local(p)
        if self.kind == "box":
            return all(abs(q[i]) <= self.size[i] / 2 for i in range(3))
        if self.kind == "cylinder":
            return math.hypot(q[0], q[1]) <= self.r and abs(q[2]) <= self.len / 2
        if self.kind == "capsule":
            z = max(-self.len / 2, min(self.len / 2, q[2]))
            return math.sqrt(q[0] ** 2 + q[1] ** 2 + (q[2] - z) ** 2) <= self.r
        if self.kind == "sphere":
            return g.norm(q) <= self.r
        if self.kind == "mesh":
            votes = sum(1 for axis in range(3) if self._winding(q, axis) != 0)
            return votes >= 2
        return False

    def _grid(self, axis):
        if axis in self._grids:
            return self._grids[axis]
        b, c = [i for i in range(3) if i != axis]
        lo = [min(p[i] for t in self.tris for p in t) for i in range(3)]
        hi = [max(p[i] for t in self.tris for p in t) for i in range(3)]
        n = 96
        cb = max(hi[b] - lo[b], 1e-9) / n
        cc = max(hi[c] - lo[c], 1e-9) / n
        cells = {}
        for t in self.tris:
            b0 = int((min(p[b] for p in t) - lo[b]) / cb)
            b1 = int((max(p[b] for p in t) - lo[b]) / cb)
            c0 = int((min(p[c] for p in t) - lo[c]) / cc)
            c1 = int((max(p[c] for p in t) - lo[c]) / cc)
            for i in range(b0, b1 + 1):
                for j in range(c0, c1 + 1):
                    cells.setdefault((i, j), []).append(t)
        self._grids[axis] = (b, c, lo, cb, cc, cells)
        return self._grids[axis]

    def _winding(self, q, axis):
        """Signed crossings of the ray from q along +axis (winding number of a closed mesh)."""
        b, c, lo, cb, cc, cells = self._grid(axis)
        qb, qc = q[b] + 1.234567e-6, q[c] + 2.345678e-6   # off any vertex or edge
        tris = cells.get((int((qb - lo[b]) / cb), int((qc - lo[c]) / cc)), [])
        w = 0
        for t in tris:
            (a0, a1, a2) = ((p[b], p[c]) for p in t)
            d = (a1[0] - a0[0]) * (a2[1] - a0[1]) - (a1[1] - a0[1]) * (a2[0] - a0[0])
            if d == 0:
                continue
            l1 = ((a1[0] - qb) * (a2[1] - qc) - (a1[1] - qc) * (a2[0] - qb)) / d
            l2 = ((a2[0] - qb) * (a0[1] - qc) - (a2[1] - qc) * (a0[0] - qb)) / d
            l3 = 1 - l1 - l2
            if l1 < 0 or l2 < 0 or l3 < 0:
                continue
            x = l1 * t[0][axis] + l2 * t[1][axis] + l3 * t[2][axis]
            if x > q[axis]:
                # crossing sign: normal component along axis (right-handed b, c, axis order)
                sgn = 1 if d > 0 else -1
                if (b, c) == (0, 2):  # y axis: (z, x) is the right-handed pair, (x, z) is not
                    sgn = -sgn
                w += sgn
        return w


# ---- checks ------------------------------------------------------------------------------------

def floating_allowed(path):
    """Globs from '# check_patches: floating GLOB...' lines: patches meant to lie off the
    collision geometry (e.g. a guitar's strings)."""
    globs = []
    with open(path) as f:
        for line in f:
            m = re.match(r"\s*#\s*check_patches:\s*floating\s+(.*)", line)
            if m:
                globs += m.group(1).split()
    return globs


def check_object(doc, label):
    import fnmatch
    name = doc["name"]
    floating_ok = floating_allowed(doc["_file"])
    pts = patches_mm(doc)
    units = doc["_units"]
    solids = [Solid(s, units) for s in (doc.get("collision") or [])]
    checkable = [s for s in solids if s.kind not in (None, "patches")]
    names = [p[0] for p in pts]
    print("%s: object '%s', %d patches, %d collision solids" % (label, name, len(pts), len(solids)))
    if len(set(names)) != len(names):
        fail("%s: duplicate patch names" % name)
    for s in solids:
        if s.kind != "mesh":
            continue
        if s.vol <= 0:
            fail("%s: mesh %s is oriented inwards (signed volume %.1f)" % (name, s.mesh_file, s.vol))
        if s.inconsistent:
            fail("%s: mesh %s: %d edges used twice in the same direction (faces flipped)"
                 % (name, os.path.basename(s.mesh_file), s.inconsistent))
        print("  mesh %s: %d triangles, volume %.1f cm^3%s" % (
            os.path.basename(s.mesh_file), len(s.tris), s.vol / 1000,
            ", %d open edges" % s.open_edges if s.open_edges else ", closed"))
    for pname, rows in pts:
        flat = [q for r in rows for q in r]
        lo = [min(q[i] for q in flat) for i in range(3)]
        hi = [max(q[i] for q in flat) for i in range(3)]
        scale = sum((hi[i] - lo[i]) ** 2 for i in range(3))
        ns = [g.norm(g.normal(rows, a / 32, b / 32)) for a in range(33) for b in range(33)]
        if min(ns) <= 1e-9 * scale:
            fail("%s: patch %s: normal vanishes somewhere on [0,1]^2" % (name, pname))
            continue
        if min(ns) < 1e-3 * max(ns):
            print("  warn %s: normal of %s varies by a factor %.0f" % (name, pname, max(ns) / min(ns)))
        if not checkable:
            continue
        counts = {"out": 0, "reversed": 0, "buried": 0, "floating": 0}
        for a in range(7):
            for b in range(7):
                u, v = (a + 0.5) / 7, (b + 0.5) / 7
                p = g.evaluate(rows, u, v)
                n = g.unit(g.normal(rows, u, v))
                seen = set()
                verdict = None
                for e in (0.3, 0.1, 0.03):
                    front = any(s.inside(g.add(p, g.mul(e, n))) for s in checkable)
                    back = any(s.inside(g.sub(p, g.mul(e, n))) for s in checkable)
                    if back and not front:
                        verdict = "out"
                    elif front and not back:
                        verdict = "reversed"
                    if verdict:
                        break
                    seen.add("buried" if front else "floating")
                if not verdict:
                    verdict = "buried" if "buried" in seen else "floating"
                counts[verdict] += 1
        total = sum(counts.values())
        may_float = any(fnmatch.fnmatchcase(pname, gl) for gl in floating_ok)
        if may_float and counts["floating"] == total:
            print("  ok   %-24s deg %dx%d  off the collision geometry (allowed)"
                  % (pname, len(rows) - 1, len(rows[0]) - 1))
            continue
        ok = counts["reversed"] == 0 and counts["floating"] == 0 and counts["out"] > 0
        status = "ok  " if ok else ("FLIP" if counts["reversed"] > total // 2 else "??? ")
        area = sum(ns) / len(ns)
        extra = "".join(", %d %s" % (counts[k], k) for k in ("buried", "reversed", "floating") if counts[k])
        print("  %s %-24s deg %dx%d  %2d/%d outward%s" % (status, pname, len(rows) - 1, len(rows[0]) - 1,
                                                         counts["out"], total, extra))
        if not ok:
            fail("%s: patch %s: %d of %d samples point out of the object%s" % (name, pname, counts["out"], total, extra))
    return set(names)


STAGE_KEYS = {
    "solve": {"sigma", "order", "max_time", "max_boxes", "threads", "seed", "eliminate_positions"},
    "optimize": {"synergies", "atlas_radius", "epsilon", "max_charts", "threads", "seed", "max_time"},
    "comply": {"stiffness_joint", "stiffness_contact", "friction", "torque_min", "torque_max",
               "configuration", "max_time"},
    "plan": {"rho_a", "neighbours", "samples", "n_a", "n_h", "strategy", "seed", "max_time", "pmds",
             "postures", "start", "goal"},
}
INDICES = {"force_closure", "manipulability", "isotropy", "grasp_volume"}


def check_task(doc, label):
    name = doc.get("name")
    try:
        hand = reference(doc["hand"])
    except FileNotFoundError as e:
        print("%s: task '%s': hand not available (%s); contacts not checked against it" % (label, name, e))
        hand = None
    obj = reference(doc["object"])
    hp = {p["name"] for p in (hand.get("patches") or [])} if hand else None
    op = {p["name"] for p in (obj.get("patches") or [])}
    contacts = doc.get("contacts") or []
    print("%s: task '%s' (%s on %s), %d contacts" % (label, name, hand["name"] if hand else "?", obj["name"],
                                                     len(contacts)))
    seen = set()
    for c in contacts:
        h, o = c["hand"], c["object"]
        reg = c.get("region")
        print("    %-12s -> %-22s%s" % (h, o, "  region %s" % reg if reg else ""))
        if hp is not None and h not in hp:
            fail("%s: hand has no patch '%s'" % (name, h))
        if o not in op:
            fail("%s: object has no patch '%s'" % (name, o))
        if (h, o) in seen:
            fail("%s: duplicate contact %s~%s" % (name, h, o))
        seen.add((h, o))
        for k, r in (reg or {}).items():
            if k not in ("s", "t") or not (0 <= float(r[0]) < float(r[1]) <= 1):
                fail("%s: bad region %s: %s" % (name, k, r))
    for k in (doc.get("quality") or {}).get("criteria", []):
        if k["index"] not in INDICES:
            fail("%s: unknown quality index %s" % (name, k["index"]))
    for st, params in (doc.get("stages") or {}).items():
        if st not in STAGE_KEYS:
            fail("%s: unknown stage %s" % (name, st))
            continue
        for k in (params or {}):
            if k not in STAGE_KEYS[st]:
                fail("%s: unknown key %s in stage %s" % (name, k, st))
    if not doc.get("description"):
        fail("%s: no description" % name)


def main(argv):
    files = argv[1:] or sorted(glob.glob(os.path.join(ROOT, "specs", "objects", "*.yaml")) +
                               glob.glob(os.path.join(ROOT, "specs", "tasks", "**", "*.yaml"), recursive=True) +
                               glob.glob(os.path.join(ROOT, "examples", "*.yaml")))
    for f in files:
        label = os.path.relpath(os.path.abspath(f), ROOT)
        try:
            doc = load(os.path.abspath(f))
            kind = doc.get("kind")
            if kind == "object":
                check_object(doc, label)
            elif kind == "task":
                check_task(doc, label)
            elif kind == "hand":
                print("%s: hand '%s', patches %s" % (label, doc["name"],
                                                     ", ".join(p["name"] for p in doc.get("patches") or [])))
            else:
                print("%s: kind %s not checked" % (label, kind))
        except Exception as e:  # report and go on
            fail("%s: %s: %s" % (label, type(e).__name__, e))
    print("\n%d problem(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
