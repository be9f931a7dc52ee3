"""The AMG solver against CHOLMOD on large meshes (issue 25): gcparam's whole
pipeline with each solver on generated tori (genus 1) and on the double torus
with each triangle split into n x n (genus 2), and the AMG
solver on more MPI ranks. Prints one markdown table: per mesh and run, the
solver's setup (CHOLMOD's factorization or hypre's) and solves, the
pipeline's total (file reading excluded), the wall clock, the peak RSS of the
largest process and its bytes per face, AMG iterations, and the ratio of
each run's total to the CHOLMOD run's on the same mesh.

    /usr/bin/python3 benchmark/amg_scaling.py --gcparam build/examples/gcparam \\
        [--tori 1,4,10] [--double-torus-splits 16,32,40] [--ranks 1,2] [--work /tmp/amg]

Generated meshes are written to the work directory once and reused.
"""
import argparse, json, os, subprocess, sys

here = os.path.dirname(os.path.abspath(__file__))


def torus(millions, work):
    # n x m grid, 2 n m triangles, n = 2 m
    m = int(round((millions * 1e6 / 4) ** 0.5))
    path = os.path.join(work, "torus_%dx%d.off" % (2 * m, m))
    if not os.path.exists(path):
        subprocess.run([sys.executable, os.path.join(here, "make_torus_off.py"), str(2 * m), str(m), path], check=True)
    return path, "torus %d x %d" % (2 * m, m)


def split_uniformly(source, n, work):
    """Every triangle of the OBJ `source` split into n x n triangles by the
    regular grid of its barycentric coordinates (i, j, k) / n: the same
    surface, n^2 times the faces; n = 2^k gives the points of k midpoint
    splits."""
    path = os.path.join(work, "%s_n%d.off" % (os.path.splitext(os.path.basename(source))[0], n))
    if os.path.exists(path):
        return path
    import numpy as np
    points, faces = [], []
    for line in open(source):
        t = line.split()
        if t and t[0] == "v":
            points.append([float(x) for x in t[1:4]])
        elif t and t[0] == "f":
            faces.append([int(x.split("/")[0]) - 1 for x in t[1:]])
    P, F = np.array(points), np.array(faces, dtype=np.int64)
    sides = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    edges, which = np.unique(sides, axis=0, return_inverse=True)
    which = which.reshape(3, -1)
    # the n - 1 inner points of each edge (u, v), u < v, at u + s (v - u) / n, s = 1 .. n - 1
    edge_base = len(P)
    s = np.arange(1, n)[None, :, None] / n
    edge_points = (P[edges[:, 0]][:, None, :] * (1 - s) + P[edges[:, 1]][:, None, :] * s).reshape(-1, 3)
    inner_base = edge_base + len(edge_points)
    grid = [(i, j) for j in range(n + 1) for i in range(n + 1 - j)]
    local = {ij: q for q, ij in enumerate(grid)}
    index = np.empty((len(F), len(grid)), dtype=np.int64)
    inner, inner_points = [], []
    a, b, c = F[:, 0], F[:, 1], F[:, 2]

    def on_edge(side, start, t):  # the point at t / n from `start` along the face's side `side`
        e = which[side]
        forward = edges[e, 0] == start
        return edge_base + e * (n - 1) + np.where(forward, t, n - t) - 1

    for (i, j), q in local.items():
        k = n - i - j
        if (i, j) == (0, 0):
            index[:, q] = a
        elif (i, j) == (n, 0):
            index[:, q] = b
        elif (i, j) == (0, n):
            index[:, q] = c
        elif j == 0:
            index[:, q] = on_edge(0, a, i)
        elif k == 0:
            index[:, q] = on_edge(1, b, j)
        elif i == 0:
            index[:, q] = on_edge(2, c, k)
        else:
            inner.append(q)
            inner_points.append((k * P[a] + i * P[b] + j * P[c]) / n)
    # the inner points face by face, as a mesh's own numbering would keep them
    index[:, inner] = inner_base + np.arange(len(F) * len(inner)).reshape(len(F), len(inner))
    triangles = []
    for (i, j), q in local.items():
        if i + j < n:
            triangles.append(index[:, [q, local[(i + 1, j)], local[(i, j + 1)]]])
        if i + j < n - 1:
            triangles.append(index[:, [local[(i + 1, j)], local[(i + 1, j + 1)], local[(i, j + 1)]]])
    P = np.concatenate([P, edge_points, np.stack(inner_points, 1).reshape(-1, 3)])
    F = np.stack(triangles, 1).reshape(-1, 3)  # face by face too
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(P), len(F)))
        np.savetxt(out, P, fmt="%.17g")
        np.savetxt(out, np.hstack([np.full((len(F), 1), 3), F]), fmt="%d")
    return path


