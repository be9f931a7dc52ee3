// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_VALIDATE_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_VALIDATE_H

/// \file validate.h
/// Input validation for polygon soups and triangle meshes. Every problem is
/// returned as an `Error_code` with a message; nothing is asserted, printed,
/// stored in, or changed in the input.

#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/internal/large_arrays.h>
#include <CGAL/Global_conformal_parameterization/internal/second_thread.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/use.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/range/value_type.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <future>
#include <iomanip>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationValidation
///
/// Outcome of a validation: the first problem found, in the order documented
/// with `validate_polygon_soup()` and `validate_triangle_mesh()`.
struct Validation_report
{
  /// `Error_code::OK` when the input is valid, otherwise the first problem found.
  Error_code code = Error_code::OK;

  /// A human-readable description of the problem that names the offending
  /// element(s) by index, for example
  /// "face 12 (vertices 3, 7, 9) is degenerate: its three vertices are collinear".
  /// Empty when `code` is `Error_code::OK`.
  std::string message;

  /// The number of connected components found: the groups of faces connected
  /// through shared edges, plus one for each vertex used by no face. (Once no
  /// vertex is non-manifold, these are the connected components of the
  /// surface.) It is filled when the validation went as far as computing them
  /// (always when `code` is `Error_code::OK` or `Error_code::ERROR_DISCONNECTED`, see the documented
  /// check orders), and is 0 otherwise.
  std::size_t number_of_components = 0;

  /// \brief tells whether the input passed every check.
  /// \return `true` if and only if `code` is `Error_code::OK`.
  bool is_valid() const { return code == Error_code::OK; }
};

namespace internal {
namespace validation {

constexpr std::size_t none = (std::numeric_limits<std::size_t>::max)();

// Faces from which validate_triangle_mesh() runs its checks in two parts on
// two threads (a thread costs about 0.1 ms; the checks about 40 ns per face).
constexpr std::size_t faces_for_two_threads = 50000;

// How many indices a message lists before it abbreviates.
constexpr std::size_t max_listed = 6;

// Writes "a, b, c" (at most `max_listed` items, then ", ...").
template <class Range>
void write_list(std::ostringstream& out, const Range& items)
{
  std::size_t i = 0;
  for(const auto& item : items)
  {
    if(i == max_listed) { out << ", ..."; break; }
    if(i != 0) out << ", ";
    out << item;
    ++i;
  }
}

// Converts an index of any integral type to std::size_t; false if negative.
template <class Index>
bool to_size_t(const Index& i, std::size_t& out)
{
  if constexpr(std::is_signed<Index>::value)
  {
    if(i < 0) return false;
  }
  out = static_cast<std::size_t>(i);
  return true;
}

// true if one of the three Cartesian coordinates of `p` is NaN or infinite.
template <class Point, class Traits>
bool has_non_finite_coordinate(const Point& p, const Traits& gt, std::array<double, 3>& xyz)
{
  xyz[0] = CGAL::to_double(gt.compute_x_3_object()(p));
  xyz[1] = CGAL::to_double(gt.compute_y_3_object()(p));
  xyz[2] = CGAL::to_double(gt.compute_z_3_object()(p));
  return !(std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]));
}

inline std::string non_finite_message(const char* element, std::size_t index,
                                      const std::array<double, 3>& xyz)
{
  std::ostringstream out;
  out << std::setprecision(17) << element << " " << index
      << " has a non-finite coordinate (" << xyz[0] << ", " << xyz[1] << ", " << xyz[2] << ")";
  return out.str();
}

// The bounding box of the points, to refuse a mesh whose size double
// precision cannot handle: lengths are squared and multiplied (areas,
// cotangents, energies), so a size of 1e-150 underflows and 1e155 overflows.
// The conformal maps do not depend on the size, so the user can rescale.
struct Extent
{
  std::array<double, 3> low{{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::infinity()}};
  std::array<double, 3> high{{-low[0], -low[1], -low[2]}};

  // 2^-200 and 2^200, about 6e-61 and 1.6e60.
  static double smallest() { return std::ldexp(1., -200); }
  static double largest() { return std::ldexp(1., 200); }

  void add(const std::array<double, 3>& xyz)
  {
    for(int k = 0; k < 3; ++k)
    {
      low[std::size_t(k)] = (std::min)(low[std::size_t(k)], xyz[std::size_t(k)]);
      high[std::size_t(k)] = (std::max)(high[std::size_t(k)], xyz[std::size_t(k)]);
    }
  }

  // The largest side of the box, and the largest coordinate magnitude.
  double size() const { return (std::max)({high[0] - low[0], high[1] - low[1], high[2] - low[2]}); }
  double magnitude() const
  {
    double m = 0.;
    for(int k = 0; k < 3; ++k)
      m = (std::max)({m, std::abs(low[std::size_t(k)]), std::abs(high[std::size_t(k)])});
    return m;
  }

  // Empty if the size and the coordinates are in range, else the message.
  std::string out_of_range_message() const
  {
    const double s = size(), m = magnitude();
    if(!(s > 0.) || (s >= smallest() && m <= largest()))
      return std::string();
    std::ostringstream out;
    out << std::setprecision(3) << "the mesh's bounding box is " << s << " across, its coordinates up to " << m
        << " in magnitude: outside 6e-61 to 1.6e60, where squared lengths and areas in double precision "
           "overflow or lose their digits; scale the mesh (a conformal map does not depend on its size)";
    return out.str();
  }
};

