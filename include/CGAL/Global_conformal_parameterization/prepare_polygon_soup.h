// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_PREPARE_POLYGON_SOUP_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_PREPARE_POLYGON_SOUP_H

/// \file prepare_polygon_soup.h
/// From a polygon soup as files hold it to the triangle soups the package
/// accepts: polygons triangulated, points used by no face left out, and on
/// request duplicate points merged and defects repaired with CGAL's Polygon
/// Mesh Processing functions; the input is not modified.

#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/parameters.h>
#include <CGAL/Global_conformal_parameterization/validate.h>

#include <CGAL/Kd_tree.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Projection_traits_3.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/property_map.h>

#include <boost/range/value_type.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <iterator>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationValidation
///
/// Which connected components `prepare_polygon_soup()` returns. Components
/// are connected through edges: a point that two components share (a pinched
/// vertex) is a point of each.
enum class Component_selection
{
  ONLY_ONE, ///< A soup of more than one component is an error (`Error_code::ERROR_DISCONNECTED`), as in `validate_polygon_soup()`.
  LARGEST,  ///< The component with the most triangles (the first one in face order on a tie).
  ALL       ///< Every component, largest first, each validated and returned on its own.
};

/// \ingroup PkgGlobalConformalParameterizationValidation
///
/// What `prepare_polygon_soup()` does besides triangulating polygons and
/// leaving out points used by no face, which it always does. The default
/// changes nothing else: the surface returned is the surface of the input.
struct Soup_preparation_options
{
  /// Merge points closer than this distance (0: exactly equal points) before
  /// anything else; negative: no merge. A point goes to the first point, in
  /// index order, within the distance of it that is not merged itself, so
  /// merges do not chain. A triangle left with a repeated point is removed.
  double merge_tolerance = -1.;

  /// Repair, in this order: remove the faces that repeat a vertex; orient
  /// the soup consistently where it is orientable (a non-orientable part
  /// stays `Error_code::ERROR_NON_ORIENTABLE`), keeping the orientation of most faces of
  /// each component; split non-manifold edges and vertices into copies; remove
  /// exactly degenerate and needle triangles by edge collapses and flips. See
  /// `prepare_polygon_soup()` for the CGAL functions used.
  bool repair = false;

  /// With `repair`: a triangle whose longest edge is more than this many
  /// times its shortest is a needle; 0 removes no needle. Default 1000 (its
  /// smallest angle is then below 0.06 degrees).
  double needle_ratio = 1000.;

  /// The components to return.
  Component_selection components = Component_selection::ONLY_ONE;
};

/// \cond SKIP_IN_MANUAL
namespace internal {
// The options of `prepare_polygon_soup()` given as named parameters, over the defaults.
template <class NamedParameters>
Soup_preparation_options soup_preparation_options(const NamedParameters& np)
{
  Soup_preparation_options options;
  read_parameter(np, parameter_tags::merge_tolerance_t(), options.merge_tolerance);
  read_parameter(np, parameter_tags::repair_t(), options.repair);
  read_parameter(np, parameter_tags::needle_ratio_t(), options.needle_ratio);
  read_parameter(np, parameter_tags::components_t(), options.components);
  return options;
}
} // namespace internal
/// \endcond

/// \ingroup PkgGlobalConformalParameterizationValidation
///
/// One connected triangle soup returned by `prepare_polygon_soup()`, with its
/// way back to the input.
template <class Point>
struct Prepared_soup
{
  /// The points used by the triangles: the input's points in input order,
  /// then the copies made by the repair (when it split a non-manifold vertex).
  std::vector<Point> points;
  /// The triangles, as indices into `points`.
  std::vector<std::array<std::size_t, 3> > triangles;
  /// For each point, the index of the input point it is (or copies).
  std::vector<std::size_t> input_points;
  /// For each triangle, the index of the input polygon it was cut from.
  std::vector<std::size_t> input_faces;
};

/// \ingroup PkgGlobalConformalParameterizationValidation
///
/// What `prepare_polygon_soup()` found and did, step by step. Counts are of
/// triangles after the triangulation, unless they say otherwise.
struct Soup_preparation_report
{
  /// `Error_code::OK` when every soup returned is valid; otherwise the problem that
  /// stopped the preparation.
  Error_code code = Error_code::OK;
  /// Empty when `code` is `Error_code::OK`; otherwise names the offending elements, by
  /// their index in the input (a triangle by the input polygon it was cut
  /// from).
  std::string message;

