#!/usr/bin/env python3
"""Write the bench scene's sphere positions as LIGGGHTS commands (one `create_atoms 1 single`).

The same numbers as demcal's refsolver::bench_positions (refsolver/include/demcal/refsolver/
bench.hpp), bit for bit: sphere k sits at layer l = k // n^2, row j = (k % n^2) // n, column
i = k % n, with n = ceil(sqrt(N / 10)), at
    x = (i + 0.5) 7.5 mm + Jx,  y = (j + 0.5) 7.5 mm + Jy,  z = 4 mm + l 7.5 mm + Jz,
the jitters J = 0.7 mm (2u - 1), u = (next() >> 11) 2^-53, drawn in the order x, y, z from one
SplitMix64 stream seeded with 12345. Python floats are IEEE doubles and each expression is
evaluated in the same order as in C++, and repr() prints the shortest round-trip text.

Usage: gen_positions.py N > positions_N.lmp
"""
import math
import sys

MASK = (1 << 64) - 1


class SplitMix64:
    def __init__(self, seed):
        self.state = seed & MASK

    def next(self):
        self.state = (self.state + 0x9E3779B97F4A7C15) & MASK
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        return z ^ (z >> 31)

    def uniform(self):
        return float(self.next() >> 11) * 2.0 ** -53


def positions(count, seed=12345):
    n = math.ceil(math.sqrt(count / 10.0))
    rng = SplitMix64(seed)
    for k in range(count):
        l, j, i = k // (n * n), (k % (n * n)) // n, k % n
        jx = 0.7e-3 * (2.0 * rng.uniform() - 1.0)
        jy = 0.7e-3 * (2.0 * rng.uniform() - 1.0)
        jz = 0.7e-3 * (2.0 * rng.uniform() - 1.0)
        yield ((i + 0.5) * 7.5e-3 + jx, (j + 0.5) * 7.5e-3 + jy, 4e-3 + l * 7.5e-3 + jz)


def main():
    if len(sys.argv) != 2 or not sys.argv[1].isdigit() or int(sys.argv[1]) < 1:
        sys.exit("usage: gen_positions.py N  (N >= 1 spheres)")
    count = int(sys.argv[1])
    out = [f"# {count} bench spheres (gen_positions.py)"]
    for x, y, z in positions(count):
        out.append(f"create_atoms 1 single {x!r} {y!r} {z!r} units box")
    sys.stdout.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
