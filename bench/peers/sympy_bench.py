"""SymPy's figures for the table of docs/performance.md: the workloads of bench/workloads/,
decided the way a SymPy user would (expand or cancel the difference of the two sides to zero;
the last line of slide 20 reduced by |q|^2 = 1). Each workload runs in a child process with a
CPU-time limit; a workload past it is "killed". Prints "id<TAB>median wall<TAB>median CPU<TAB>runs
<TAB>note" per row (scripts/bench --peers). Usage: sympy_bench.py [--runs N] [--limit SECONDS]
[--only ID]."""
import multiprocessing as mp
import resource
import sys
import time

import sympy as sp


def quat(*c):
    return sp.Matrix(c)


def hamilton(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return sp.Matrix([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                      w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def skew(x):
    return sp.Matrix([[0, -x[2], x[1]], [x[2], 0, -x[0]], [-x[1], x[0], 0]])


def pair(s, v):
    return sp.Matrix([s, v[0], v[1], v[2]])


def zero(m, reduce=None):
    for e in m:
        e = sp.expand(e)
        if reduce is not None:
            e = sp.expand(reduce(e))
        if e != 0:
            return False
    return True


def slide20():
    q0, q1, q2, q3, p1, p2, p3 = sp.symbols("q0 q1 q2 q3 p1 p2 p3")
    v, p, I3 = sp.Matrix([q1, q2, q3]), sp.Matrix([p1, p2, p3]), sp.eye(3)
    dot = lambda a, b: (a.T * b)[0]
    cross = lambda a, b: a.cross(b)
    pure = lambda x: pair(0, x)
    lines = [
        hamilton(hamilton(pair(q0, v), pure(p)), pair(q0, -v)),
        hamilton(hamilton(pair(q0, v), pair(0, p)), pair(q0, -v)),
        hamilton(pair(q0, v), pair(dot(p, v), q0 * p - cross(p, v))),
        pair(q0 * dot(p, v) - dot(v, q0 * p - cross(p, v)),
             q0 * (q0 * p - cross(p, v)) + dot(p, v) * v + cross(v, q0 * p - cross(p, v))),
        pair(0, (q0**2 * I3 + q0 * skew(v) + v * v.T + q0 * skew(v) + skew(v)**2) * p),
        pair(0, (q0**2 * I3 + 2 * q0 * skew(v) + v * v.T + skew(v)**2) * p),
        pair(0, (I3 + 2 * q0 * skew(v) + 2 * skew(v)**2) * p),
    ]
    unit = lambda e: e.subs(q0**2, 1 - q1**2 - q2**2 - q3**2)
    for k in range(1, len(lines)):
        if not zero(lines[k - 1] - lines[k], unit if k == len(lines) - 1 else None):
            return f"step {k} not shown"
    return ""


def quaternions(k):
    return [sp.Matrix(sp.symbols(f"g{i}0 g{i}1 g{i}2 g{i}3")) for i in range(1, k + 1)]


def r_poly(a):
    w, v = a[0], sp.Matrix(a[1:])
    return (w * w - (v.T * v)[0]) * sp.eye(3) + 2 * v * v.T + 2 * w * skew(v)


def r_explicit(a):
    return r_poly(a) / (a.T * a)[0]


def compose(k, r, decide):
    gs = quaternions(k)
    prod = gs[0]
    for g in gs[1:]:
        prod = hamilton(prod, g)
    rhs = r(gs[0])
    for g in gs[1:]:
        rhs = rhs * r(g)
    return "" if decide(r(prod) - rhs) else "not shown"


def compose2_explicit():
    return compose(2, r_explicit, lambda m: all(sp.cancel(sp.together(e)) == 0 for e in m))


def compose6_polynomial():
    # ring arithmetic: the components as sparse polynomials of sympy.polys.rings
    names = [f"g{i}{c}" for i in range(1, 7) for c in range(4)]
    R, *gens = sp.ring(",".join(names), sp.QQ)
    gs = [gens[4 * i:4 * i + 4] for i in range(6)]

    def ham(a, b):
        w1, x1, y1, z1 = a
        w2, x2, y2, z2 = b
        return [w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2]

    def rot(a):
        w, x, y, z = a
        return [[w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
                [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
                [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z]]

    def mul(a, b):
        return [[sum((a[i][k] * b[k][j] for k in range(3)), R.zero) for j in range(3)] for i in range(3)]

    prod = gs[0]
    for g in gs[1:]:
        prod = ham(prod, g)
    rhs = rot(gs[0])
    for g in gs[1:]:
        rhs = mul(rhs, rot(g))
    lhs = rot(prod)
    return "" if all(lhs[i][j] - rhs[i][j] == 0 for i in range(3) for j in range(3)) else "not shown"


def compose6_rational():
    p = sp.Matrix(sp.symbols("p1 p2 p3"))

    def r(a):
        inv = sp.Matrix([a[0], -a[1], -a[2], -a[3]]) / (a.T * a)[0]
        image = hamilton(hamilton(a, pair(0, p)), inv)
        return sp.Matrix(3, 3, lambda i, j: sp.diff(image[i + 1], p[j]))

    return compose(6, r, lambda m: all(sp.cancel(sp.together(e)) == 0 for e in m))


WORKLOADS = {"slide20": slide20, "compose2_explicit": compose2_explicit, "compose6_polynomial": compose6_polynomial,
             "compose6_rational": compose6_rational}


def child(name, out, limit):
    # a CPU-time limit, not a wall-clock one: on a shared machine the load would decide
    resource.setrlimit(resource.RLIMIT_CPU, (int(limit), int(limit) + 1))
    w0, c0 = time.perf_counter(), time.process_time()
    note = WORKLOADS[name]()
    out.put((time.perf_counter() - w0, time.process_time() - c0, note))


def measure(name, runs, limit):
    wall, cpu, note = [], [], ""
    for _ in range(runs):
        out = mp.Queue()
        proc = mp.Process(target=child, args=(name, out, limit))
        proc.start()
        proc.join(20 * limit)  # the CPU limit ends it first, unless the machine is starved
        if proc.is_alive():
            proc.kill()
        proc.join()
        if proc.exitcode != 0:
            return f"{name}\t\t\t{len(wall) + 1}\tkilled after {limit:g} s of CPU (SymPy {sp.__version__})"
        w, c, note = out.get()
        wall.append(w)
        cpu.append(c)
        if c > limit / 4:  # a slow workload: one run says enough, five would take minutes
            break
    wall.sort()
    cpu.sort()
    return f"{name}\t{wall[len(wall) // 2]:.4f}\t{cpu[len(cpu) // 2]:.4f}\t{len(wall)}\tSymPy {sp.__version__}{' ' + note if note else ''}"


def main():
    args = sys.argv[1:]
    runs, limit, only = 5, 120.0, None
    while args:
        a = args.pop(0)
        if a == "--runs":
            runs = int(args.pop(0))
        elif a == "--limit":
            limit = float(args.pop(0))
        elif a == "--only":
            only = args.pop(0)
    for name in WORKLOADS:
        if only is None or only == name:
            print(measure(name, runs, limit), flush=True)


if __name__ == "__main__":
    main()
