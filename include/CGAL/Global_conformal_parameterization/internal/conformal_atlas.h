// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_CONFORMAL_ATLAS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_CONFORMAL_ATLAS_H

#include <CGAL/Global_conformal_parameterization/internal/library_mode.h>
#include <CGAL/Global_conformal_parameterization/Chart_domain.h>
#include <CGAL/Global_conformal_parameterization/Conformal_atlas.h>
#include <CGAL/Global_conformal_parameterization/internal/Topology_data.h>
#include <CGAL/Global_conformal_parameterization/internal/refined_map.h>

#include <Eigen/Core>

#include <cmath>
#include <complex>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

// The conformal atlas of Gu & Yau (SGP 2003, section 5) on a map whose
// triangles are all positive (the zeros of the form are vertices, see
// branch_points.h): such a map is a translation surface, flat but at the
// zeros, where a simple zero has the angle 4 pi. A handle separator is a
// pair of saddle connections (straight segments between zeros, through no
// other zero) with the same holonomy, leaving the first zero in the same
// direction on its two sheets and both ending at the second zero; their
// union is a closed curve, and it separates the surface exactly when it is
// null-homologous. Cutting along g - 1 disjoint separators leaves g tori
// with slits (each part has positive area, so none is a sphere), each of
// which maps once onto the parallelogram of its periods.
//
// The search: the flat metric is triangulated again with the zeros as its
// only vertices (flat_triangulation.h: 8g - 8 triangles whatever the mesh),
// where unfolding lists every saddle connection up to the search length;
// two with the same ends and holonomy are the same segment on both sheets of
// the first zero, and only these are traced on the map (the corridor of
// crossed edges, then the straight segment to the zero's developed position
// checked against every crossed edge with exact predicates); the pair is
// kept when the integrals of the integer cocycles along the closed curve are
// all zero (integers, rounded from sums of barycentric differences).
// Pairs that share a zero or meet (exactly, face by face) are in conflict;
// a depth-first search pairs the most constrained zero first, shortest
// pairs first, and backtracks. The separators are
// then cut exactly (faces split along the segments), so that each chart
// covers its parallelogram once and meets the others by translations.

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// A straight segment between two zeros of a translation surface given by a
// refined map: the corner it leaves its first zero by, the edges it
// crosses, and its integrals of the integer cocycles.
struct Saddle_connection
{
  int from = no_index, to = no_index;
  int start = no_index;             // halfedge leaving `from` in the face the segment starts in
  Complex holonomy;                 // developed end minus start
  std::vector<int> crossed;         // halfedges crossed, each of the face being left
  std::vector<double> parameter;    // where, from their source
  std::vector<double> homology;     // integrals of the 2g cocycles
  double length() const { return std::abs(holonomy); }
};

struct Separator_data
{
  int from = no_index, to = no_index; // the first zero and the second
  Complex holonomy;                   // of each half
  std::vector<Complex> legs;          // the image of each half, bend to bend (one leg when straight)
  std::vector<int> vertices;          // the closed path of the cut map: first zero, ..., second zero, ..., back
};

struct Atlas_search_report
{
  std::size_t zeros = 0;
  std::size_t flat_triangles = 0;     // of the triangulation with the zeros as its only vertices
  std::size_t flat_vertices_left = 0; // in it, not zeros
  std::size_t saddle_connections = 0; // listed on it, each once
  std::size_t pairs = 0;              // null-homologous pairs (separator candidates)
  std::size_t bent_pairs = 0;         // of them, pairs of bent arcs (Flat_triangulation::parallel_arcs)
  std::size_t tried = 0;              // pairs tried in the depth-first search
  std::size_t found = 0;              // most separators held at once
  double search_length = 0.;          // in units of the square root of the flat area
  bool listing_over_budget = false;   // a listing of saddle connections went past its budget (Flat_triangulation::Listing)
};

struct Atlas_data
{
  std::string failure;              // empty on success
  std::vector<int> face_chart;      // per face of the (cut) map
  std::vector<Complex> corner_uv;   // per corner of the (cut) map, in its chart
  std::vector<Atlas_chart> charts;
  std::vector<Separator_data> separators;
  double transition_residual = 0.;  // across separator edges: how far from a translation
  Atlas_search_report report;
  bool map_changed = false;         // the map was cut, or began to be (separators were found)
};

// Which steps of the separator search to run (Atlas_builder::find_separators()):
// all of them, those up to 2^near_doublings times the search length (with
// the bent pairs beside them), or the straight pairs farther than that (and
// the bent pairs beside them). With bent separators only, the one step is a
// near one.
enum class Search_steps { ALL, NEAR, FAR };
constexpr int near_doublings = 1;

// Whether the options have far steps at all.
inline bool has_far_steps(const Atlas_options& options)
{
  return options.separator_shapes != Separator_shapes::BENT_ONLY && options.search_doublings > near_doublings;
}

// The bent pairs listed by the search of a form (conformal_atlas_impl.h),
// kept by the caller for the far steps of the same form on the same map.
struct Bent_pairs;

// The atlas of a form from its map, whose triangles are all positive (the
// search above, its `steps`); `map` is cut along the separators found, and
// left as it was when none are (Atlas_data::map_changed). Where `bent_pairs`
// is empty, the search keeps there the bent pairs it lists; where it is not,
// it holds those an earlier search listed on this map, uncut, and the search
// takes them instead (they depend only on the map and the options).
// `needless` is asked between the steps of the search: once it returns true
// (another search has the atlas), the search ends with a failure.
CGAL_GCP_INLINE_FUNCTION
Atlas_data build_conformal_atlas(const Topology_data& topology, Refined_map& map, const Atlas_options& options,
                                 Search_steps steps, std::shared_ptr<Bent_pairs>& bent_pairs,
                                 const std::function<bool()>& needless);

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#if !defined(CGAL_GCP_COMPILED_LIBRARY)
#include <CGAL/Global_conformal_parameterization/internal/conformal_atlas_impl.h>
#endif

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_CONFORMAL_ATLAS_H
