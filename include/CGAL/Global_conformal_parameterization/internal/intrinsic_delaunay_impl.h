// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The definitions of the functions declared in intrinsic_delaunay.h (see
// internal/library_mode.h for the two ways they are compiled).

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INTRINSIC_DELAUNAY_IMPL_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INTRINSIC_DELAUNAY_IMPL_H

#include <CGAL/Global_conformal_parameterization/internal/intrinsic_delaunay.h>

#include <CGAL/Global_conformal_parameterization/internal/Indexed_mesh.h>
#include <CGAL/Global_conformal_parameterization/internal/Topology_data.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <deque>
#include <limits>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

CGAL_GCP_INLINE_FUNCTION
bool transport_homology(const Intrinsic_delaunay_triangulation& idt, const Topology_data& topology,
                        Topology_data& flipped)
{
  flipped.mesh = idt.mesh();
  flipped.genus = topology.genus;
  flipped.euler_characteristic = topology.euler_characteristic;
  flipped.intersection_form = topology.intersection_form;
  flipped.symplectic = topology.symplectic;
  flipped.cocycles.clear();
  flipped.cocycle_supports.clear();
  const std::size_t ne = flipped.mesh.number_of_edges;
  for(const std::vector<signed char>& zeta : topology.cocycles)
  {
    const std::vector<int> carried = idt.transport(std::vector<int>(zeta.begin(), zeta.end()));
    flipped.cocycles.emplace_back(ne, static_cast<signed char>(0));
    flipped.cocycle_supports.emplace_back();
    for(std::size_t e = 0; e < ne; ++e)
    {
      if(carried[e] == 0)
        continue;
      if(carried[e] < std::numeric_limits<signed char>::min() || carried[e] > std::numeric_limits<signed char>::max())
        return false;
      flipped.cocycles.back()[e] = static_cast<signed char>(carried[e]);
      flipped.cocycle_supports.back().push_back(int(e));
    }
  }
  return true;
}

CGAL_GCP_INLINE_FUNCTION
bool intrinsic_delaunay_homology(const Topology_data& topology, Topology_data& flipped,
                                std::vector<double>& star, std::size_t& flips)
{
  const Intrinsic_delaunay_triangulation delaunay(topology.mesh);
  if(!transport_homology(delaunay, topology, flipped))
    return false;
  star = delaunay.cotangent_star();
  flips = delaunay.number_of_flips();
  return true;
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INTRINSIC_DELAUNAY_IMPL_H
