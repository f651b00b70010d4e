"""Small plain-Python geometry helpers shared by make_objects.py and check_patches.py.

Bezier patches are lists of rows (along u) of points (along v); points are 3-tuples.
No numpy: everything here is tiny.
"""
import math


def comb(n, k):
    return math.comb(n, k)


def bernstein(i, n, t):
    return comb(n, i) * t ** i * (1 - t) ** (n - i)


def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def mul(s, a):
    return tuple(s * x for x in a)


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a):
    return math.sqrt(dot(a, a))


def unit(a):
    n = norm(a)
    return mul(1.0 / n, a) if n > 0 else a


def _curve(points, t):
    n = len(points) - 1
    acc = (0.0, 0.0, 0.0)
    for i, p in enumerate(points):
        acc = add(acc, mul(bernstein(i, n, t), p))
    return acc


def _curve_d(points, t):
    n = len(points) - 1
    if n == 0:
        return (0.0, 0.0, 0.0)
    acc = (0.0, 0.0, 0.0)
    for i in range(n):
        acc = add(acc, mul(n * bernstein(i, n - 1, t), sub(points[i + 1], points[i])))
    return acc


def evaluate(rows, u, v):
    """p(u, v); rows[i][j] = b_ij."""
    col = [_curve(r, v) for r in rows]
    return _curve(col, u)


def derivatives(rows, u, v):
    """(p, p_u, p_v)."""
    col = [_curve(r, v) for r in rows]
    dcol = [_curve_d(r, v) for r in rows]
    return _curve(col, u), _curve_d(col, u), _curve(dcol, u)


def normal(rows, u, v):
    _, pu, pv = derivatives(rows, u, v)
    return cross(pu, pv)


def _split_curve(points, t):
    """de Casteljau: control points of [0,t] and [t,1]."""
    left, right = [], []
    pts = list(points)
    while pts:
        left.append(pts[0])
        right.append(pts[-1])
        pts = [add(mul(1 - t, a), mul(t, b)) for a, b in zip(pts, pts[1:])]
    return left, right[::-1]


def _restrict_curve(points, t0, t1):
    _, right = _split_curve(points, t0)
    if t1 >= 1:
        return right
    s = (t1 - t0) / (1 - t0)
    left, _ = _split_curve(right, s)
    return left


def restrict(rows, u0, u1, v0=0.0, v1=1.0):
    """The same surface on [u0,u1] x [v0,v1], reparametrised to [0,1]^2."""
    rows = [_restrict_curve(r, v0, v1) for r in rows]
    cols = list(zip(*rows))
    cols = [_restrict_curve(list(c), u0, u1) for c in cols]
    return [list(r) for r in zip(*cols)]


def flip_v(rows):
    """Reverse the v direction (flips the normal)."""
    return [list(reversed(r)) for r in rows]


def transform(rows, f):
    return [[f(p) for p in r] for r in rows]


# ---- circle arcs -------------------------------------------------------------------------

def arc_cubic(a0, a1):
    """Standard cubic Bezier approximation of the unit-circle arc from angle a0 to a1 (rad):
    handles of length k = 4/3 tan((a1-a0)/4) (0.5523 for a quarter circle). 2D points."""
    k = 4.0 / 3.0 * math.tan((a1 - a0) / 4.0)
    c0, s0, c1, s1 = math.cos(a0), math.sin(a0), math.cos(a1), math.sin(a1)
    return [(c0, s0), (c0 - k * s0, s0 + k * c0), (c1 + k * s1, s1 - k * c1), (c1, s1)]


def _solve(A, b):
    n = len(A)
    M = [row[:] + [bb] for row, bb in zip(A, b)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(M[r][c]))
        M[c], M[p] = M[p], M[c]
        for r in range(n):
            if r != c:
                f = M[r][c] / M[c][c]
                for k in range(c, n + 1):
                    M[r][k] -= f * M[c][k]
    return [M[i][n] / M[i][i] for i in range(n)]


def arc_fit(a0, a1, degree, samples=400):
    """Least-squares polynomial Bezier fit of degree `degree` to the unit-circle arc a0..a1
    (uniform angle parametrisation, end points interpolated). For arcs wider than a quarter."""
    ts = [k / samples for k in range(samples + 1)]
    n = degree
    comps = []
    for f in (math.cos, math.sin):
        P0, Pn = f(a0), f(a1)
        A = [[0.0] * (n - 1) for _ in range(n - 1)]
        b = [0.0] * (n - 1)
        for t in ts:
            y = f(a0 + (a1 - a0) * t) - P0 * bernstein(0, n, t) - Pn * bernstein(n, n, t)
            B = [bernstein(i, n, t) for i in range(1, n)]
            for i in range(n - 1):
                b[i] += B[i] * y
                for j in range(n - 1):
                    A[i][j] += B[i] * B[j]
        comps.append([P0] + _solve(A, b) + [Pn])
    return list(zip(*comps))