  std::size_t input_points = 0;          ///< Points of the input.
  std::size_t input_faces = 0;           ///< Polygons of the input.
  std::size_t triangulated_faces = 0;    ///< Input polygons of more than three vertices, triangulated.
  std::size_t triangles_from_polygons = 0; ///< Triangles these polygons gave.
  /// Polygons whose projection on their plane is not a simple polygon, so
  /// that no triangulation keeps their shape: triangulated by CGAL's hole
  /// filling (`triangulate_hole_polyline()`), or as a fan where that fails.
  std::size_t non_simple_faces = 0;
  std::size_t unused_points = 0;         ///< Input points used by no polygon, left out.

  /// The steps that ran beyond the triangulation, in order, by name:
  /// "merge_points", "remove_faces_repeating_a_vertex", "orient",
  /// "split_non_manifold", "remove_degenerate_faces", "remove_needles",
  /// "select_components".
  std::vector<std::string> steps;
  std::size_t merged_points = 0;         ///< Points merged into another one.
  std::size_t faces_collapsed_by_merge = 0; ///< Triangles that the merge left with a repeated point, removed.
  std::size_t faces_repeating_a_vertex = 0; ///< Input polygons of fewer than three vertices, or triangles repeating one, removed.
  std::size_t flipped_faces = 0;         ///< Triangles whose orientation was reversed.
  std::size_t non_manifold_edges = 0;    ///< Edges of more than two triangles, split.
  std::size_t non_manifold_vertices = 0; ///< Points whose triangles form several fans, split.
  std::size_t duplicated_points = 0;     ///< Copies made by these splits.
  std::size_t degenerate_faces = 0;      ///< Exactly degenerate triangles found.
  std::size_t degenerate_faces_left = 0; ///< Degenerate triangles left after their removal.
  std::size_t faces_removed_with_degenerate_faces = 0; ///< Triangles fewer after the removal of the degenerate ones (collapses remove neighbours too).
  std::size_t needle_faces = 0;          ///< Needles found (see `Soup_preparation_options::needle_ratio`).
  std::size_t needle_faces_left = 0;     ///< Needles left after their removal.
  std::size_t faces_removed_with_needles = 0; ///< Triangles fewer after the removal of the needles.
  /// The sizes, in triangles, of all connected components, largest first
  /// (filled when they were computed: with `repair`, or with a component
  /// selection other than `ONLY_ONE`).
  std::vector<std::size_t> component_sizes;

  /// \brief tells whether the preparation succeeded.
  /// \return `true` if and only if `code` is `Error_code::OK`.
  bool is_valid() const { return code == Error_code::OK; }
};

namespace internal {
namespace preparation {

typedef std::array<std::size_t, 3> Triangle;

// The working soup: points indexed like the input's (copies appended), and
// triangles labelled by the input polygon they come from.
template <class Point>
struct Working_soup
{
  std::vector<Point> points;
  std::vector<std::size_t> origin; // per point: the input point it copies
  std::vector<Triangle> triangles;
  std::vector<std::size_t> labels; // per triangle: its input polygon
};

inline bool repeats_a_vertex(const Triangle& t) { return t[0] == t[1] || t[1] == t[2] || t[2] == t[0]; }

// Triangulates one polygon with CGAL::Polygon_mesh_processing::triangulate_faces()
// on a mesh of that polygon alone (the quad split that keeps the two normals
// closest, or a constrained Delaunay triangulation of the polygon projected
// on its plane, which keeps a non-convex polygon's shape), and falls back on
// triangulate_hole_polyline() when the projection is not simple. The
// projection is tested first: CGAL 5.5's triangulation of a polygon whose
// projected boundary touches itself without crossing builds faces from
// missing halfedges (an assertion in a debug build, a corrupt mesh otherwise).
template <class Kernel>
class Polygon_triangulator
{
  typedef typename Kernel::Point_3 Point_3;
  typedef CGAL::Surface_mesh<Point_3> Mesh;

public:
  enum Result { KEPT_SHAPE, NOT_SIMPLE };

