"""numpy's vectorised evaluation of the axis-angle identity at N random points (|r| = 1), the
peer of `derivcheck spot bench/workloads/axis_angle.deriv --points N` (scripts/bench, row
"spot"). Both sides as derivcheck defines them: R_Q(q) = the matrix of p -> vec(q p q^-1), here
in its closed form (1/|q|^2)((w^2 - v.v) I3 + 2 v v^T + 2 w S(v)), and
I3 + sin(theta) S(r) + (1 - cos(theta)) S(r)^2. Sampling is included, as in derivcheck's figure.
Prints "spot<TAB>median wall<TAB>median CPU<TAB>runs<TAB>note"."""
import sys
import time

import numpy as np


def skew(x):
    s = np.zeros(x.shape[:-1] + (3, 3))
    s[..., 0, 1], s[..., 0, 2] = -x[..., 2], x[..., 1]
    s[..., 1, 0], s[..., 1, 2] = x[..., 2], -x[..., 0]
    s[..., 2, 0], s[..., 2, 1] = -x[..., 1], x[..., 0]
    return s


def once(n, rng):
    theta = rng.uniform(-2, 2, n)
    r = rng.normal(size=(n, 3))
    r /= np.linalg.norm(r, axis=1)[:, None]
    w, v = np.cos(theta / 2), np.sin(theta / 2)[:, None] * r
    eye = np.eye(3)
    n2 = w * w + np.einsum("ij,ij->i", v, v)
    lhs = ((w * w - np.einsum("ij,ij->i", v, v))[:, None, None] * eye + 2 * v[:, :, None] * v[:, None, :]
           + 2 * w[:, None, None] * skew(v)) / n2[:, None, None]
    s = skew(r)
    rhs = eye + np.sin(theta)[:, None, None] * s + (1 - np.cos(theta))[:, None, None] * (s @ s)
    d = np.abs(lhs - rhs)
    return float(np.max(d / np.maximum(1, np.maximum(np.abs(lhs), np.abs(rhs)))))


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 1000000
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    rng = np.random.default_rng(1)
    wall, cpu, worst = [], [], 0.0
    for _ in range(runs):
        w0, c0 = time.perf_counter(), time.process_time()
        worst = once(n, rng)
        cpu.append(time.process_time() - c0)
        wall.append(time.perf_counter() - w0)
    wall.sort()
    cpu.sort()
    print(f"spot\t{wall[runs // 2]:.4f}\t{cpu[runs // 2]:.4f}\t{runs}\tnumpy {np.__version__}, {n} points, max rel {worst:.2g}")


if __name__ == "__main__":
    main()