# ---- meshes ------------------------------------------------------------------------------

class Mesh:
    def __init__(self):
        self.vertices = []
        self.faces = []

    def vertex(self, p):
        self.vertices.append(tuple(float(x) for x in p))
        return len(self.vertices) - 1

    def face(self, *idx):
        self.faces.append(tuple(idx))

    def grid(self, pts, close_u=False, close_v=False):
        """Quads over a grid pts[i][j] (i along u, j along v), outward = (d/du) x (d/dv)."""
        nu, nv = len(pts), len(pts[0])
        ids = [[self.vertex(p) for p in row] for row in pts]
        iu = nu if close_u else nu - 1
        jv = nv if close_v else nv - 1
        for i in range(iu):
            for j in range(jv):
                a, b = ids[i][j], ids[(i + 1) % nu][j]
                c, d = ids[(i + 1) % nu][(j + 1) % nv], ids[i][(j + 1) % nv]
                self.face(a, b, c, d)

    def patch(self, rows, n=16):
        self.grid([[evaluate(rows, i / n, j / n) for j in range(n + 1)] for i in range(n + 1)])

    def revolve(self, profile, segments=96):
        """Solid of revolution about z. profile: (r, z) from the bottom axis point to the top axis
        point, going outwards first (counter-clockwise in the r-z half plane seen from -y).
        Points with r == 0 become poles."""
        rings = []
        for r, z in profile:
            if r == 0:
                rings.append([self.vertex((0.0, 0.0, z))])
            else:
                rings.append([self.vertex((r * math.cos(2 * math.pi * k / segments),
                                           r * math.sin(2 * math.pi * k / segments), z))
                              for k in range(segments)])
        for lo, hi in zip(rings, rings[1:]):
            for k in range(segments):
                k1 = (k + 1) % segments
                if len(lo) == 1 and len(hi) == 1:
                    continue
                if len(lo) == 1:
                    self.face(lo[0], hi[k1], hi[k])  # pole below: fan facing down
                elif len(hi) == 1:
                    self.face(lo[k], lo[k1], hi[0])  # pole above: fan facing up
                else:
                    self.face(lo[k], lo[k1], hi[k1], hi[k])

    def extrude(self, outline, z0, z1):
        """Prism over a closed counter-clockwise polygon outline [(x, y)], from z0 to z1."""
        n = len(outline)
        bot = [self.vertex((x, y, z0)) for x, y in outline]
        top = [self.vertex((x, y, z1)) for x, y in outline]
        for k in range(n):
            k1 = (k + 1) % n
            self.face(bot[k], bot[k1], top[k1], top[k])
        self.face(*reversed(bot))
        self.face(*top)

    def triangles(self):
        for f in self.faces:
            for k in range(1, len(f) - 1):
                yield (self.vertices[f[0]], self.vertices[f[k]], self.vertices[f[k + 1]])

    def signed_volume(self):
        return sum(dot(a, cross(b, c)) for a, b, c in self.triangles()) / 6.0

    def write_off(self, path, header=()):
        with open(path, "w") as out:
            out.write("OFF\n")
            for line in header:
                out.write("# %s\n" % line)
            out.write("%d %d 0\n" % (len(self.vertices), len(self.faces)))
            for p in self.vertices:
                out.write("%s %s %s\n" % tuple(fmt(x, 4) for x in p))
            for f in self.faces:
                out.write("%d %s\n" % (len(f), " ".join(str(i) for i in f)))


def read_off(path):
    m = Mesh()
    with open(path) as f:
        tokens = []
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                tokens.extend(line.split())
    assert tokens[0] == "OFF", path
    nv, nf = int(tokens[1]), int(tokens[2])
    pos = 4
    for _ in range(nv):
        m.vertices.append(tuple(float(t) for t in tokens[pos:pos + 3]))
        pos += 3
    for _ in range(nf):
        k = int(tokens[pos])
        m.faces.append(tuple(int(t) for t in tokens[pos + 1:pos + 1 + k]))
        pos += 1 + k
    return m


def fmt(x, digits=3):
    """Readable number: rounded to `digits` decimals, no trailing zeros, no '-0'."""
    s = ("%." + str(digits) + "f") % x
    if "." in s:
        s = s.rstrip("0").rstrip(".")
    if s in ("-0", ""):
        s = "0"
    return s