  template <class PointIterator, class Polygon>
  Result operator()(const PointIterator points, const Polygon& polygon, std::vector<Triangle>& triangles)
  {
    std::vector<std::size_t> ids;
    for(const auto& i : polygon) ids.push_back(static_cast<std::size_t>(i));
    mesh_.clear();
    std::vector<typename Mesh::Vertex_index> vertices;
    std::vector<Point_3> polyline;
    for(std::size_t i : ids)
    {
      polyline.push_back(Point_3(points[i]));
      vertices.push_back(mesh_.add_vertex(polyline.back()));
    }
    const typename Mesh::Face_index f = CGAL::Euler::add_face(vertices, mesh_);
    bool simple = f != Mesh::null_face();
    if(simple && ids.size() > 4)
    {
      const typename Kernel::Vector_3 normal = CGAL::Polygon_mesh_processing::compute_face_normal(f, mesh_);
      simple = normal != CGAL::NULL_VECTOR &&
               CGAL::is_simple_2(polyline.begin(), polyline.end(), CGAL::Projection_traits_3<Kernel>(normal));
    }
    if(simple && CGAL::Polygon_mesh_processing::triangulate_faces(mesh_))
    {
      // Vertex k of the small mesh is corner k of the polygon.
      for(auto f : faces(mesh_))
      {
        Triangle t;
        int k = 0;
        for(auto h : halfedges_around_face(halfedge(f, mesh_), mesh_))
          t[k++] = ids[std::size_t(target(h, mesh_))];
        triangles.push_back(t);
      }
      return KEPT_SHAPE;
    }
    std::vector<CGAL::Triple<int, int, int> > patch;
    CGAL::Polygon_mesh_processing::triangulate_hole_polyline(polyline, std::back_inserter(patch));
    for(const auto& p : patch)
      triangles.push_back({{ids[std::size_t(p.first)], ids[std::size_t(p.second)], ids[std::size_t(p.third)]}});
    // A fan, whose degenerate triangles the validation names (or the repair removes).
    for(std::size_t k = 1; patch.empty() && k + 1 < ids.size(); ++k)
      triangles.push_back({{ids[0], ids[k], ids[k + 1]}});
    return NOT_SIMPLE;
  }

private:
  Mesh mesh_;
};

// The records (undirected edge, 3 f + k) of the edges of the triangles, the
// edge from corner k of triangle f to the next, sorted: the records of an
// edge are adjacent.
typedef std::pair<std::pair<std::size_t, std::size_t>, std::size_t> Edge_record;
inline std::vector<Edge_record> sorted_edge_records(const std::vector<Triangle>& triangles)
{
  std::vector<Edge_record> records;
  records.reserve(3 * triangles.size());
  for(std::size_t f = 0; f < triangles.size(); ++f)
    for(std::size_t k = 0; k < 3; ++k)
    {
      const std::size_t a = triangles[f][k], b = triangles[f][(k + 1) % 3];
      records.push_back({{(std::min)(a, b), (std::max)(a, b)}, 3 * f + k});
    }
  std::sort(records.begin(), records.end());
  return records;
}

// Union-find of triangles through shared undirected edges (of any number of
// triangles); returns the component of each triangle, numbered in order of
// their first triangle.
inline std::vector<std::size_t> triangle_components(const std::vector<Triangle>& triangles, std::size_t& count)
{
  const std::vector<Edge_record> edges = sorted_edge_records(triangles);
  std::vector<std::size_t> parent(triangles.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&parent](std::size_t a) {
    while(parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for(std::size_t i = 1; i < edges.size(); ++i)
    if(edges[i].first == edges[i - 1].first)
    {
      const std::size_t a = find(edges[i].second / 3), b = find(edges[i - 1].second / 3);
      if(a != b) parent[(std::max)(a, b)] = (std::min)(a, b);
    }
  std::vector<std::size_t> component(triangles.size());
  count = 0;
  for(std::size_t f = 0; f < triangles.size(); ++f)
  {
    const std::size_t root = find(f);
    component[f] = root == f ? count++ : component[root];
  }
  return component;
}

// A non-orientable part, found by propagating an orientation across the
// edges of exactly two triangles (as CGAL's orient_polygon_soup() does):
// fills `message` and returns true if two triangles conflict.
template <class Point>
bool find_non_orientable_part(const Working_soup<Point>& soup, std::string& message)
{
  const std::vector<Triangle>& t = soup.triangles;
  const std::vector<Edge_record> records = sorted_edge_records(t);
  const std::size_t none = (std::numeric_limits<std::size_t>::max)();
  std::vector<std::size_t> partner(3 * t.size(), none);
  for(std::size_t i = 0; i < records.size();)
  {
    std::size_t j = i + 1;
    while(j < records.size() && records[j].first == records[i].first) ++j;
    if(j - i == 2)
    {
      partner[records[i].second] = records[i + 1].second;
      partner[records[i + 1].second] = records[i].second;
    }
    i = j;
  }
  auto source = [&t](std::size_t r) { return t[r / 3][r % 3]; };
  std::vector<std::size_t> component, sizes;
  std::size_t flips = 0;
  const std::size_t r = internal::validation::propagate_orientation(partner, t.size(), source, component, sizes, flips);
  if(r == none)
    return false;
  const std::size_t f = r / 3, g = partner[r] / 3, a = source(r), b = t[f][(r % 3 + 1) % 3];
  std::ostringstream out;
  out << "the surface is not orientable: the " << sizes[component[f]] << " triangles of the component of face "
      << soup.labels[f] << " admit no consistent orientation (as on a Moebius strip); propagating an orientation"
      << " across edges of two triangles, faces " << soup.labels[f] << " and " << soup.labels[g]
      << " always traverse their common edge (" << soup.origin[(std::min)(a, b)] << ", "
      << soup.origin[(std::max)(a, b)] << ") in the same direction; no repair makes it orientable";
  message = out.str();
  return true;
}

// Counts what CGAL's orient_polygon_soup() reports (it copies its visitor).
struct Orientation_counts : CGAL::Polygon_mesh_processing::Default_orientation_visitor
{
  Orientation_counts(std::vector<char>& reversed, std::set<std::pair<std::size_t, std::size_t> >& non_manifold_edges,
                     std::size_t& non_manifold_vertices, std::vector<std::size_t>& origin)
    : reversed_(&reversed), non_manifold_edges_(&non_manifold_edges),
      non_manifold_vertices_(&non_manifold_vertices), origin_(&origin)
  {}

  void non_manifold_edge(std::size_t a, std::size_t b, std::size_t)
  {
    non_manifold_edges_->insert({(std::min)(a, b), (std::max)(a, b)});
  }
  void non_manifold_vertex(std::size_t, std::size_t) { ++*non_manifold_vertices_; }
  void duplicated_vertex(std::size_t original, std::size_t copy)
  {
    if(origin_->size() <= copy) origin_->resize(copy + 1);
    (*origin_)[copy] = (*origin_)[original];
  }
  void polygon_orientation_reversed(std::size_t f) { (*reversed_)[f] ^= 1; }

private:
  std::vector<char>* reversed_;
  std::set<std::pair<std::size_t, std::size_t> >* non_manifold_edges_;
  std::size_t* non_manifold_vertices_;
  std::vector<std::size_t>* origin_;
};

} // namespace preparation
} // namespace internal

/// \ingroup PkgGlobalConformalParameterizationValidation
///
/// \brief turns a polygon soup as a file holds it into connected triangle
/// soups that `validate_polygon_soup()` accepts, and says what it did.
///
/// It does what a user would otherwise do by hand with CGAL before calling
/// this package, and reports every change with counts:
///  1. The soup's indices and coordinates are checked as by
///     `validate_polygon_soup()` (`Error_code::ERROR_EMPTY_MESH`, `Error_code::ERROR_INVALID_VERTEX_INDEX`,
///     `Error_code::ERROR_NON_FINITE_COORDINATE`), for the points that polygons use.
///  2. Every polygon of more than three vertices is triangulated with
///     `CGAL::Polygon_mesh_processing::triangulate_faces()`: a quad along the
///     diagonal whose two triangles' normals agree best, a larger polygon by a
///     constrained Delaunay triangulation of its projection on its plane,
///     which keeps the shape of a non-convex polygon. Where that projection
///     is not a simple polygon, `CGAL::Polygon_mesh_processing::triangulate_hole_polyline()`
///     triangulates it instead, or a fan where that fails (counted in `non_simple_faces`).
///     A polygon of fewer than three vertices is `Error_code::ERROR_NON_TRIANGLE_FACE`
///     (removed with `repair`).
///  3. Points used by no polygon are left out: they are neither an error nor
///     a component.
///  4. With `merge_tolerance >= 0`: close points are merged (a `CGAL::Kd_tree`
///     finds them).
///  5. With `repair`: triangles repeating a vertex are removed; orientability
///     is checked (`Error_code::ERROR_NON_ORIENTABLE` names two conflicting faces);
///     `CGAL::Polygon_mesh_processing::orient_polygon_soup()` orients the soup
///     and copies the points of non-manifold edges and vertices so that the
///     soup becomes a manifold; then each component whose faces it mostly
///     reversed is reversed back, so that the orientation of most faces is
///     kept. On the resulting `CGAL::Surface_mesh`,
///     `CGAL::Polygon_mesh_processing::remove_degenerate_faces()` removes the
///     exactly degenerate triangles (collinear, decided with the kernel's
///     exact predicate) and
///     `CGAL::Polygon_mesh_processing::experimental::remove_almost_degenerate_faces()`
///     the needles, both by edge collapses and flips, which keep the
///     topology.
///  6. Components: with `ONLY_ONE`, the soup is validated whole and more than
///     one component is `Error_code::ERROR_DISCONNECTED`; otherwise the components are
///     found and the largest one, or all, are kept.
///  7. Every soup returned is validated with the checks of
///     `validate_polygon_soup()`; the first problem left is returned, and
///     `soups` is then empty.
///
/// Without `repair` and `merge_tolerance`, the surface returned is the
/// input's: only the polygons' triangulation and the unused points differ.
/// Messages name points and faces by their index in the input (a triangle
/// by the input polygon it was cut from, a copy by the point it copies). The
/// input is not modified.
///
/// \tparam PointRange a model of `RandomAccessRange` whose value type is the
///         point type of a CGAL kernel.
/// \tparam PolygonRange a model of `Range` whose value type is a `Range` of
///         integral indices into `points`.
/// \param points the points of the soup.
/// \param polygons the polygons, as indices into `points`.
/// \param soups receives the triangle soups (cleared first): one, or with
///        `Component_selection::ALL` one per component, largest first.
/// \param options what to do besides triangulating and leaving out unused points.
/// \return a `Soup_preparation_report`.
template <class PointRange, class PolygonRange>
Soup_preparation_report
prepare_polygon_soup(const PointRange& points, const PolygonRange& polygons,
                     std::vector<Prepared_soup<typename boost::range_value<PointRange>::type> >& soups,
                     const Soup_preparation_options& options = Soup_preparation_options())
{
  namespace P = internal::preparation;
  namespace V = internal::validation;
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef typename boost::range_value<PointRange>::type Point;
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  typedef P::Triangle Triangle;

  soups.clear();
  Soup_preparation_report report;
  const Kernel gt;
  const auto points_begin = std::begin(points);
  const std::size_t nv = static_cast<std::size_t>(std::distance(points_begin, std::end(points)));
  report.input_points = nv;
  report.input_faces = static_cast<std::size_t>(std::distance(std::begin(polygons), std::end(polygons)));
  auto fail = [&report](Error_code code, const std::string& message) {
    report.code = code;
    report.message = message;
    return report;
  };

  // 1. Indices and coordinates.
  {
    Validation_report elements;
    V::check_soup_elements(points_begin, nv, polygons, gt, elements, false);
    if(!elements.is_valid())
      return fail(elements.code, elements.message);
  }

  // 2. Triangulation.
  P::Working_soup<Point> soup;
  soup.points.assign(points_begin, points_begin + std::ptrdiff_t(nv));
  soup.origin.resize(nv);
  std::iota(soup.origin.begin(), soup.origin.end(), std::size_t(0));
  {
    P::Polygon_triangulator<Kernel> triangulate;
    std::size_t f = 0;
    for(const auto& polygon : polygons)
    {
      const std::size_t size = static_cast<std::size_t>(std::distance(std::begin(polygon), std::end(polygon)));
      const std::size_t before = soup.triangles.size();
      if(size == 3)
      {
        auto it = std::begin(polygon);
        Triangle t;
        for(int k = 0; k < 3; ++k, ++it) t[k] = static_cast<std::size_t>(*it);
        soup.triangles.push_back(t);
      }
      else if(size < 3)
      {
        if(!options.repair)
        {
          std::ostringstream out;
          out << "face " << f << " has " << size << " vertices; a face needs three";
          return fail(Error_code::ERROR_NON_TRIANGLE_FACE, out.str());
        }
        ++report.faces_repeating_a_vertex;
      }
      else
      {
        const auto result = triangulate(soup.points.begin(), polygon, soup.triangles);
        ++report.triangulated_faces;
        report.triangles_from_polygons += soup.triangles.size() - before;
        if(result == P::Polygon_triangulator<Kernel>::NOT_SIMPLE)
          ++report.non_simple_faces;
      }
      soup.labels.resize(soup.triangles.size(), f);
      ++f;
    }
  }

  // 3. Unused points (they stay in `soup.points`, unreferenced, until the end).
  {
    std::vector<char> used(nv, 0);
    for(const auto& polygon : polygons)
      for(const auto& i : polygon) used[static_cast<std::size_t>(i)] = 1;
    report.unused_points = std::size_t(std::count(used.begin(), used.end(), 0));
  }

  // 4. Merge.
  if(options.merge_tolerance >= 0.)
  {
    report.steps.push_back("merge_points");
    std::vector<char> used(soup.points.size(), 0);
    for(const Triangle& t : soup.triangles)
      for(std::size_t i : t) used[i] = 1;
    const std::size_t none = (std::numeric_limits<std::size_t>::max)();
    std::vector<std::size_t> representative(soup.points.size(), none);
    if(options.merge_tolerance == 0.)
    {
      std::vector<std::size_t> order;
      for(std::size_t i = 0; i < soup.points.size(); ++i)
        if(used[i]) order.push_back(i);
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return gt.less_xyz_3_object()(soup.points[a], soup.points[b]);
      });
      for(std::size_t i = 0; i < order.size(); ++i)
        representative[order[i]] = (i > 0 && soup.points[order[i]] == soup.points[order[i - 1]])
                                     ? representative[order[i - 1]] : order[i];
    }
    else
    {
      typedef CGAL::Search_traits_3<Kernel> Base_traits;
      typedef typename CGAL::Pointer_property_map<Point>::const_type Point_map;
      typedef CGAL::Search_traits_adapter<std::size_t, Point_map, Base_traits> Traits;
      typedef CGAL::Kd_tree<Traits> Tree;
      typedef CGAL::Fuzzy_sphere<Traits> Sphere;
      const Point_map point_map(soup.points.data());
      std::vector<std::size_t> used_points;
      for(std::size_t i = 0; i < soup.points.size(); ++i)
        if(used[i]) used_points.push_back(i);
      Tree tree(used_points.begin(), used_points.end(), typename Tree::Splitter(), Traits(point_map));
      const double squared_tolerance = options.merge_tolerance * options.merge_tolerance;
      std::vector<std::size_t> near;
      for(std::size_t i : used_points)
      {
        if(representative[i] != none) continue;
        representative[i] = i;
        near.clear();
        // The sphere is widened a little; the distance decides.
        tree.search(std::back_inserter(near), Sphere(i, options.merge_tolerance * (1. + 1e-9), 0., Traits(point_map)));
        for(std::size_t j : near)
          if(representative[j] == none &&
             CGAL::to_double(gt.compute_squared_distance_3_object()(soup.points[i], soup.points[j])) <= squared_tolerance)
            representative[j] = i;
      }
    }
    for(std::size_t i = 0; i < soup.points.size(); ++i)
      if(used[i] && representative[i] != i) ++report.merged_points;
    std::size_t kept = 0;
    for(std::size_t f = 0; f < soup.triangles.size(); ++f)
    {
      Triangle t = soup.triangles[f];
      for(std::size_t& i : t) i = representative[i];
      if(P::repeats_a_vertex(t) && !P::repeats_a_vertex(soup.triangles[f]))
      {
        ++report.faces_collapsed_by_merge;
        continue;
      }
      soup.triangles[kept] = t;
      soup.labels[kept++] = soup.labels[f];
    }
    soup.triangles.resize(kept);
    soup.labels.resize(kept);
  }

