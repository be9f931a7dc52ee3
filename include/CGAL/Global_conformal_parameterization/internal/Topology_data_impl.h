// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The definitions of the functions declared in Topology_data.h (see
// internal/library_mode.h for the two ways they are compiled).

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_TOPOLOGY_DATA_IMPL_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_TOPOLOGY_DATA_IMPL_H

#include <CGAL/Global_conformal_parameterization/internal/Topology_data.h>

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

CGAL_GCP_INLINE_FUNCTION
double loop_length(const Indexed_mesh& m, const std::vector<int>& loop)
{
  double length = 0.;
  for(int de : loop)
    length += std::sqrt(m.squared_length(edge_of(de)));
  return length;
}

CGAL_GCP_INLINE_FUNCTION
void count_topology(Topology_data& data)
{
  const Indexed_mesh& m = data.mesh;
  data.boundary_loops = boundary_loops(m).size();
  data.euler_characteristic = (long long)(m.number_of_vertices) - (long long)(m.number_of_edges) +
                              (long long)(m.number_of_faces);
  data.genus = int((2 - data.euler_characteristic - (long long)(data.boundary_loops)) / 2);
}

CGAL_GCP_INLINE_FUNCTION
void compute_homology(Topology_data& data, int root_vertex, bool shortest_loops)
{
  const Indexed_mesh& m = data.mesh;

  compute_tree_cotree(m, root_vertex, shortest_loops, data.tree_cotree);
  const std::vector<int>& leftovers = data.tree_cotree.leftovers;
  data.generators.clear();
  data.generator_lengths.clear();
  data.cocycles.clear();
  data.cocycle_supports.assign(leftovers.size(), std::vector<int>());
  for(std::size_t k = 0; k < leftovers.size(); ++k)
  {
    data.generators.push_back(generator_loop(m, data.tree_cotree, leftovers[k]));
    data.generator_lengths.push_back(loop_length(m, data.generators.back()));
    data.cocycles.push_back(dual_cocycle(m, data.tree_cotree, leftovers[k], data.cocycle_supports[k]));
  }

  // On a bordered mesh the wedge of cocycles depends on their representatives:
  // its intersection form comes from the double cover instead.
  const bool closed = data.boundary_loops == 0;
  data.intersection_form.resize(0, 0);
  data.symplectic = Symplectic_reduction();
  if(closed)
  {
    const Integer_matrix_type six_k = six_times_wedge_matrix(m, data.cocycles, data.cocycle_supports);
    data.intersection_form = six_k / 6;
    if(data.intersection_form * 6 != six_k)
      data.failure = "the wedge of two integer cocycles is not an integer";
  }
  if(closed && data.failure.empty())
  {
    data.symplectic = symplectic_reduction(data.intersection_form);
    if(!data.symplectic.success)
      data.failure = "the intersection form is not unimodular";
  }
  data.cut = cut_graph(m, data.tree_cotree, closed);
}

CGAL_GCP_INLINE_FUNCTION
void compute_topology(Topology_data& data, int root_vertex, bool shortest_loops)
{
  count_topology(data);
  compute_homology(data, root_vertex, shortest_loops);
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_TOPOLOGY_DATA_IMPL_H