def run(gcparam, mesh, solver, ranks, work):
    # one report and one timing file per process: two runs may share the work directory
    report = os.path.join(work, "report_%d.json" % os.getpid())
    timing = os.path.join(work, "time_%d.txt" % os.getpid())
    command = ["/usr/bin/time", "-f", "%e %M", "-o", timing]
    env = dict(os.environ)
    if ranks > 1:
        command += ["mpiexec", "-n", str(ranks), "--oversubscribe"]
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    command += [gcparam, mesh, "--solver", solver, "--max-memory", "0", "--report", report]
    subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    wall, rss = open(timing).read().split()[-2:]
    r = json.load(open(report))
    os.remove(report)
    os.remove(timing)
    t = r.get("timings_ms", {})
    return {"status": r.get("status"), "faces": r.get("input", {}).get("faces"), "genus": r.get("input", {}).get("genus"),
            "setup": t.get("factorization", float("nan")), "solves": t.get("solves", float("nan")),
            "total": t.get("total", float("nan")), "wall": float(wall), "rss_mb": int(rss) / 1024.,
            "iterations": r.get("amg", {}).get("max_iterations", ""), "period": r.get("period_matrix")}


def main():
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("--gcparam", required=True)
    a.add_argument("--tori", default="1,4,10", help="millions of faces of the tori")
    a.add_argument("--double-torus-splits", default="16,32,40",
                   help="n: data/double-torus.obj with each triangle split into n x n (6144 n^2 faces)")
    a.add_argument("--ranks", default="1", help="MPI ranks of the AMG runs")
    a.add_argument("--work", default="/tmp/gcp_amg_scaling")
    o = a.parse_args()
    os.makedirs(o.work, exist_ok=True)
    meshes = [torus(float(x), o.work) for x in o.tori.split(",") if x]
    double_torus = os.path.join(here, "..", "data", "double-torus.obj")
    meshes += [(split_uniformly(double_torus, int(n), o.work), "double torus, split %s x %s" % (n, n))
               for n in o.double_torus_splits.split(",") if n]
    print("| mesh | faces | genus | solver | ranks | setup (ms) | solves (ms) | total (ms) | total / CHOLMOD's | AMG iterations | wall (s) | peak RSS (MB) | bytes per face |")
    print("|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for path, name in meshes:
        runs = [("cholmod", 1)] + [("amg", int(k)) for k in o.ranks.split(",")]
        base = None
        for solver, ranks in runs:
            r = run(o.gcparam, path, solver, ranks, o.work)
            if r["status"] != "Success":
                print("| %s | | | %s | %d | %s | | | | | | | |" % (name, solver, ranks, r["status"]))
                continue
            if solver == "cholmod":
                base = r["total"]
            ratio = "%.2f" % (r["total"] / base) if base else ""
            print("| %s | %d | %d | %s | %d | %.0f | %.0f | %.0f | %s | %s | %.1f | %.0f | %.0f |" % (
                name, r["faces"], r["genus"], solver, ranks, r["setup"], r["solves"], r["total"], ratio,
                r["iterations"], r["wall"], r["rss_mb"], r["rss_mb"] * 1048576. / r["faces"]))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
