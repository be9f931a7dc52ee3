#!/usr/bin/env python3
"""Writes the regression corpus test/fuzz/corpus/: small inputs of the kinds
that crashed, hung, allocated without bound or reported NaN as success in the
generated-input run of issue 23 (truncated files, bad or huge indices and
counts, non-finite and extreme coordinates, repeated, flipped and zero-area
faces, tiny closed meshes, two components, Moebius and Klein surfaces,
slivers, binary garbage). Each file is run through gcparam by ctest
(test/CMakeLists.txt); scripts/fuzz.sh seeds the fuzzer with them.

    python3 test/fuzz/make_corpus.py [FOLDER]
"""
import math
import os
import random
import struct
import sys

out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "corpus")
os.makedirs(out, exist_ok=True)


def write(name, data):
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(out, name), mode) as f:
        f.write(data)


def off(points, faces, header=None):
    lines = [header or "OFF", f"{len(points)} {len(faces)} 0"]
    lines += [" ".join(repr(float(c)) if not isinstance(c, str) else c for c in p) for p in points]
    lines += [" ".join(str(i) for i in [len(f)] + list(f)) for f in faces]
    return "\n".join(lines) + "\n"


def torus(n=8, m=6, R=2.0, r=0.7, scale=1.0):
    points = [((R + r * math.cos(2 * math.pi * j / m)) * math.cos(2 * math.pi * i / n) * scale,
               (R + r * math.cos(2 * math.pi * j / m)) * math.sin(2 * math.pi * i / n) * scale,
               r * math.sin(2 * math.pi * j / m) * scale) for i in range(n) for j in range(m)]
    faces = []
    for i in range(n):
        for j in range(m):
            a, b = i * m + j, ((i + 1) % n) * m + j
            c, d = ((i + 1) % n) * m + (j + 1) % m, i * m + (j + 1) % m
            faces += [(a, b, c), (a, c, d)]
    return points, faces


def strip(n=10, twist=True, closed_as_klein=False):
    """A Moebius strip (twist), or a Klein bottle made of a tube whose ends
    are glued with a reflection."""
    if closed_as_klein:
        n, m = 8, 6
        points = [(i, math.cos(2 * math.pi * j / m), math.sin(2 * math.pi * j / m)) for i in range(n) for j in range(m)]
        faces = []
        for i in range(n):
            for j in range(m):
                a, d = i * m + j, i * m + (j + 1) % m
                if i + 1 < n:
                    b, c = (i + 1) * m + j, (i + 1) * m + (j + 1) % m
                else:  # the last ring glued to the first one reflected
                    b, c = (m - j) % m, (m - j - 1) % m
                faces += [(a, b, c), (a, c, d)]
        return points, faces
    points = []
    for i in range(n):
        t = 2 * math.pi * i / n
        for s in (-0.3, 0.3):
            w = s * math.cos(t / 2)
            points.append(((1 + w) * math.cos(t), (1 + w) * math.sin(t), s * math.sin(t / 2)))
    faces = []
    for i in range(n):
        a, b = 2 * i, 2 * i + 1
        if i + 1 < n:
            c, d = 2 * i + 2, 2 * i + 3
        else:
            c, d = 1, 0  # the half twist
        faces += [(a, c, b), (b, c, d)]
    return points, faces


tetra = ([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)], [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)])
octa = ([(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)],
        [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)])
bipyramid = ([(1, 0, 0), (-0.5, 0.8, 0), (-0.5, -0.8, 0), (0, 0, 1), (0, 0, -1)],
             [(0, 1, 3), (1, 2, 3), (2, 0, 3), (1, 0, 4), (2, 1, 4), (0, 2, 4)])
back_to_back = ([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2), (0, 2, 1)])
tp, tf = torus()

# Tiny closed meshes (the pinned-vertex overflow of the dipole maps).
write("tetrahedron.off", off(*tetra))
write("octahedron.off", off(*octa))
write("bipyramid.off", off(*bipyramid))
write("two_triangles_back_to_back.off", off(*back_to_back))
write("torus.off", off(tp, tf))

