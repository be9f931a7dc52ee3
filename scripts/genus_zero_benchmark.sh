#!/usr/bin/env bash
# Builds gcp_genus_zero_benchmark (Release) and runs it over the genus-0 meshes
# (closed: sphere map; one boundary loop: disk map, and CGAL's parameterizers)
# of data/, ../shared/data/meshes/ and ../shared/data/real/, then the speed
# target (sphere maps of 100k, 300k and 1M-face icospheres against one CHOLMOD
# factorization). Writes the Markdown tables to build/genus_zero.md; the
# arguments are passed to the program:
#   bash scripts/genus_zero_benchmark.sh                 # everything (about 3 min on 2 cores)
#   bash scripts/genus_zero_benchmark.sh --no-speed      # the table of meshes only
#   bash scripts/genus_zero_benchmark.sh --sizes 100000  # one icosphere
# Meshes of the folders that are not listed are not genus-0 spheres or disks,
# or gcparam's input path rejects them without --repair (measured at d030170).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

jobs="${GCP_JOBS:-2}"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build --target gcp_genus_zero_benchmark -j"$jobs"

shared=../shared/data
# One copy of each file (data/ holds copies of some of ../shared/data/meshes/).
meshes=(
  # closed, genus 0
  data/sphere.obj
  data/spot.obj
  data/l_prism.obj
  "$shared"/meshes/turbineblade.ply
  "$shared"/real/c3d_fandisk.obj
  "$shared"/real/c3d_homer.obj
  "$shared"/real/c3d_igea.ply
  "$shared"/real/cgal_regular_tetrahedron.off
  "$shared"/real/gc_tet.obj
  "$shared"/real/igl_cow.off
  "$shared"/real/igl_cube.obj
  "$shared"/real/igl_decimated-knight.off
  "$shared"/real/igl_horse_quad.obj
  "$shared"/real/igl_xcylinder.obj
  # topological disks
  data/face.obj
  "$shared"/real/igl_2triangles.off
  "$shared"/real/igl_camel_b.obj
  "$shared"/real/igl_inspired_mesh_quads_Conjugate.off
  "$shared"/real/igl_planexy.off
)
present=()
for m in "${meshes[@]}"; do
  if [[ -f "$m" ]]; then
    present+=("$m")
  else
    echo "genus_zero_benchmark.sh: $m not found, skipped" >&2
  fi
done

cpu="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//' || true)"
./build/benchmark/gcp_genus_zero_benchmark --cpu "$cpu" --output build/genus_zero.md "$@" "${present[@]}"