  // 5. Repair.
  if(options.repair)
  {
    report.steps.push_back("remove_faces_repeating_a_vertex");
    std::size_t kept = 0;
    for(std::size_t f = 0; f < soup.triangles.size(); ++f)
    {
      if(P::repeats_a_vertex(soup.triangles[f])) { ++report.faces_repeating_a_vertex; continue; }
      soup.triangles[kept] = soup.triangles[f];
      soup.labels[kept++] = soup.labels[f];
    }
    soup.triangles.resize(kept);
    soup.labels.resize(kept);
    if(soup.triangles.empty())
      return fail(Error_code::ERROR_EMPTY_MESH, "no face is left once the faces that repeat a vertex are removed");

    report.steps.push_back("orient");
    std::string message;
    if(P::find_non_orientable_part(soup, message))
      return fail(Error_code::ERROR_NON_ORIENTABLE, message);
    std::vector<char> reversed(soup.triangles.size(), 0);
    std::set<std::pair<std::size_t, std::size_t> > non_manifold_edges;
    const std::size_t points_before = soup.points.size();
    P::Orientation_counts counts(reversed, non_manifold_edges, report.non_manifold_vertices, soup.origin);
    PMP::orient_polygon_soup(soup.points, soup.triangles, CGAL::parameters::visitor(counts));
    report.steps.push_back("split_non_manifold");
    report.non_manifold_edges = non_manifold_edges.size();
    report.duplicated_points = soup.points.size() - points_before;
    soup.origin.resize(soup.points.size());
    // Keep the orientation of most of each component's faces.
    {
      std::size_t count = 0;
      const std::vector<std::size_t> component = P::triangle_components(soup.triangles, count);
      std::vector<std::size_t> size(count, 0), reversals(count, 0);
      for(std::size_t f = 0; f < soup.triangles.size(); ++f)
      {
        ++size[component[f]];
        reversals[component[f]] += std::size_t(reversed[f]);
      }
      for(std::size_t f = 0; f < soup.triangles.size(); ++f)
        if(2 * reversals[component[f]] > size[component[f]])
        {
          std::swap(soup.triangles[f][1], soup.triangles[f][2]);
          reversed[f] ^= 1;
        }
      report.flipped_faces = std::size_t(std::count(reversed.begin(), reversed.end(), 1));
    }
    if(!PMP::is_polygon_soup_a_polygon_mesh(soup.triangles))
      return fail(Error_code::ERROR_TOPOLOGY_CHECK_FAILED,
                  "CGAL's orient_polygon_soup() did not make the soup a manifold (please report the input)");

    // Degenerate triangles and needles, on a halfedge mesh whose vertex i
    // is point i of the soup without its unused points (CGAL's repair
    // functions require a valid mesh, which has no isolated vertex), and
    // whose face f is triangle f.
    {
      const std::size_t none = (std::numeric_limits<std::size_t>::max)();
      std::vector<std::size_t> index(soup.points.size(), none);
      for(const Triangle& t : soup.triangles)
        for(std::size_t i : t) index[i] = 0;
      P::Working_soup<Point> used;
      for(std::size_t i = 0; i < soup.points.size(); ++i)
        if(index[i] == 0)
        {
          index[i] = used.points.size();
          used.points.push_back(soup.points[i]);
          used.origin.push_back(soup.origin[i]);
        }
      for(Triangle t : soup.triangles)
      {
        for(std::size_t& i : t) i = index[i];
        used.triangles.push_back(t);
      }
      used.labels = std::move(soup.labels);
      soup = std::move(used);
    }
    typedef CGAL::Surface_mesh<typename Kernel::Point_3> Mesh;
    Mesh mesh;
    PMP::polygon_soup_to_polygon_mesh(soup.points, soup.triangles, mesh);
    auto origin = mesh.template add_property_map<typename Mesh::Vertex_index, std::size_t>("v:input").first;
    auto label = mesh.template add_property_map<typename Mesh::Face_index, std::size_t>("f:input").first;
    for(auto v : vertices(mesh)) origin[v] = soup.origin[std::size_t(v)];
    for(auto f : faces(mesh)) label[f] = soup.labels[std::size_t(f)];
    auto count_degenerate = [&mesh]() {
      std::size_t n = 0;
      for(auto f : faces(mesh)) n += PMP::is_degenerate_triangle_face(f, mesh) ? 1 : 0;
      return n;
    };
    auto count_needles = [&mesh, &options]() {
      std::size_t n = 0;
      if(options.needle_ratio >= 1.)
        for(auto f : faces(mesh))
          n += (!PMP::is_degenerate_triangle_face(f, mesh) &&
                PMP::is_needle_triangle_face(f, mesh, options.needle_ratio) != Mesh::null_halfedge()) ? 1 : 0;
      return n;
    };
    report.steps.push_back("remove_degenerate_faces");
    std::size_t faces_before = mesh.number_of_faces();
    report.degenerate_faces = count_degenerate();
    if(report.degenerate_faces != 0)
    {
      PMP::remove_degenerate_faces(mesh);
      PMP::remove_isolated_vertices(mesh);
      if(!CGAL::is_valid_polygon_mesh(mesh))
        return fail(Error_code::ERROR_TOPOLOGY_CHECK_FAILED,
                    "CGAL's remove_degenerate_faces() left an invalid mesh (please report the input)");
    }
    report.degenerate_faces_left = count_degenerate();
    report.faces_removed_with_degenerate_faces = faces_before - mesh.number_of_faces();
    if(options.needle_ratio >= 1.)
    {
      report.steps.push_back("remove_needles");
      faces_before = mesh.number_of_faces();
      report.needle_faces = count_needles();
      // No cap is removed: a cap threshold of -1 (a cosine) is an angle of 180 degrees.
      // The border edges are passed as constrained: CGAL 5.5.1's
      // experimental::remove_almost_degenerate_faces() collapses a needle
      // whose face has a border edge, leaves a halfedge of a removed face in
      // its queue that is then a border halfedge, and reads the face of it
      // (null: a read far outside the face array, found by the fuzzer). With
      // the border constrained, no collapse touches a border vertex, so the
      // needles along the border stay.
      if(report.needle_faces != 0)
      {
        auto border = mesh.template add_property_map<typename Mesh::Edge_index, bool>("e:gcp_border", false).first;
        for(auto e : edges(mesh))
          border[e] = CGAL::is_border(e, mesh);
        PMP::experimental::remove_almost_degenerate_faces(mesh, -1., options.needle_ratio, 0.,
                                                          CGAL::parameters::edge_is_constrained_map(border));
        mesh.remove_property_map(border);
      }
      report.needle_faces_left = count_needles();
      report.faces_removed_with_needles = faces_before - mesh.number_of_faces();
    }
    // Back to the working soup, with the points in their order in the mesh.
    soup = P::Working_soup<Point>();
    std::vector<std::size_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
    for(auto v : vertices(mesh))
    {
      index[std::size_t(v)] = soup.points.size();
      soup.points.push_back(Point(mesh.point(v)));
      soup.origin.push_back(origin[v]);
    }
    for(auto f : faces(mesh))
    {
      Triangle t;
      int k = 0;
      for(auto h : halfedges_around_face(halfedge(f, mesh), mesh))
        t[k++] = index[std::size_t(target(h, mesh))];
      soup.triangles.push_back(t);
      soup.labels.push_back(label[f]);
    }
  }