# Truncated files, bad counts and indices.
full = off(tp, tf)
write("truncated_torus.off", full[: len(full) // 2])
write("truncated_header.off", "OFF\n96")
write("huge_counts.off", "OFF\n999999999 999999999 0\n0 0 0\n")
write("negative_counts.off", "OFF\n-4 -4 0\n0 0 0\n")
write("face_index_out_of_range.off", off(tetra[0], [(0, 1, 2), (0, 1, 7)]))
write("face_index_negative.off", off(tetra[0], [(0, 1, 2), (0, -1, 3)]))
write("face_index_huge.off", off(tetra[0], [(0, 1, 2), (0, 18446744073709551617, 3)]))
write("face_vertex_count_huge.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n4000000000 0 1 2\n")
write("face_color_overflow.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 " + " ".join(["255"] * 300) + "\n")
write("binary_huge_counts.off", b"OFF BINARY\n" + struct.pack(">iii", 2**31 - 1, 2**31 - 1, 0) + b"\0" * 24)
write("binary_negative_counts.off", b"OFF BINARY\n" + struct.pack(">iii", -5, 7, 0) + b"\0" * 24)
write("ply_huge_list.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n")
write("ply_binary_huge_list.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
      b"property float y\nproperty float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n"
      + struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<I", 4000000000) + struct.pack("<3i", 0, 1, 2))
write("ply_huge_element.ply", "ply\nformat ascii 1.0\nelement vertex 999999999999\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n0 0 0\n")
write("obj_index_zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")
write("obj_index_relative_out.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -9\n")
write("obj_texture_slashes.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1/1 2//1 3/\n")
write("stl_truncated.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n")
write("stl_binary_huge_count.stl", b"\0" * 80 + struct.pack("<I", 2**32 - 1) + b"\0" * 50)
write("gocad_bad_index.ts", "GOCAD TSurf 1\nHEADER {\nname:t\n}\nTFACE\nVRTX 1 0 0 0\nVRTX 2 1 0 0\n"
      "VRTX 3 0 1 0\nTRGL 1 2 99\nEND\n")

# Non-finite and extreme coordinates.
for name, value in (("nan", "nan"), ("inf", "inf"), ("minus_inf", "-inf"), ("1e300", "1e300")):
    p = [list(map(repr, q)) for q in tp]
    p[5][1] = value
    write(f"torus_{name}_coordinate.off", off(p, tf))
write("torus_scaled_1e-150.off", off(*torus(scale=1e-150)))
write("torus_scaled_1e150.off", off(*torus(scale=1e150)))
write("torus_scaled_1e-300.off", off(*torus(scale=1e-300)))
write("torus_coordinate_overflow_1e400.off", off([list(map(repr, q)) for q in tp[:-1]] + [["1e400", "0", "0"]], tf))

# Repeated, flipped and zero-area faces.
write("torus_repeated_face.off", off(tp, tf + [tf[3]]))
write("torus_flipped_face.off", off(tp, [tuple(reversed(f)) if k == 7 else f for k, f in enumerate(tf)]))
zp = list(tp)
zp[tf[0][2]] = tuple((a + b) / 2 for a, b in zip(tp[tf[0][0]], tp[tf[0][1]]))  # face 0 collinear
write("torus_zero_area_face.off", off(zp, tf))
# Faces too small for double precision in a box of normal size (found by the
# fuzzer: a valid result with a NaN period matrix): the torus scaled by 1e-300
# with one point left at its unscaled place.
sp, sf = torus(scale=1e-300)
write("torus_1e-300_faces_in_unit_box.off", off([tp[0]] + sp[1:], sf))
write("face_repeats_vertex.off", off(tetra[0], [(0, 0, 1)] + tetra[1]))
write("all_points_equal.off", off([(1, 1, 1)] * 4, tetra[1]))

# Topology: two components, isolated vertices, non-orientable surfaces.
write("two_tetrahedra.off", off(tetra[0] + [(x + 3, y, z) for x, y, z in tetra[0]],
                               tetra[1] + [tuple(i + 4 for i in f) for f in tetra[1]]))
write("isolated_vertices.off", off(tp + [(9, 9, 9), (8, 8, 8)], tf))
write("moebius.off", off(*strip()))
write("klein_bottle.off", off(*strip(closed_as_klein=True)))
write("single_triangle.off", off(tetra[0][:3], [(0, 1, 2)]))
write("no_faces.off", off(tetra[0], []))

# Slivers: a torus whose rings are squeezed to nearly nothing.
write("torus_slivers.off", off(*torus(n=8, m=6, r=1e-9)))
sp, sf = torus(n=40, m=3, R=1.0, r=1e-6)
write("torus_needles.off", off(sp, sf))

# Binary garbage under each extension.
rng = random.Random(23)
garbage = bytes(rng.randrange(256) for _ in range(700))
for ext in ("off", "obj", "ply", "stl", "ts"):
    write(f"garbage.{ext}", garbage)
write("garbage_after_off_header.off", b"OFF\n3 1 0\n" + garbage)
write("nul_bytes.obj", b"v 0 0 0\0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
