// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_SEAM_MESH_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_SEAM_MESH_H

#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/Surface_topology.h>

#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>

#include <string>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationOutput
/// Makes the cut graph of `topology` (`Surface_topology::cut_graph()`) the
/// seams of `seam_mesh`, so that the seam mesh is the fundamental domain, one
/// topological disk, on which the functions of CGAL's
/// Surface_mesh_parameterization run. Every cut edge goes through
/// `Seam_mesh::add_seam()`, which sets the seam edge map, the seam vertex map
/// and the count of seam edges together: `CGAL::Seam_mesh` reads all three
/// (`num_halfedges()` is the mesh's plus twice that count), so a seam edge map
/// filled alone, by `cut_graph()` for instance, gives a broken seam mesh.
///
/// \tparam TriangleMesh the mesh type of `topology`.
/// \tparam SeamMesh `CGAL::Seam_mesh<TriangleMesh, SEM, SVM>` with writable
///         seam maps that are `false` everywhere.
/// \param topology a valid topology of the mesh of `seam_mesh`.
/// \param seam_mesh a seam mesh over `topology.mesh()` with no seam yet. Call
///        this before any query of it: `Seam_mesh` keeps its number of
///        vertices from the first `num_vertices()`.
/// \param seam_edges set to the number of seam edges added, on success.
/// \return `Error_code::OK`; `topology.error_code()` when `!topology.is_valid()`;
///         `Error_code::ERROR_WRONG_PARAMETER` (nothing marked) when `seam_mesh` is over
///         another mesh or already has seams; `Error_code::ERROR_TOPOLOGY_CHECK_FAILED` if
///         `add_seam()` refused a cut edge (a bug: please report the mesh).
template <class TriangleMesh, class SeamMesh>
Error_code add_cut_graph_seams(const Surface_topology<TriangleMesh>& topology, SeamMesh& seam_mesh,
                               std::size_t& seam_edges)
{
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  if(!topology.is_valid())
    return topology.error_code();
  const TriangleMesh& tm = topology.mesh();
  if(&seam_mesh.mesh() != &tm || seam_mesh.number_of_seam_edges() != 0)
    return Error_code::ERROR_WRONG_PARAMETER;
  auto cut = get(CGAL::dynamic_edge_property_t<bool>(), tm);
  topology.cut_graph(cut);
  std::size_t added = 0;
  for(edge_descriptor e : edges(tm))
  {
    if(!get(cut, e))
      continue;
    if(!seam_mesh.add_seam(source(e, tm), target(e, tm)))
      return Error_code::ERROR_TOPOLOGY_CHECK_FAILED;
    ++added;
  }
  seam_edges = added;
  return Error_code::OK;
}

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_SEAM_MESH_H
