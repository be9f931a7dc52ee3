#!/usr/bin/env bash
# measure.sh: the CPU time and peak memory of the compiler on three minimal
# programs (issue 24, item 7): a CGAL baseline (Surface_mesh, its reader and
# Surface_mesh_parameterization's default parameterize()), the same reading a
# mesh into Holomorphic_one_forms through its own header, and through the
# umbrella header, header-only and with the compiled core. GCC, -O2, the
# package's flags without CHOLMOD.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
root=../..
flags="-std=c++17 -O2 -DNDEBUG -DBOOST_ALL_NO_LIB -DCGAL_USE_GMPXX=1 -I$root/include -isystem /usr/include/eigen3 -frounding-math"
/usr/bin/time -f "cgal_baseline: %U s user, %M KB peak" g++ $flags -c cgal_baseline.cpp -o /dev/null
/usr/bin/time -f "forms_only: %U s user, %M KB peak" g++ $flags -c period_matrix.cpp -o /dev/null
/usr/bin/time -f "umbrella: %U s user, %M KB peak" g++ $flags -DTHROUGH_UMBRELLA -c period_matrix.cpp -o /dev/null
# The same two with the compiled core (Global_conformal_parameterization::Core,
# which defines CGAL_GCP_COMPILED_LIBRARY): the headers only declare its
# functions. The link against the library is timed apart (it needs the
# library built in ../../build).
/usr/bin/time -f "forms_only, compiled core: %U s user, %M KB peak" g++ $flags -DCGAL_GCP_COMPILED_LIBRARY -c period_matrix.cpp -o /dev/null
/usr/bin/time -f "umbrella, compiled core: %U s user, %M KB peak" g++ $flags -DCGAL_GCP_COMPILED_LIBRARY -DTHROUGH_UMBRELLA -c period_matrix.cpp -o "${TMPDIR:-/tmp}/gcp_compile_cost.o"
library=$root/build/libCGAL_global_conformal_parameterization.a
if [ -f "$library" ]; then
  /usr/bin/time -f "link with the compiled core: %U s user, %M KB peak" g++ "${TMPDIR:-/tmp}/gcp_compile_cost.o" "$library" -o "${TMPDIR:-/tmp}/gcp_compile_cost" -lgmpxx -lmpfr -lgmp -lpthread
else
  echo "link with the compiled core: not measured ($library is not built)"
fi
rm -f "${TMPDIR:-/tmp}/gcp_compile_cost.o" "${TMPDIR:-/tmp}/gcp_compile_cost"
