"""Writes a torus of revolution (R = 3, r = 1) on an n x m grid, split into
2 n m triangles, as an OFF file with 17 significant digits: the large genus-1
inputs of benchmark/RESULTS.md ("The AMG solver").

    /usr/bin/python3 benchmark/make_torus_off.py N M FILE.off
"""
import sys, numpy as np
n, m, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
R, r = 3.0, 1.0
u = np.arange(n) * 2*np.pi/n; v = np.arange(m) * 2*np.pi/m
U, Vv = np.meshgrid(u, v, indexing='ij')
P = np.stack([(R + r*np.cos(Vv))*np.cos(U), (R + r*np.cos(Vv))*np.sin(U), r*np.sin(Vv)], -1).reshape(-1, 3)
i, j = np.meshgrid(np.arange(n), np.arange(m), indexing='ij')
a = i*m + j; b = ((i+1)%n)*m + j; c = ((i+1)%n)*m + (j+1)%m; d = i*m + (j+1)%m
F = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
with open(out, 'w') as f:
    f.write(f"OFF\n{len(P)} {len(F)} 0\n")
    np.savetxt(f, P, fmt='%.17g')
    np.savetxt(f, np.hstack([np.full((len(F), 1), 3), F]), fmt='%d')