  // 6. Components, and 7. validation.
  const bool cut = report.triangulated_faces != 0;
  const V::Soup_check_options check{&soup.labels, false, cut};
  std::vector<std::vector<std::size_t> > kept; // triangles of each soup returned
  if(options.components == Component_selection::ONLY_ONE)
  {
    Validation_report validation;
    V::check_triangles(soup.points.begin(), soup.points.size(), soup.triangles, soup.triangles.size(), gt,
                       validation, check);
    if(!validation.is_valid())
      return fail(validation.code, options.repair ? "after the repair, " + validation.message : validation.message);
    kept.emplace_back(soup.triangles.size());
    std::iota(kept.back().begin(), kept.back().end(), std::size_t(0));
  }
  else
  {
    report.steps.push_back("select_components");
    std::size_t count = 0;
    const std::vector<std::size_t> component = P::triangle_components(soup.triangles, count);
    std::vector<std::vector<std::size_t> > members(count);
    for(std::size_t f = 0; f < soup.triangles.size(); ++f)
      members[component[f]].push_back(f);
    // Largest first; on a tie, the one of the first triangle.
    std::stable_sort(members.begin(), members.end(),
                     [](const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) { return a.size() > b.size(); });
    for(const auto& m : members)
      report.component_sizes.push_back(m.size());
    if(members.empty())
      return fail(Error_code::ERROR_EMPTY_MESH, "no face is left after the repair");
    if(options.components == Component_selection::LARGEST)
      members.resize(1);
    for(std::size_t c = 0; c < members.size(); ++c)
    {
      std::vector<Triangle> triangles;
      std::vector<std::size_t> labels;
      for(std::size_t f : members[c])
      {
        triangles.push_back(soup.triangles[f]);
        labels.push_back(soup.labels[f]);
      }
      Validation_report validation;
      V::check_triangles(soup.points.begin(), soup.points.size(), triangles, triangles.size(), gt, validation,
                         V::Soup_check_options{&labels, false, cut});
      if(!validation.is_valid())
      {
        std::ostringstream out;
        if(options.repair) out << "after the repair, ";
        if(members.size() > 1) out << "in component " << c << " (" << triangles.size() << " faces), ";
        out << validation.message;
        return fail(validation.code, out.str());
      }
    }
    kept = std::move(members);
  }