// A triangle that is not degenerate exactly but too small for double
// precision: an edge shorter than 2^-200 or twice its area below 2^-400 (the
// scales below which Extent refuses a whole mesh). A mesh of normal size may
// hold such a face (points 1e-300 apart in a unit box): its squared lengths,
// area and cotangents underflow and the forms become NaN. Computed in double
// from the points' rounded coordinates (each at most 2^200 in magnitude, so
// nothing here overflows).
template <class Point, class Traits>
bool is_too_small_for_double(const Point& p0, const Point& p1, const Point& p2, const Traits& gt)
{
  std::array<double, 3> a, b, c;
  has_non_finite_coordinate(p0, gt, a);
  has_non_finite_coordinate(p1, gt, b);
  has_non_finite_coordinate(p2, gt, c);
  const double e[3][3] = {{b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                          {c[0] - b[0], c[1] - b[1], c[2] - b[2]},
                          {a[0] - c[0], a[1] - c[1], a[2] - c[2]}};
  const double smallest = Extent::smallest(), smallest_squared = smallest * smallest;
  for(int i = 0; i < 3; ++i)
    if(!(e[i][0] * e[i][0] + e[i][1] * e[i][1] + e[i][2] * e[i][2] >= smallest_squared))
      return true;
  const double n[3] = {e[0][1] * e[1][2] - e[0][2] * e[1][1], e[0][2] * e[1][0] - e[0][0] * e[1][2],
                       e[0][0] * e[1][1] - e[0][1] * e[1][0]};
  return !(n[0] * n[0] + n[1] * n[1] + n[2] * n[2] >= smallest_squared * smallest_squared);
}

// Degeneracy of a triangle with vertex indices `ids` and points `p0, p1, p2`:
// returns an empty string if the triangle is not degenerate, exactly or for
// double precision (is_too_small_for_double()). (The message is only built
// for a degenerate triangle: this runs once per face.)
template <class Point, class Traits>
std::string degeneracy_message(std::size_t face_index,
                               const std::array<std::size_t, 3>& ids,
                               const Point& p0, const Point& p1, const Point& p2,
                               const Traits& gt)
{
  const Point* p[3] = { &p0, &p1, &p2 };
  int repeated = -1, coincident = -1;
  for(int i = 0; i < 3 && repeated < 0; ++i)
    if(ids[i] == ids[(i + 1) % 3]) repeated = i;
  if(repeated < 0)
    for(int i = 0; i < 3 && coincident < 0; ++i)
      if(gt.equal_3_object()(*p[i], *p[(i + 1) % 3])) coincident = i;
  const bool collinear = repeated < 0 && coincident < 0 && gt.collinear_3_object()(p0, p1, p2);
  if(repeated < 0 && coincident < 0 && !collinear && !is_too_small_for_double(p0, p1, p2, gt))
    return std::string();

  std::ostringstream out;
  out << "face " << face_index << " (vertices " << ids[0] << ", " << ids[1] << ", " << ids[2]
      << ") is degenerate: ";
  if(repeated >= 0)
    out << "it uses vertex " << ids[repeated] << " twice";
  else if(coincident >= 0)
  {
    const std::size_t a = ids[coincident], b = ids[(coincident + 1) % 3];
    out << "vertices " << (std::min)(a, b) << " and " << (std::max)(a, b)
        << " are at the same position";
  }
  else if(collinear)
    out << "its three vertices are collinear";
  else
    out << "it is too small for double precision (an edge shorter than 2^-200, about 6e-61, or an area "
           "below 2^-401), where its squared lengths and cotangents underflow";
  return out.str();
}

// Message for more than one connected component. `face_component_sizes` is
// sorted here; `isolated` vertices (used by no face) are components too.
inline std::string disconnected_message(std::vector<std::size_t> face_component_sizes,
                                        std::size_t isolated,
                                        std::size_t first_isolated,
                                        const char* vertex_word,
                                        const char* vertices_word,
                                        const char* counted = " faces")
{
  std::sort(face_component_sizes.begin(), face_component_sizes.end(), std::greater<std::size_t>());
  const std::size_t total = face_component_sizes.size() + isolated;
  std::ostringstream out;
  out << "the input has " << total << " connected components, only one is supported: ";
  if(!face_component_sizes.empty())
  {
    out << face_component_sizes.size()
        << (face_component_sizes.size() == 1 ? " component" : " components")
        << " made of faces (sizes in" << counted << ", largest first: ";
    write_list(out, face_component_sizes);
    out << ")";
  }
  if(isolated != 0)
  {
    if(!face_component_sizes.empty()) out << " and ";
    out << isolated << " " << (isolated == 1 ? vertex_word : vertices_word)
        << " used by no face (the first is " << vertex_word << " " << first_isolated << ")";
  }
  return out.str();
}

// Check 7 of validate_polygon_soup(), shared with prepare_polygon_soup(): a
// breadth-first traversal over the face adjacency given by `partner` (record
// 3f+k, the edge from corner k of face f to the next, paired with the record
// of the other face of that edge; the maximum of Index where there is none)
// that decides, for each face, whether it must be flipped to agree with the
// first face of its component. Fills `component` (per face) and
// `component_sizes`, adds to `faces_to_flip` the flips of the smaller side of
// each component, and returns a record whose partner cannot be made
// consistent, or `none` if every component is orientable. `source(r)` is the
// vertex record r starts from.
template <class Index, class Source>
std::size_t propagate_orientation(const std::vector<Index>& partner, const std::size_t nf, const Source& source,
                                  std::vector<Index>& component, std::vector<std::size_t>& component_sizes,
                                  std::size_t& faces_to_flip)
{
  const Index no_index = (std::numeric_limits<Index>::max)();
  component.assign(nf, no_index);
  std::vector<char> flipped(nf, 0);
  std::size_t conflict = none;
  std::vector<Index> queue;
  queue.reserve(nf);
  for(std::size_t seed = 0; seed < nf; ++seed)
  {
    if(component[seed] != no_index) continue;
    const Index c = static_cast<Index>(component_sizes.size());
    queue.clear();
    queue.push_back(static_cast<Index>(seed));
    component[seed] = c;
    std::size_t flipped_in_component = 0;
    for(std::size_t q = 0; q < queue.size(); ++q)
    {
      const std::size_t f = queue[q];
      for(std::size_t k = 0; k < 3; ++k)
      {
        const std::size_t r = 3 * f + k, p = partner[r];
        if(p == no_index) continue;
        const std::size_t g = p / 3;
        const char same = (source(r) == source(p)) ? 1 : 0;
        const char wanted = static_cast<char>(flipped[f] ^ same);
        if(component[g] == no_index)
        {
          component[g] = c;
          flipped[g] = wanted;
          if(wanted) ++flipped_in_component;
          queue.push_back(static_cast<Index>(g));
        }
        else if(flipped[g] != wanted && conflict == none)
          conflict = r;
      }
    }
    component_sizes.push_back(queue.size());
    faces_to_flip += (std::min)(flipped_in_component, queue.size() - flipped_in_component);
  }
  return conflict;
}

// How check_triangle_soup() names faces and counts points used by no face.
struct Soup_check_options
{
  // If given, messages name triangle f "face (*face_labels)[f]" (the
  // polygon it was cut from), instead of "face f".
  const std::vector<std::size_t>* face_labels = nullptr;
  // If false, points used by no triangle are not components (and not counted).
  bool unused_points_are_components = true;
  // If true, the labels are of polygons cut into several triangles: counts
  // say "triangles".
  bool labels_are_polygons = false;
};

// Checks 5 to 9 of validate_polygon_soup(), on a soup of `nf` triangles whose
// indices are known to be valid. `Index` is the integer type used to store
// vertex indices, records (3 per face) and faces; `none` (its maximum) is
// reserved.
template <class Index, class PointIterator, class PolygonRange, class Traits>
void check_triangle_soup(const PointIterator points, const std::size_t nv,
                         const PolygonRange& polygons, const std::size_t nf,
                         const Traits& gt, Validation_report& report,
                         const Soup_check_options& options = Soup_check_options())
{
  const Index no_index = (std::numeric_limits<Index>::max)();
  typedef std::array<Index, 3> Triangle;
  auto label = [&options](std::size_t f) { return options.face_labels ? (*options.face_labels)[f] : f; };
  // Counts are of triangles, which are not the faces named when faces are labelled.
  const char* const counted = options.labels_are_polygons ? " triangles" : " faces";

  std::vector<Triangle> triangles;
  triangles.reserve(nf);
  for(const auto& polygon : polygons)
  {
    auto it = std::begin(polygon);
    Triangle t;
    for(int k = 0; k < 3; ++k, ++it) t[k] = static_cast<Index>(*it);
    triangles.push_back(t);
  }

  // 5. Degenerate triangles.
  for(std::size_t f = 0; f < nf; ++f)
  {
    const Triangle& t = triangles[f];
    const std::array<std::size_t, 3> ids = {{ t[0], t[1], t[2] }};
    std::string message = degeneracy_message(label(f), ids, points[t[0]], points[t[1]], points[t[2]], gt);
    if(!message.empty())
    {
      report.code = Error_code::ERROR_DEGENERATE_FACE;
      report.message = message;
      return;
    }
  }

  // 6. Edge table. Record r = 3*f + k is the edge from triangles[f][k] to
  // triangles[f][(k+1)%3]. Records are bucket-sorted by their smaller vertex
  // (a counting sort), then each (small) bucket is sorted by the larger vertex.
  const std::size_t nr = 3 * nf;
  auto source = [&](std::size_t r) -> std::size_t { return triangles[r / 3][r % 3]; };
  auto target = [&](std::size_t r) -> std::size_t { return triangles[r / 3][(r % 3 + 1) % 3]; };

  // After the placement below, bucket v is [bucket[v], bucket[v + 1]).
  std::vector<Index> bucket(nv + 2, 0);
  for(std::size_t r = 0; r < nr; ++r)
    ++bucket[(std::min)(source(r), target(r)) + 2];
  for(std::size_t v = 2; v < nv + 2; ++v)
    bucket[v] += bucket[v - 1];

  std::vector<std::pair<Index, Index> > records(nr); // (larger vertex, record)
  for(std::size_t r = 0; r < nr; ++r)
  {
    const std::size_t s = source(r), t = target(r);
    records[bucket[(std::min)(s, t) + 1]++] =
      std::make_pair(static_cast<Index>((std::max)(s, t)), static_cast<Index>(r));
  }

  std::vector<Index> partner(nr, no_index);
  std::size_t same_direction_edges = 0;
  std::size_t first_same_direction = none; // a record whose partner runs the same way
  std::vector<char> used(nv, 0);
  for(std::size_t v = 0; v < nv; ++v)
  {
    const std::size_t b = bucket[v], e = bucket[v + 1];
    if(b == e) continue;
    used[v] = 1;
    std::sort(records.begin() + b, records.begin() + e);
    for(std::size_t i = b; i < e; )
    {
      std::size_t j = i + 1;
      while(j < e && records[j].first == records[i].first) ++j;
      used[records[i].first] = 1;
      if(j - i > 2)
      {
        report.code = Error_code::ERROR_NON_MANIFOLD_EDGE;
        std::vector<std::size_t> faces;
        for(std::size_t k = i; k < j; ++k) faces.push_back(label(records[k].second / 3));
        std::ostringstream out;
        out << "edge (" << v << ", " << records[i].first << ") is non-manifold: it is shared by "
            << (j - i) << counted << (options.labels_are_polygons ? " (of faces " : " (faces ");
        write_list(out, faces);
        out << "), but an edge can belong to at most two faces";
        report.message = out.str();
        return;
      }
      if(j - i == 2)
      {
        const Index r1 = records[i].second, r2 = records[i + 1].second;
        partner[r1] = r2;
        partner[r2] = r1;
        if(source(r1) == source(r2))
        {
          if(first_same_direction == none) first_same_direction = r1;
          ++same_direction_edges;
        }
      }
      i = j;
    }
  }
  std::vector<std::pair<Index, Index> >().swap(records);
  std::vector<Index>().swap(bucket);

  // 7. Orientation, and the connected components over faces.
  std::vector<Index> component;
  std::vector<std::size_t> component_sizes;
  std::size_t faces_to_flip = 0;
  const std::size_t conflict = propagate_orientation(partner, nf, source, component, component_sizes, faces_to_flip);

  std::size_t isolated = 0, first_isolated = none;
  for(std::size_t v = 0; v < nv && options.unused_points_are_components; ++v)
    if(!used[v])
    {
      if(isolated == 0) first_isolated = v;
      ++isolated;
    }
  report.number_of_components = component_sizes.size() + isolated;

  if(conflict != none)
  {
    const std::size_t p = partner[conflict];
    const std::size_t f = conflict / 3, g = p / 3;
    const std::size_t s = source(conflict), t = target(conflict);
    report.code = Error_code::ERROR_NON_ORIENTABLE;
    std::ostringstream out;
    out << "the surface is not orientable: the " << component_sizes[component[f]]
        << counted << " of the component of face " << label(f)
        << " admit no consistent orientation (as on a Moebius strip); propagating an orientation"
        << " from face to face across shared edges, faces " << label(f) << " and " << label(g)
        << " always traverse their common edge (" << (std::min)(s, t) << ", " << (std::max)(s, t)
        << ") in the same direction";
    report.message = out.str();
    return;
  }
  if(same_direction_edges != 0)
  {
    const std::size_t r = first_same_direction, p = partner[r];
    report.code = Error_code::ERROR_INCONSISTENT_ORIENTATION;
    std::ostringstream out;
    out << "the faces are not consistently oriented: faces " << label((std::min)(r / 3, p / 3)) << " and "
        << label((std::max)(r / 3, p / 3)) << " traverse their common edge (" << source(r) << ", "
        << target(r) << ") in the same direction (" << same_direction_edges
        << (same_direction_edges == 1 ? " edge is" : " edges are")
        << " traversed twice the same way); the surface is orientable: flipping " << faces_to_flip
        << " of the " << nf << counted << " orients all faces consistently";
    report.message = out.str();
    return;
  }

  // 8. Non-manifold vertices. Corner 3*f + k is vertex v = triangles[f][k] in
  // face f. As the faces are now consistently oriented, the corners around v
  // can be walked like an umbrella in a halfedge structure: across the edge
  // leaving v in f (record 3f+k) to the corner of v in the next face, where v
  // is the target of the partner record; and backwards across the edge
  // arriving at v (record 3f+(k+2)%3). Every walk from an unvisited corner
  // covers one fan; a vertex with two walks is pinched.
  {
    std::vector<char> visited(nr, 0);
    std::vector<unsigned char> fans(nv, 0);
    std::size_t pinched = none, pinched_first_face = none, pinched_second_face = none;
    auto forward = [&](std::size_t c) -> std::size_t {
      const std::size_t p = partner[3 * (c / 3) + c % 3];
      return p == no_index ? none : 3 * (p / 3) + (p % 3 + 1) % 3;
    };
    auto backward = [&](std::size_t c) -> std::size_t {
      const std::size_t p = partner[3 * (c / 3) + (c % 3 + 2) % 3];
      return p == no_index ? none : p;
    };
    // Marks the corners of the fan of corner c0: forward until the walk closes
    // or reaches the border, then backward from c0 if it did not close.
    auto mark_fan = [&](std::size_t c0) {
      visited[c0] = 1;
      for(std::size_t c = forward(c0); c != none; c = forward(c))
      {
        if(c == c0) return;
        visited[c] = 1;
      }
      for(std::size_t c = backward(c0); c != none; c = backward(c))
        visited[c] = 1;
    };
    for(std::size_t c0 = 0; c0 < nr; ++c0)
    {
      if(visited[c0]) continue;
      mark_fan(c0);
      const std::size_t v = triangles[c0 / 3][c0 % 3];
      if(fans[v] < 2) ++fans[v];
      if(fans[v] == 2 && v < pinched)
      {
        pinched = v;
        pinched_second_face = c0 / 3;
      }
    }
    if(pinched != none)
    {
      // Details for the message: the faces at the vertex, and a face of another fan.
      std::size_t corners = 0, fan_count = 0;
      std::fill(visited.begin(), visited.end(), 0);
      for(std::size_t c0 = 0; c0 < nr; ++c0)
      {
        if(triangles[c0 / 3][c0 % 3] != pinched) continue;
        ++corners;
        if(visited[c0]) continue;
        if(fan_count == 0) pinched_first_face = c0 / 3;
        ++fan_count;
        mark_fan(c0);
      }
      report.code = Error_code::ERROR_NON_MANIFOLD_VERTEX;
      std::ostringstream out;
      out << "vertex " << pinched << " is non-manifold: its " << corners << counted << " form "
          << fan_count << " separate fans (faces " << label(pinched_first_face) << " and "
          << label(pinched_second_face) << " are in different fans), so the surface is pinched there";
      report.message = out.str();
      return;
    }
  }

  // 9. Connected components.
  if(report.number_of_components > 1)
  {
    report.code = Error_code::ERROR_DISCONNECTED;
    report.message = disconnected_message(component_sizes, isolated, first_isolated, "point", "points", counted);
  }
}

// Checks 1 to 3 of validate_polygon_soup(), the third one on every point
// or only on those that polygons use: returns the number of polygons.
template <class PointIterator, class PolygonRange, class Traits>
std::size_t check_soup_elements(const PointIterator points_begin, const std::size_t nv,
                                const PolygonRange& polygons, const Traits& gt, Validation_report& report,
                                bool check_unused_points = true)
{
  // 1. Empty.
  if(std::begin(polygons) == std::end(polygons))
  {
    report.code = Error_code::ERROR_EMPTY_MESH;
    std::ostringstream out;
    out << "the polygon soup has no polygon (it has " << nv << " points)";
    report.message = out.str();
    return 0;
  }

  // 2. Indices out of range.
  std::size_t nf = 0;
  for(const auto& polygon : polygons)
  {
    for(const auto& index : polygon)
    {
      std::size_t i = 0;
      if(!to_size_t(index, i) || i >= nv)
      {
        report.code = Error_code::ERROR_INVALID_VERTEX_INDEX;
        std::ostringstream out;
        out << "face " << nf << " refers to point " << index << ", but the valid point indices are 0 to "
            << (nv == 0 ? std::string("none (there is no point)") : std::to_string(nv - 1));
        report.message = out.str();
        return 0;
      }
    }
    ++nf;
  }

  // 3. Non-finite coordinates.
  std::vector<char> used(check_unused_points ? 0 : nv, 0);
  if(!check_unused_points)
    for(const auto& polygon : polygons)
      for(const auto& index : polygon) used[static_cast<std::size_t>(index)] = 1;
  Extent extent;
  for(std::size_t i = 0; i < nv; ++i)
  {
    if(!check_unused_points && !used[i])
      continue;
    std::array<double, 3> xyz;
    if(has_non_finite_coordinate(points_begin[i], gt, xyz))
    {
      report.code = Error_code::ERROR_NON_FINITE_COORDINATE;
      report.message = non_finite_message("point", i, xyz);
      return 0;
    }
    extent.add(xyz);
  }
  report.message = extent.out_of_range_message();
  if(!report.message.empty())
  {
    report.code = Error_code::ERROR_COORDINATE_OUT_OF_RANGE;
    return 0;
  }

  return nf;
}

// Checks 5 to 9 of validate_polygon_soup() on `nf` triangles with valid
// indices, with 32-bit indices when they fit (half the memory traffic).
template <class PointIterator, class PolygonRange, class Traits>
void check_triangles(const PointIterator points_begin, const std::size_t nv, const PolygonRange& triangles,
                     const std::size_t nf, const Traits& gt, Validation_report& report,
                     const Soup_check_options& options = Soup_check_options())
{
  if(3 * nf < (std::numeric_limits<std::uint32_t>::max)() &&
     nv < (std::numeric_limits<std::uint32_t>::max)())
    check_triangle_soup<std::uint32_t>(points_begin, nv, triangles, nf, gt, report, options);
  else
    check_triangle_soup<std::size_t>(points_begin, nv, triangles, nf, gt, report, options);
}

} // namespace validation
} // namespace internal

