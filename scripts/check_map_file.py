#!/usr/bin/env python3
"""Checks a gcparam output file (--uv) independently of the library: reads it
back and counts faces of negative and zero orientation, with exact rational
arithmetic where the floating-point test is not conclusive.
  check_map_file.py sphere FILE  OBJ/OFF of a sphere map: sign of det(p0, p1, p2) of each chord triangle
  check_map_file.py uv FILE      OBJ with one vt per corner: orientation of each UV triangle, and max |vt|"""
import sys
from fractions import Fraction as Fr

def read_obj(path):
    V, VT, F = [], [], []
    with open(path) as f:
        for line in f:
            s = line.split()
            if not s: continue
            if s[0] == 'v': V.append(tuple(float(x) for x in s[1:4]))
            elif s[0] == 'vt': VT.append(tuple(float(x) for x in s[1:3]))
            elif s[0] == 'f':
                F.append([tuple(int(t) - 1 if t else None for t in (c.split('/') + [''])[:2]) for c in s[1:]])
    return V, VT, F

def read_off(path):
    toks = open(path).read().split()
    assert toks[0].endswith('OFF')
    nv, nf = int(toks[1]), int(toks[2]); i = 4
    V = []
    for _ in range(nv):
        V.append(tuple(float(x) for x in toks[i:i+3])); i += 3
    F = []
    for _ in range(nf):
        k = int(toks[i]); F.append([(int(t), None) for t in toks[i+1:i+1+k]]); i += 1 + k
    return V, [], F

def det3(a, b, c):
    return (a[0]*(b[1]*c[2]-b[2]*c[1]) - a[1]*(b[0]*c[2]-b[2]*c[0]) + a[2]*(b[0]*c[1]-b[1]*c[0]))

def sign_exact3(a, b, c):
    d = det3(a, b, c)
    bound = 1e-14 * (sum(map(abs, a)) * sum(map(abs, b)) * sum(map(abs, c)))
    if abs(d) > bound: return 1 if d > 0 else -1
    d = det3(*[tuple(Fr(x) for x in p) for p in (a, b, c)])
    return (d > 0) - (d < 0)

def orient2(a, b, c):
    d = (b[0]-a[0])*(c[1]-a[1]) - (b[1]-a[1])*(c[0]-a[0])
    bound = 1e-14 * (abs(b[0]-a[0]) + abs(c[0]-a[0])) * (abs(b[1]-a[1]) + abs(c[1]-a[1])) + 1e-300
    if abs(d) > bound: return 1 if d > 0 else -1
    A = [tuple(Fr(x) for x in p) for p in (a, b, c)]
    d = (A[1][0]-A[0][0])*(A[2][1]-A[0][1]) - (A[1][1]-A[0][1])*(A[2][0]-A[0][0])
    return (d > 0) - (d < 0)

def main():
    kind, path = sys.argv[1], sys.argv[2]
    V, VT, F = read_off(path) if path.endswith('.off') else read_obj(path)
    neg = zero = 0; nan = 0; outside = 0; worst_r = 0.0
    import math
    if kind == 'sphere':
        for p in V:
            if any(math.isnan(x) for x in p): nan += 1
            worst_r = max(worst_r, abs(math.sqrt(sum(x*x for x in p)) - 1))
        if nan: print(f'nan {nan}'); return
        solid = 0.0
        for f in F:
            a, b, c = (V[f[i][0]] for i in range(3))
            s = sign_exact3(a, b, c)
            neg += s < 0; zero += s == 0
        print(f'faces {len(F)} negative {neg} zero {zero} max||p|-1| {worst_r:.3g}')
    else:
        for p in VT:
            if any(math.isnan(x) for x in p): nan += 1
        if nan: print(f'nan {nan}'); return
        rmax = max(math.hypot(*p) for p in VT) if VT else 0
        for f in F:
            a, b, c = (VT[f[i][1]] for i in range(3))
            s = orient2(a, b, c)
            neg += s < 0; zero += s == 0
        print(f'faces {len(F)} negative {neg} zero {zero} max|uv| {rmax:.17g}')
main()
