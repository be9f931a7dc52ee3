// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_IO_WRITE_TEXTURED_OBJ_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_IO_WRITE_TEXTURED_OBJ_H

/// \file write_textured_obj.h
/// Writing a triangle mesh with one UV point per corner as an OBJ file.

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <fstream>
#include <ostream>
#include <string>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationOutput
/// Writes `tm` as an OBJ file with per-corner texture coordinates, the layout
/// of the UV maps of this package (`Holomorphic_one_forms::integrate()`,
/// `conformal_map_to_disk()`): one `v` line per vertex, one `vt` line per
/// corner (the corner at `target(h)` of each halfedge `h` of each face, in
/// the order of `halfedges_around_face(halfedge(f, tm), tm)`), one `f` line
/// per face as `vertex/corner`. Across a seam the two sides of an edge thus
/// keep their own UVs.
///
/// \tparam TriangleMesh a model of `FaceListGraph`.
/// \tparam HalfedgeUVMap a readable property map from halfedges to a 2D point type.
/// \param out the output stream.
/// \param tm the mesh.
/// \param uv_map the corner UVs; every face halfedge is read.
/// \param np optional named parameters:
///   - `vertex_point_map` (default `get(CGAL::vertex_point, tm)`);
///   - `face_patch_map`: a readable property map from faces to `int`; a line
///     `g chart<k>` then starts each run of faces of patch `k` in the order of
///     `faces(tm)` (the charts of an atlas, for instance);
///   - `stream_precision` (default 17: the coordinates then read back exactly).
/// \return `false`, with nothing written, if a UV or a point is not finite; `false` if the stream fails.
template <class TriangleMesh, class HalfedgeUVMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
bool write_textured_obj(std::ostream& out, const TriangleMesh& tm, HalfedgeUVMap uv_map,
                        const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  constexpr bool grouped = !parameters::is_default_parameter<NamedParameters, internal_np::face_patch_t>::value;

  // Checked before anything is written: a partial file would read as a valid mesh.
  for(vertex_descriptor v : vertices(tm))
  {
    const auto& p = get(vpm, v);
    if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
       !std::isfinite(CGAL::to_double(p.z())))
      return false;
  }
  for(face_descriptor f : faces(tm))
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
    {
      const auto& q = get(uv_map, h);
      if(!std::isfinite(CGAL::to_double(q.x())) || !std::isfinite(CGAL::to_double(q.y())))
        return false;
    }

  out.precision(choose_parameter(get_parameter(np, internal_np::stream_precision), 17));
  auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  std::size_t count = 0;
  for(vertex_descriptor v : vertices(tm))
  {
    put(index, v, ++count);
    const auto& p = get(vpm, v);
    out << "v " << CGAL::to_double(p.x()) << " " << CGAL::to_double(p.y()) << " " << CGAL::to_double(p.z()) << "\n";
  }
  for(face_descriptor f : faces(tm))
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
    {
      const auto& q = get(uv_map, h);
      out << "vt " << CGAL::to_double(q.x()) << " " << CGAL::to_double(q.y()) << "\n";
    }
  std::size_t corner = 1;
  bool first_face = true;
  int patch = 0;
  for(face_descriptor f : faces(tm))
  {
    if constexpr(grouped)
    {
      const int k = int(get(get_parameter(np, internal_np::face_patch), f));
      if(first_face || k != patch)
        out << "g chart" << k << "\n";
      patch = k;
    }
    first_face = false;
    out << "f";
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      out << " " << get(index, target(h, tm)) << "/" << corner++;
    out << "\n";
  }
  return bool(out);
}

/// \ingroup PkgGlobalConformalParameterizationOutput
/// `write_textured_obj()` into the file `path` (created or overwritten), with the same named parameters.
/// \return `false` if the file cannot be written (a full disk included) or a UV or point is not finite.
template <class TriangleMesh, class HalfedgeUVMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
bool write_textured_obj(const std::string& path, const TriangleMesh& tm, HalfedgeUVMap uv_map,
                        const NamedParameters& np = CGAL::parameters::default_values())
{
  std::ofstream out(path);
  if(!out || !write_textured_obj(out, tm, uv_map, np))
    return false;
  out.close(); // closing flushes: a full disk shows only here
  return !out.fail();
}

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_IO_WRITE_TEXTURED_OBJ_H