/// \ingroup PkgGlobalConformalParameterizationValidation
///
/// \brief checks that a polygon soup describes a connected, oriented,
/// edge- and vertex-manifold triangle surface, so that it can be turned into
/// a halfedge mesh with nothing repaired on the way.
///
/// Use it on the output of `CGAL::IO::read_polygon_soup()` (or of
/// `read_polygon_soup_file()`), before building a halfedge mesh: a halfedge
/// data structure cannot even hold a non-manifold edge or a non-orientable
/// surface, `CGAL::IO::read_polygon_mesh()` only returns `false` on such a
/// file (CGAL 5.5), without saying why, and
/// `CGAL::Polygon_mesh_processing::IO::read_polygon_mesh()` repairs
/// orientation and non-manifold vertices without saying what it changed.
///
/// The checks run in the following order, and the first failing one is
/// reported:
///  1. `Error_code::ERROR_EMPTY_MESH`: there is no polygon.
///  2. `Error_code::ERROR_INVALID_VERTEX_INDEX`: a polygon refers to a point that does not
///     exist (negative index, or not smaller than the number of points).
///  3. `Error_code::ERROR_NON_FINITE_COORDINATE`: a point (used or not) has a NaN or
///     infinite coordinate; `Error_code::ERROR_COORDINATE_OUT_OF_RANGE`: the points'
///     bounding box is less than \f$2^{-200}\f$ across, or a coordinate
///     exceeds \f$2^{200}\f$ in magnitude (about 6e-61 and 1.6e60), where
///     squared lengths and areas overflow or underflow.
///  4. `Error_code::ERROR_NON_TRIANGLE_FACE`: a polygon does not have exactly three vertices.
///  5. `Error_code::ERROR_DEGENERATE_FACE`: a triangle repeats an index, or its three points
///     are collinear (two equal points included), as decided exactly by the
///     traits' `Collinear_3`, with no tolerance; or, in double precision, an
///     edge is shorter than \f$2^{-200}\f$ or the area is below \f$2^{-401}\f$
///     (where squared lengths and cotangents underflow).
///  6. `Error_code::ERROR_NON_MANIFOLD_EDGE`: an undirected edge belongs to more than two
///     triangles.
///  7. Orientation, if two triangles traverse their common edge in the same
///     direction: the faces are flipped in a breadth-first traversal of the face
///     adjacency to decide whether the surface is orientable. If it is,
///     `Error_code::ERROR_INCONSISTENT_ORIENTATION` (the message says how many faces would
///     need flipping); if not, `Error_code::ERROR_NON_ORIENTABLE`.
///  8. `Error_code::ERROR_NON_MANIFOLD_VERTEX`: the triangles around a point form more than
///     one fan (a fan being a maximal set of triangles around the point that
///     are connected through edges incident to the point).
///  9. `Error_code::ERROR_DISCONNECTED`: there is more than one connected component; a point
///     used by no triangle counts as a component of its own.
///
/// Faces are named by their position in `polygons` and vertices by their
/// index in `points`, both starting at 0. The running time is linear in the
/// size of the soup (an edge table is bucket-sorted), plus sorting the
/// component sizes.
///
/// \tparam PointRange a model of `RandomAccessRange` whose value type is the
///         point type of `geom_traits`.
/// \tparam PolygonRange a model of `Range` whose value type is a model of
///         `Range` of integral indices into `points` (typically `std::size_t`).
/// \tparam NamedParameters a sequence of CGAL named parameters (`CGAL::parameters`).
///
/// \param points the points of the soup.
/// \param polygons the polygons of the soup, each one a range of indices into `points`.
/// \param np optional named parameters, among:
///   - `CGAL::parameters::geom_traits(gt)`: an instance of a model of `Kernel`,
///     compatible with the point type, whose functors `Compute_x_3`,
///     `Compute_y_3`, `Compute_z_3`, `Equal_3` and `Collinear_3` are used.
///     Default: the kernel of the point type, given by `CGAL::Kernel_traits`.
///
/// \return a `Validation_report` with the first problem found (`Error_code::OK` if none),
///         its message, and the number of connected components when it was
///         computed (from check 7 on).
template <class PointRange, class PolygonRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Validation_report validate_polygon_soup(const PointRange& points,
                                        const PolygonRange& polygons,
                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  namespace V = internal::validation;
  using parameters::choose_parameter;
  using parameters::get_parameter;

  typedef typename boost::range_value<PointRange>::type                      Point_3;
  typedef typename internal_np::Lookup_named_param_def<
            internal_np::geom_traits_t, NamedParameters,
            typename CGAL::Kernel_traits<Point_3>::Kernel>::type             Geom_traits;

  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, internal_np::geom_traits));

  Validation_report report;
  const auto points_begin = std::begin(points);
  const std::size_t nv = static_cast<std::size_t>(std::distance(points_begin, std::end(points)));

  // 1. to 3.
  const std::size_t nf = V::check_soup_elements(points_begin, nv, polygons, gt, report);
  if(!report.is_valid())
    return report;

  // 4. Non-triangle polygons.
  {
    std::size_t f = 0;
    for(const auto& polygon : polygons)
    {
      std::size_t size = 0;
      for(auto it = std::begin(polygon); it != std::end(polygon); ++it) ++size;
      if(size != 3)
      {
        report.code = Error_code::ERROR_NON_TRIANGLE_FACE;
        std::vector<std::size_t> ids;
        for(const auto& index : polygon) ids.push_back(static_cast<std::size_t>(index));
        std::ostringstream out;
        out << "face " << f << " has " << size << " vertices";
        if(!ids.empty())
        {
          out << " (vertices ";
          V::write_list(out, ids);
          out << ")";
        }
        if(size > 3)
          out << "; only triangles are supported: triangulate the polygons first, with"
                 " prepare_polygon_soup() (which uses CGAL::Polygon_mesh_processing::triangulate_faces()),"
                 " see the user manual, section \"Reading Meshes\"";
        else
          out << "; a face needs three vertices";
        report.message = out.str();
        return report;
      }
      ++f;
    }
  }

  // 5. to 9.
  V::check_triangles(points_begin, nv, polygons, nf, gt, report);
  return report;
}

