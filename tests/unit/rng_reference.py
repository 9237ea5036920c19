#!/usr/bin/env python3
"""Known-answer vectors for cli/rng.cpp, computed independently in Python
from the published algorithm descriptions (tests/unit/test_rng.cpp holds the
printed numbers; run `python3 tests/unit/rng_reference.py` to regenerate).

- SplitMix64: Steele, Lea, Flood (OOPSLA 2014): state += 0x9E3779B97F4A7C15,
  z = (z ^ z>>30) * 0xBF58476D1CE4E5B9, z = (z ^ z>>27) * 0x94D049BB133111EB,
  z ^ z>>31.
- xoshiro256**: Blackman, Vigna (ACM TOMS 2021): out = rotl(s1*5, 7)*9,
  t = s1<<17, s2^=s0, s3^=s1, s1^=s2, s0^=s3, s2^=t, s3 = rotl(s3, 45).
- Marsaglia polar with Python's math.log (a different logarithm from the
  C++ one, so the normals agree to rounding, not bit for bit).
"""
import math

M = (1 << 64) - 1


def splitmix(state):
    state = (state + 0x9E3779B97F4A7C15) & M
    z = state
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M
    return state, z ^ (z >> 31)


def rotl(x, k):
    return ((x << k) | (x >> (64 - k))) & M


class Xoshiro:
    def __init__(self, s):
        self.s = list(s)

    def next(self):
        s = self.s
        r = (rotl((s[1] * 5) & M, 7) * 9) & M
        t = (s[1] << 17) & M
        s[2] ^= s[0]
        s[3] ^= s[1]
        s[1] ^= s[2]
        s[0] ^= s[3]
        s[2] ^= t
        s[3] = rotl(s[3], 45)
        return r


def seeded(seed, stream):
    sm = seed ^ ((stream * 0xD1B54A32D192ED03) & M)
    st = []
    for _ in range(4):
        sm, z = splitmix(sm)
        st.append(z)
    return Xoshiro(st)


def normals(g, n):
    out = []
    while len(out) < n:
        while True:
            u = 2.0 * ((g.next() >> 11) * 2.0 ** -53) - 1.0
            v = 2.0 * ((g.next() >> 11) * 2.0 ** -53) - 1.0
            s = u * u + v * v
            if 0.0 < s < 1.0:
                break
        f = math.sqrt(-2.0 * math.log(s) / s)
        out += [u * f, v * f]
    return out[:n]


if __name__ == "__main__":
    st = 1234567
    print("splitmix64(1234567):", end="")
    for _ in range(5):
        st, z = splitmix(st)
        print(" %dULL," % z, end="")
    print()
    g = Xoshiro([1, 2, 3, 4])
    print("xoshiro256** state {1,2,3,4}:", [g.next() for _ in range(6)])
    g = seeded(42, 0)
    print("rng(42, 0) u64:", ["%dULL" % g.next() for _ in range(4)])
    g = seeded(42, 7)
    print("rng(42, 7) u64:", ["%dULL" % g.next() for _ in range(2)])
    g = seeded(42, 0)
    print("rng(42, 0) normals:", ["%.17g" % x for x in normals(g, 6)])
