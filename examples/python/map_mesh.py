"""Maps a mesh with the Python module global_conformal and draws the map.

    python3 map_mesh.py [MESH [PICTURE.png]]   (default: the bundled data/eight.off, map_mesh.png)

Prints the genus, the period matrix and the distortion of the most uniform
form's map, then draws its per-corner UVs, each face coloured by the log of
its area scale, with matplotlib where it is installed (and says so where not).
Run it from the build tree with PYTHONPATH=build/python.
"""

import os
import sys

import numpy as np

import global_conformal as gc


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "data", "eight.off")
    picture = sys.argv[2] if len(sys.argv) > 2 else "map_mesh.png"

    V, F = gc.read_mesh(path)
    try:
        forms = gc.holomorphic_forms(V, F)
        result = gc.conformal_map(V, F)  # the most uniform form
    except gc.Error as error:
        print(f"{path}: {error.code.name}: {error.message}", file=sys.stderr)
        return 1
    print(f"{path}: {len(V)} vertices, {len(F)} faces, genus {forms['genus']}")
    print("period matrix:\n", np.array2string(forms["period_matrix"], precision=6))
    d = result["distortion"]
    print(f"mean angle error {d['angle_mean_deg']:.3f} degrees, {d['flipped_faces']} flipped faces, "
          f"zeros at vertices {result['zeros'].tolist()}")

    try:
        import matplotlib
        matplotlib.use("Agg")  # no display needed
        import matplotlib.pyplot as plt
        from matplotlib.collections import PolyCollection
    except ImportError:
        print("matplotlib is not installed: no picture")
        return 0
    uv = result["uv"]  # (faces, 3, 2): the image of each corner
    e1, e2 = V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]
    area_3d = 0.5 * np.linalg.norm(np.cross(e1, e2), axis=1)
    d1, d2 = uv[:, 1] - uv[:, 0], uv[:, 2] - uv[:, 0]
    area_uv = 0.5 * np.abs(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0])
    faces = PolyCollection(uv, array=np.log(area_uv / area_3d), cmap="viridis", edgecolors="k", linewidths=0.1)
    figure, axes = plt.subplots(figsize=(8, 8))
    axes.add_collection(faces)
    axes.autoscale()
    axes.set_aspect("equal")
    axes.set_title(f"{os.path.basename(path)}: the most uniform form, genus {forms['genus']}")
    figure.colorbar(faces, ax=axes, label="log area scale")
    figure.savefig(picture, dpi=100)
    print(f"picture written to {picture}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