/// \ingroup PkgGlobalConformalParameterizationValidation
///
/// \brief checks that a halfedge mesh is a non-empty, connected,
/// vertex-manifold surface of non-degenerate triangles with finite coordinates.
///
/// Non-manifold edges and non-orientable surfaces cannot be represented by a
/// halfedge data structure, so they are not checked here; use
/// `validate_polygon_soup()` on the file contents to detect them.
///
/// The checks run in the following order, and the first failing one is
/// reported:
///  1. `Error_code::ERROR_EMPTY_MESH`: the mesh has no face.
///  2. `Error_code::ERROR_NON_TRIANGLE_FACE`: a face does not have exactly three vertices.
///  3. `Error_code::ERROR_NON_FINITE_COORDINATE`: a vertex has a NaN or infinite coordinate;
///     `Error_code::ERROR_COORDINATE_OUT_OF_RANGE`: the mesh is less than \f$2^{-200}\f$
///     across or a coordinate exceeds \f$2^{200}\f$ in magnitude.
///  4. `Error_code::ERROR_DEGENERATE_FACE`: a face repeats a vertex, or its three points are
///     collinear (two equal points included), as decided exactly by the traits'
///     `Collinear_3`, with no tolerance; or, in double precision, an edge is
///     shorter than \f$2^{-200}\f$ or the area is below \f$2^{-401}\f$ (where
///     squared lengths and cotangents underflow).
///  5. `Error_code::ERROR_NON_MANIFOLD_VERTEX`: walking around a vertex with
///     `halfedges_around_target()` does not reach all the halfedges that point to
///     it, or reaches more than one border halfedge (its faces form more than
///     one fan).
///  6. `Error_code::ERROR_DISCONNECTED`: the faces, connected through their shared edges,
///     form more than one component; a vertex incident to no face counts as a
///     component of its own.
///
/// Vertices and faces are named by their position in the iteration order of
/// `vertices(tm)` and `faces(tm)`, starting at 0 (for a `CGAL::Surface_mesh`
/// without removed elements, this is the index of the element). These indices
/// are kept in temporary dynamic property maps: nothing is stored in `tm`, and
/// `tm` is not modified. The running time is linear in the size of the mesh.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`.
/// \tparam NamedParameters a sequence of CGAL named parameters (`CGAL::parameters`).
///
/// \param tm the mesh to check.
/// \param np optional named parameters, among:
///   - `CGAL::parameters::vertex_point_map(vpm)`: a model of
///     `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::vertex_descriptor`
///     as key type and the point type as value type.
///     Default: `get(CGAL::vertex_point, tm)`; if this parameter is omitted, an
///     internal property map for `CGAL::vertex_point_t` must be available in
///     `TriangleMesh`.
///   - `CGAL::parameters::geom_traits(gt)`: an instance of a model of `Kernel`,
///     compatible with the point type, whose functors `Compute_x_3`,
///     `Compute_y_3`, `Compute_z_3`, `Equal_3` and `Collinear_3` are used.
///     Default: the kernel of the point type of the vertex point map, given by
///     `CGAL::Kernel_traits`.
///
/// \return a `Validation_report` with the first problem found (`Error_code::OK` if none),
///         its message, and the number of connected components when it was
///         computed (check 6).
template <class TriangleMesh,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Validation_report validate_triangle_mesh(const TriangleMesh& tm,
                                         const NamedParameters& np = CGAL::parameters::default_values())
{
  namespace V = internal::validation;
  using parameters::choose_parameter;
  using parameters::get_parameter;

  typedef boost::graph_traits<TriangleMesh>                                  Graph_traits;
  typedef typename Graph_traits::vertex_descriptor                           vertex_descriptor;
  typedef typename Graph_traits::halfedge_descriptor                         halfedge_descriptor;
  typedef typename Graph_traits::face_descriptor                             face_descriptor;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type        Geom_traits;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type Vertex_point_map;
  typedef CGAL::dynamic_vertex_property_t<std::size_t>                       Vertex_index_tag;
  typedef CGAL::dynamic_face_property_t<std::size_t>                         Face_index_tag;
  typedef typename boost::property_map<TriangleMesh, Vertex_index_tag>::const_type Vertex_index_map;
  typedef typename boost::property_map<TriangleMesh, Face_index_tag>::const_type   Face_index_map;

  const Vertex_point_map vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                                get_const_property_map(CGAL::vertex_point, tm));
  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, internal_np::geom_traits));

  Validation_report report;

  // Temporary indices, in iteration order.
  Vertex_index_map vertex_index = get(Vertex_index_tag(), tm);
  Face_index_map face_index = get(Face_index_tag(), tm);
  std::size_t nv = 0, nf = 0;
  for(vertex_descriptor v : vertices(tm)) put(vertex_index, v, nv++);
  for(face_descriptor f : faces(tm)) put(face_index, f, nf++);
  const std::size_t halfedge_bound = static_cast<std::size_t>(num_halfedges(tm));

  // 1. Empty.
  if(nf == 0)
  {
    report.code = Error_code::ERROR_EMPTY_MESH;
    std::ostringstream out;
    out << "the mesh has no face (it has " << nv << " vertices)";
    report.message = out.str();
    return report;
  }

  // The indices of the vertices of a face, for messages.
  auto face_vertex_indices = [&](face_descriptor f) {
    std::vector<std::size_t> ids;
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
    {
      if(ids.size() == V::max_listed + 1) break;
      ids.push_back(get(vertex_index, target(h, tm)));
    }
    return ids;
  };

  // Checks 2 to 6 only read the mesh, and 3 to 5 are safe on any halfedge
  // structure (every walk is bounded), so they run in two parts: 3, 4, 5 and
  // 2, 6 (check 6 walks faces, which check 2 must have found to be
  // triangles). On large meshes the parts run on two threads (at 1M faces
  // the checks take about 1, 6, 12 and 5, 12 ms). The report is the first
  // failure in the documented order, as if the checks had run one by one.
  Validation_report triangles, points, umbrellas;

  // 2. Non-triangle faces.
  auto check_triangles = [&]() {
    for(face_descriptor f : faces(tm))
    {
      std::size_t size = 0;
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
      {
        CGAL_USE(h);
        if(++size > halfedge_bound) break; // a corrupted cycle; never loops forever
      }
      if(size != 3)
      {
        triangles.code = Error_code::ERROR_NON_TRIANGLE_FACE;
        std::ostringstream out;
        out << "face " << get(face_index, f) << " has " << size << " vertices (vertices ";
        V::write_list(out, face_vertex_indices(f));
        out << "); only triangles are supported";
        triangles.message = out.str();
        return;
      }
    }
  };

  // 3. Non-finite coordinates, then 4. Degenerate faces.
  auto check_points = [&]() {
    V::Extent extent;
    for(vertex_descriptor v : vertices(tm))
    {
      std::array<double, 3> xyz;
      if(V::has_non_finite_coordinate(get(vpm, v), gt, xyz))
      {
        points.code = Error_code::ERROR_NON_FINITE_COORDINATE;
        points.message = V::non_finite_message("vertex", get(vertex_index, v), xyz);
        return;
      }
      extent.add(xyz);
    }
    points.message = extent.out_of_range_message();
    if(!points.message.empty())
    {
      points.code = Error_code::ERROR_COORDINATE_OUT_OF_RANGE;
      return;
    }
    for(face_descriptor f : faces(tm))
    {
      const halfedge_descriptor h0 = halfedge(f, tm);
      const halfedge_descriptor h1 = next(h0, tm);
      const halfedge_descriptor h2 = next(h1, tm);
      const vertex_descriptor v0 = target(h0, tm), v1 = target(h1, tm), v2 = target(h2, tm);
      if(v0 != v1 && v1 != v2 && v2 != v0 &&
         !gt.equal_3_object()(get(vpm, v0), get(vpm, v1)) &&
         !gt.equal_3_object()(get(vpm, v1), get(vpm, v2)) &&
         !gt.equal_3_object()(get(vpm, v2), get(vpm, v0)) &&
         !gt.collinear_3_object()(get(vpm, v0), get(vpm, v1), get(vpm, v2)) &&
         !V::is_too_small_for_double(get(vpm, v0), get(vpm, v1), get(vpm, v2), gt))
        continue;
      const std::array<std::size_t, 3> ids = {{ get(vertex_index, v0), get(vertex_index, v1),
                                                get(vertex_index, v2) }};
      points.code = Error_code::ERROR_DEGENERATE_FACE;
      points.message = V::degeneracy_message(get(face_index, f), ids,
                                             get(vpm, v0), get(vpm, v1), get(vpm, v2), gt);
      return;
    }
  };

  // 5. Non-manifold vertices: the umbrella walked from halfedge(v) must reach
  // every halfedge pointing to v, with at most one border halfedge among them.
  // The umbrellas of distinct vertices are disjoint, so all are complete if
  // and only if their sizes add up to the number of halfedges; only if they do
  // not (or a vertex has two border halfedges) is the offending vertex
  // searched, with a count of the halfedges pointing to each vertex.
  // The same walk finds the vertices incident to no face.
  std::size_t isolated = 0;
  vertex_descriptor first_isolated = Graph_traits::null_vertex();
  auto check_umbrellas = [&]() {
    std::size_t number_of_halfedges = 0;
    for(halfedge_descriptor h : halfedges(tm)) { CGAL_USE(h); ++number_of_halfedges; }

    auto walk = [&](halfedge_descriptor start, std::size_t cap, std::size_t& reached, std::size_t& borders) {
      reached = 0;
      borders = 0;
      for(halfedge_descriptor h : halfedges_around_target(start, tm))
      {
        ++reached;
        if(is_border(h, tm)) ++borders;
        if(reached > cap) break; // a corrupted cycle; never loops forever
      }
    };

    std::size_t total_reached = 0;
    bool pinched = false;
    for(vertex_descriptor v : vertices(tm))
    {
      const halfedge_descriptor start = halfedge(v, tm);
      std::size_t reached = 0, borders = 0;
      if(start != Graph_traits::null_halfedge())
        walk(start, number_of_halfedges, reached, borders);
      total_reached += reached;
      if(borders > 1) pinched = true;
      if(reached == borders) // no incident face
      {
        if(isolated == 0) first_isolated = v;
        ++isolated;
      }
    }
    if(!pinched && total_reached == number_of_halfedges)
      return;

    std::vector<std::size_t> incoming(nv, 0);
    for(halfedge_descriptor h : halfedges(tm))
      ++incoming[get(vertex_index, target(h, tm))];
    for(vertex_descriptor v : vertices(tm))
    {
      const std::size_t i = get(vertex_index, v);
      const halfedge_descriptor start = halfedge(v, tm);
      std::size_t reached = 0, borders = 0;
      if(start != Graph_traits::null_halfedge())
        walk(start, incoming[i], reached, borders);
      if(reached == incoming[i] && borders <= 1) continue;
      umbrellas.code = Error_code::ERROR_NON_MANIFOLD_VERTEX;
      std::ostringstream out;
      out << "vertex " << i << " is non-manifold: its faces form more than one fan (";
      if(reached != incoming[i])
        out << "walking around it reaches " << reached << " of the " << incoming[i]
            << " halfedges that point to it";
      else
        out << "walking around it meets " << borders
            << " border halfedges, where a manifold vertex has at most one";
      out << "), so the surface is pinched there";
      umbrellas.message = out.str();
      return;
    }
  };

  // 6. Connected components over faces, through their shared edges, by
  // union-find in face order: neighbouring faces are mostly close in that
  // order, where a depth-first search jumps across the mesh. Each root is the
  // smallest face of its set (parents precede their children), so one pass
  // in increasing order points every face at its root, and components come
  // in the order of their first face.
  std::vector<std::size_t> component_sizes;
  auto count_components = [&]() {
    // Both per face: advised for huge pages, as fresh 4 KiB pages are slow to fault in.
    std::vector<std::size_t> parent = internal::large_vector<std::size_t>(nf);
    for(std::size_t i = 0; i < nf; ++i) parent[i] = i;
    auto find = [&parent](std::size_t a) {
      while(parent[a] != a)
        a = parent[a] = parent[parent[a]];
      return a;
    };
    for(face_descriptor f : faces(tm))
    {
      const std::size_t i = get(face_index, f);
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
      {
        const halfedge_descriptor o = opposite(h, tm);
        if(is_border(o, tm)) continue;
        const std::size_t j = get(face_index, face(o, tm));
        if(j >= i) continue; // each shared edge once
        const std::size_t a = find(i), b = find(j);
        if(a != b) parent[(std::max)(a, b)] = (std::min)(a, b);
      }
    }
    std::vector<std::size_t> number = internal::large_vector<std::size_t>(nf, V::none); // per root, its component
    for(std::size_t i = 0; i < nf; ++i)
    {
      parent[i] = parent[parent[i]];
      if(parent[i] == i)
      {
        number[i] = component_sizes.size();
        component_sizes.push_back(0);
      }
      ++component_sizes[number[parent[i]]];
    }
  };

  auto points_and_umbrellas = [&]() {
    check_points();
    if(points.is_valid())
      check_umbrellas();
  };
  auto triangles_and_components = [&]() {
    check_triangles();
    if(triangles.is_valid())
      count_components();
  };
  if(nf < V::faces_for_two_threads)
  {
    triangles_and_components();
    if(!triangles.is_valid())
      return triangles;
    points_and_umbrellas();
  }
  else
  {
    std::future<void> other = internal::start_beside(triangles_and_components);
    points_and_umbrellas();
    other.get();
  }
  for(const Validation_report* failed : {&triangles, &points, &umbrellas})
    if(!failed->is_valid())
      return *failed;

  report.number_of_components = component_sizes.size() + isolated;
  if(report.number_of_components > 1)
  {
    report.code = Error_code::ERROR_DISCONNECTED;
    report.message = V::disconnected_message(component_sizes, isolated,
                                             isolated == 0 ? V::none : get(vertex_index, first_isolated),
                                             "vertex", "vertices");
  }
  return report;
}

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_VALIDATE_H
