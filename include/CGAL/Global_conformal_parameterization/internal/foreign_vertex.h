// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_FOREIGN_VERTEX_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_FOREIGN_VERTEX_H

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <set>
#include <string>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// Empty when every descriptor of `range` is a vertex of `tm`; otherwise
// "<what> <position> is not a vertex of the mesh" for the first that is not:
// a user's vertex that is not in the mesh would index its property maps out
// of range. Descriptors are compared, never dereferenced.
template <class TriangleMesh, class VertexRange>
std::string foreign_vertex_message(const TriangleMesh& tm, const VertexRange& range, const char* what)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  if(range.begin() == range.end())
    return std::string();
  const std::set<vertex_descriptor> mesh_vertices(vertices(tm).begin(), vertices(tm).end());
  std::size_t position = 0;
  for(const vertex_descriptor v : range)
  {
    if(mesh_vertices.count(v) == 0)
      return std::string(what) + " " + std::to_string(position) + " is not a vertex of the mesh";
    ++position;
  }
  return std::string();
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_FOREIGN_VERTEX_H