  // The soups returned: the points they use, in the working order.
  const std::size_t none = (std::numeric_limits<std::size_t>::max)();
  std::vector<std::size_t> index(soup.points.size(), none), seen_in(soup.points.size(), none);
  for(std::size_t c = 0; c < kept.size(); ++c)
  {
    const std::vector<std::size_t>& members = kept[c];
    Prepared_soup<Point> out;
    std::vector<std::size_t> used;
    for(std::size_t f : members)
      for(std::size_t i : soup.triangles[f])
        if(seen_in[i] != c)
        {
          seen_in[i] = c;
          used.push_back(i);
        }
    std::sort(used.begin(), used.end());
    for(std::size_t i : used)
    {
      index[i] = out.points.size();
      out.points.push_back(soup.points[i]);
      out.input_points.push_back(soup.origin[i]);
    }
    for(std::size_t f : members)
    {
      const Triangle& t = soup.triangles[f];
      out.triangles.push_back({{index[t[0]], index[t[1]], index[t[2]]}});
      out.input_faces.push_back(soup.labels[f]);
    }
    soups.push_back(std::move(out));
  }
  return report;
}

/// \ingroup PkgGlobalConformalParameterizationValidation
/// `prepare_polygon_soup()` with its options as named parameters (see
/// `parameters`): `merge_tolerance`, `repair`, `needle_ratio` and
/// `components`, the fields of `Soup_preparation_options`.
/// \param points the points of the soup.
/// \param polygons the polygons, as indices into `points`.
/// \param soups receives the triangle soups, as above.
/// \param np the named parameters.
template <class PointRange, class PolygonRange, class NamedParameters,
          std::enable_if_t<internal::Is_named_parameters<NamedParameters>::value, int> = 0>
Soup_preparation_report
prepare_polygon_soup(const PointRange& points, const PolygonRange& polygons,
                     std::vector<Prepared_soup<typename boost::range_value<PointRange>::type> >& soups,
                     const NamedParameters& np)
{
  return prepare_polygon_soup(points, polygons, soups, internal::soup_preparation_options(np));
}

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_PREPARE_POLYGON_SOUP_H
