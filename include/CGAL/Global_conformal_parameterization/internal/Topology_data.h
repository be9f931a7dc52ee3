// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_TOPOLOGY_DATA_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_TOPOLOGY_DATA_H

#include <CGAL/Global_conformal_parameterization/internal/library_mode.h>
#include <CGAL/Global_conformal_parameterization/internal/Indexed_mesh.h>
#include <CGAL/Global_conformal_parameterization/internal/integer_topology.h>
#include <CGAL/Global_conformal_parameterization/internal/tree_cotree.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// Everything exact that the package knows of a valid mesh's topology, on its
// indexed copy. Shared by `Surface_topology` and the form solvers.
struct Topology_data
{
  Indexed_mesh mesh;
  Tree_cotree tree_cotree;
  std::size_t boundary_loops = 0;
  long long euler_characteristic = 0;
  int genus = 0;
  std::vector<std::vector<int> > generators;           // directed edges (see tree_cotree.h)
  std::vector<double> generator_lengths;
  std::vector<std::vector<signed char> > cocycles;    // per generator, per edge
  std::vector<std::vector<int> > cocycle_supports;     // per generator: the edges where its cocycle may be nonzero
  Integer_matrix_type intersection_form;               // exact K
  Symplectic_reduction symplectic;                      // closed meshes only
  std::vector<char> cut;                               // per edge
  std::string failure;                                 // non-empty if an exactness check failed
};

// Tag of the constructor of `Surface_topology` that leaves the homology for
// later (see `Surface_topology::compute_homology()`).
struct Deferred_homology {};

// Milliseconds since `start`.
inline double elapsed_ms(const std::chrono::steady_clock::time_point& start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

CGAL_GCP_INLINE_FUNCTION
double loop_length(const Indexed_mesh& m, const std::vector<int>& loop);

// The counts of the (already indexed, valid) mesh: boundary loops, Euler
// characteristic, genus. Linear and cheap: enough to decide what to solve
// before the homology is known.
CGAL_GCP_INLINE_FUNCTION
void count_topology(Topology_data& data);

// The homology of the counted mesh: tree-cotree, generators, cocycles,
// exact intersection form and symplectic basis (closed meshes), cut graph.
// Reads `data.mesh` only, so it may run beside other readers of the mesh.
CGAL_GCP_INLINE_FUNCTION
void compute_homology(Topology_data& data, int root_vertex, bool shortest_loops);

// Computes the exact topology of the (already indexed, valid) mesh.
CGAL_GCP_INLINE_FUNCTION
void compute_topology(Topology_data& data, int root_vertex, bool shortest_loops);

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#if !defined(CGAL_GCP_COMPILED_LIBRARY)
#include <CGAL/Global_conformal_parameterization/internal/Topology_data_impl.h>
#endif

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_TOPOLOGY_DATA_H
