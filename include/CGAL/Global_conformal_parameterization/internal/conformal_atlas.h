// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_CONFORMAL_ATLAS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_CONFORMAL_ATLAS_H

#include <CGAL/Global_conformal_parameterization/Chart_domain.h>
#include <CGAL/Global_conformal_parameterization/Conformal_atlas.h>
#include <CGAL/Global_conformal_parameterization/internal/Topology_data.h>
#include <CGAL/Global_conformal_parameterization/internal/refined_map.h>
#include <CGAL/Global_conformal_parameterization/internal/uv_map.h>
#include <CGAL/Global_conformal_parameterization/internal/zeros.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <utility>
#include <vector>

// The conformal atlas of Gu & Yau (SGP 2003, section 5): handle separators
// through pairs of zeros, traced as straight segments of the flat metric
// |phi|^2, and one parallelogram chart per handle.
//
// The flat metric is read off the map of the fundamental domain: each face is
// the triangle of its corner coordinates, and crossing an edge moves to the
// neighbour's frame by a translation (zero inside the fundamental domain, a
// period across the cut graph). Straight lines are traced face by face in
// these frames; at a zero of multiplicity k the faces around the vertex wind
// k + 1 times, so a direction has k + 1 lifts.

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// A rank <= 2 sublattice of Z^n given by generators, kept as an echelon basis
// (unimodular row operations only, so its rows stay a Z-basis of the span),
// each row carrying a complex value that the same operations combine: the
// period of the loop whose intersection numbers the row holds.
class Integer_span_with_periods
{
public:
  explicit Integer_span_with_periods(std::size_t n) : n_(n) {}

  // Adds a generator; false on overflow or once the rank would exceed 2.
  bool insert(std::vector<long long> v, Complex period)
  {
    std::size_t row = 0;
    for(;;)
    {
      const std::size_t lead = leading(v);
      if(lead == n_)
        return true; // in the span already; `period` was a combination of the rows' up to round-off
      if(row == rows_.size() || leading(rows_[row]) > lead)
      {
        if(rows_.size() == 2)
          return false;
        rows_.insert(rows_.begin() + std::ptrdiff_t(row), v);
        periods_.insert(periods_.begin() + std::ptrdiff_t(row), period);
        return true;
      }
      if(leading(rows_[row]) == lead)
      {
        // [r; v] <- [a b; -v/g r/g] [r; v], determinant 1.
        long long a = 0, b = 0;
        const long long r_lead = rows_[row][lead], v_lead = v[lead];
        const long long g = extended_gcd(r_lead, v_lead, a, b);
        const long long c = -v_lead / g, d = r_lead / g;
        for(std::size_t j = 0; j < n_; ++j)
        {
          const long long r = rows_[row][j], w = v[j];
          if(std::abs(r) > limit || std::abs(w) > limit)
            return false;
          rows_[row][j] = a * r + b * w;
          v[j] = c * r + d * w;
        }
        const Complex pr = periods_[row], pv = period;
        periods_[row] = double(a) * pr + double(b) * pv;
        period = double(c) * pr + double(d) * pv;
      }
      ++row;
    }
  }

  std::size_t rank() const { return rows_.size(); }
  const std::vector<long long>& row(std::size_t i) const { return rows_[i]; }
  Complex period(std::size_t i) const { return periods_[i]; }

private:
  static constexpr long long limit = 1LL << 30;

  std::size_t leading(const std::vector<long long>& v) const
  {
    std::size_t j = 0;
    while(j < n_ && v[j] == 0)
      ++j;
    return j;
  }

  static long long extended_gcd(long long a, long long b, long long& x, long long& y)
  {
    long long x0 = 1, y0 = 0, x1 = 0, y1 = 1;
    while(b != 0)
    {
      const long long q = a / b;
      long long t = a - q * b; a = b; b = t;
      t = x0 - q * x1; x0 = x1; x1 = t;
      t = y0 - q * y1; y0 = y1; y1 = t;
    }
    if(a < 0) { a = -a; x0 = -x0; y0 = -y0; }
    x = x0;
    y = y0;
    return a;
  }

  std::size_t n_;
  std::vector<std::vector<long long> > rows_;
  std::vector<Complex> periods_;
};

// Straight lines of the flat metric of a closed form, on the corner
// coordinates of the fundamental domain.
class Flat_tracer
{
public:
  struct Crossing
  {
    int halfedge;      // the halfedge of the face being left
    double parameter;  // where, from its source (0) to its target (1)
  };

  Flat_tracer(const Indexed_mesh& m, const std::vector<Complex>& uv) : m_(m), uv_(uv)
  {
    // Corners around each vertex, in compressed rows.
    star_begin_.assign(m.number_of_vertices + 1, 0);
    for(int v : m.face_vertex)
      ++star_begin_[std::size_t(v) + 1];
    for(std::size_t v = 0; v < m.number_of_vertices; ++v)
      star_begin_[v + 1] += star_begin_[v];
    star_.resize(m.face_vertex.size());
    std::vector<int> fill(star_begin_.begin(), star_begin_.end() - 1);
    for(std::size_t h = 0; h < m.face_vertex.size(); ++h)
      star_[std::size_t(fill[std::size_t(m.face_vertex[h])]++)] = int(h);
  }

  // Translation from the frame of face(h) to the frame of face(twin(h)).
  Complex transition(int h) const
  {
    const int t = m_.twin[h];
    return 0.5 * ((uv_[t] - uv_[Indexed_mesh::next(h)]) + (uv_[Indexed_mesh::next(t)] - uv_[h]));
  }

  // The corners at v (halfedges leaving v) whose angle contains direction d.
  std::vector<int> lifts(int v, Complex d) const
  {
    std::vector<int> corners;
    for(int i = star_begin_[v]; i < star_begin_[v + 1]; ++i)
    {
      const int h = star_[std::size_t(i)];
      const Complex a = uv_[Indexed_mesh::next(h)] - uv_[h], b = uv_[Indexed_mesh::prev(h)] - uv_[h];
      if(cross2(a, b) > 0. && cross2(a, d) >= 0. && cross2(d, b) > 0.)
        corners.push_back(h);
    }
    return corners;
  }

  // The edge joining vertices a and b, or no_index.
  int edge_between(int a, int b) const
  {
    for(int i = star_begin_[a]; i < star_begin_[a + 1]; ++i)
    {
      const int h = star_[std::size_t(i)];
      if(m_.target(h) == b)
        return m_.halfedge_edge[h];
    }
    for(int i = star_begin_[b]; i < star_begin_[b + 1]; ++i)
    {
      const int h = star_[std::size_t(i)];
      if(m_.target(h) == a)
        return m_.halfedge_edge[h];
    }
    return no_index;
  }

  // Traces the segment of direction d (unit) and length `length` from the
  // corner `start` through the faces, calling visit(face, origin) in each face
  // with the segment's origin in that face's frame. Stops early when visit
  // returns false, at a border or blocked edge, or if it runs round in circles.
  // Returns the face where the segment ends (no_index if it stopped early).
  template <class Visitor>
  int trace(int start, Complex d, double length, const std::vector<char>& blocked, Visitor&& visit,
            std::vector<Crossing>* crossings) const
  {
    int f = Indexed_mesh::face_of(start);
    Complex origin = uv_[start];
    int exit = Indexed_mesh::next(start);
    const std::size_t step_limit = 4 * m_.number_of_faces + 16;
    for(std::size_t step = 0; step < step_limit; ++step)
    {
      if(!visit(f, origin))
        return no_index;
      const Complex u = uv_[exit], w = uv_[Indexed_mesh::next(exit)];
      const double denominator = cross2(d, w - u);
      if(denominator == 0.)
        return no_index;
      const double t = cross2(u - origin, w - u) / denominator;
      if(t >= length)
        return f;
      if(crossings)
        crossings->push_back(Crossing{exit, std::min(1., std::max(0., cross2(u - origin, d) / denominator))});
      const int twin = m_.twin[exit];
      if(twin == no_index || blocked[std::size_t(m_.halfedge_edge[exit])])
        return no_index;
      origin += transition(exit);
      f = Indexed_mesh::face_of(twin);
      // Entered through twin (source on the left of the line, target on the
      // right): leave by the edge whose ends lie on both sides.
      const Complex opposite = uv_[Indexed_mesh::prev(twin)];
      exit = cross2(d, opposite - origin) > 0. ? Indexed_mesh::next(twin) : Indexed_mesh::prev(twin);
    }
    return no_index;
  }

  // A corner at v (a halfedge leaving v).
  int corner_of(int v) const { return star_[std::size_t(star_begin_[v])]; }

private:
  const Indexed_mesh& m_;
  const std::vector<Complex>& uv_;
  std::vector<int> star_begin_;
  std::vector<int> star_;
};

struct Separator_data
{
  int first_zero = no_index, second_zero = no_index;
  std::vector<int> vertices;       // a closed path: first zero, ..., second zero, ..., back
  Complex segment;                 // the image of each half, from the first zero to the second
  double deviation = 0.;           // largest distance of a path vertex to the segment / |segment|
};

struct Atlas_data
{
  std::string failure;             // empty on success
  std::vector<int> face_chart;     // F
  std::vector<Complex> corner_uv;  // 3F, corner h = source of halfedge h
  std::vector<Atlas_chart> charts;
  std::vector<Separator_data> separators;
  double transition_residual = 0.; // across separator edges: how far from a translation
};

// The atlas builder; one object per computation.
class Atlas_builder
{
public:
  Atlas_builder(const Topology_data& topology, const Eigen::VectorXcd& form, const Atlas_options& options)
    : topo_(topology), m_(topology.mesh), form_(form), options_(options),
      uv_(integrate_over_fundamental_domain(m_, topology.cut, form)), traced_uv_(uv_), tracer_(m_, traced_uv_)
  {}

  Atlas_data run()
  {
    Atlas_data atlas;
    const int g = topo_.genus;
    if(topo_.boundary_loops != 0 || g < 1)
    {
      atlas.failure = "the conformal atlas needs a closed mesh of genus >= 1";
      return atlas;
    }
    flat_area_ = 0.;
    for(std::size_t f = 0; f < m_.number_of_faces; ++f)
      flat_area_ += std::abs(triangle_area(int(f)));
    region_.assign(m_.number_of_faces, 0);
    separator_of_edge_.assign(m_.number_of_edges, no_index);
    blocked_.assign(m_.number_of_edges, 0);
    on_separator_.assign(m_.number_of_vertices, 0);

    if(g > 1 && !(find_zeros(atlas.failure) && place_zeros(atlas.failure)))
      return atlas;
    // Wider searches (twice the rays and the reach, twice again) only when
    // the first finds no separators.
    bool found = false;
    for(int attempt = 0; attempt < 3 && !found; ++attempt)
    {
      atlas.failure.clear();
      std::size_t budget = options_.candidates_per_separator * std::size_t(g);
      found = add_separators(g - 1, budget, atlas.failure);
      options_.rays_per_zero *= 2;
      options_.search_length *= 2.;
    }
    if(!found)
      return atlas;
    atlas.separators = separators_;
    build_charts(atlas);
    return atlas;
  }

private:
  struct Candidate
  {
    int from, to;
    Complex segment;
  };

  double triangle_area(int f) const
  {
    return 0.5 * cross2(uv_[3 * f + 1] - uv_[3 * f], uv_[3 * f + 2] - uv_[3 * f]);
  }

  // The zeros of the form, from the discrete index. A vertex of index +1
  // next to one of index -1 (within a few rings) is an artefact of a coarse
  // mesh near a zero, a dipole that the map does not see: both are dropped.
  bool find_zeros(std::string& failure)
  {
    std::vector<int> index = vertex_indices(m_, form_);
    for(std::size_t v = 0; v < index.size(); ++v)
    {
      while(index[v] > 0)
      {
        const int partner = nearby_vertex(int(v), 3, [&](int w) { return index[std::size_t(w)] < 0; });
        if(partner == no_index)
        {
          failure = "the form has a vertex of positive index (" + std::to_string(v) +
                    ") with no zero nearby: the mesh is too coarse for handle separation";
          return false;
        }
        --index[v];
        ++index[std::size_t(partner)];
      }
    }
    int total = 0;
    for(std::size_t v = 0; v < index.size(); ++v)
    {
      if(index[v] < -1)
      {
        failure = "the form has a zero of multiplicity " + std::to_string(-index[v]) + " at vertex " +
                  std::to_string(v) + "; handle separation needs simple zeros: choose another form";
        return false;
      }
      if(index[v] < 0)
      {
        zeros_.push_back(int(v));
        total -= index[v];
      }
    }
    if(total != 2 * topo_.genus - 2)
    {
      failure = "the zeros do not add up to 2g - 2";
      return false;
    }
    used_.assign(zeros_.size(), 0);
    return true;
  }

  // The first vertex, breadth first from v within `rings` rings (v excluded),
  // that satisfies `accept`, or no_index.
  template <class Predicate>
  int nearby_vertex(int v, int rings, Predicate accept) const
  {
    std::vector<int> layer(1, v), seen(1, v);
    std::vector<int> corners;
    std::vector<Complex> shifts;
    for(int ring = 0; ring < rings; ++ring)
    {
      std::vector<int> next_layer;
      for(int u : layer)
        if(star_of(u, corners, shifts))
          for(int c : corners)
          {
            const int w = m_.target(c);
            if(std::find(seen.begin(), seen.end(), w) != seen.end())
              continue;
            if(accept(w))
              return w;
            seen.push_back(w);
            next_layer.push_back(w);
          }
      layer.swap(next_layer);
    }
    return no_index;
  }

  // Straight segments from zero `from` that reach other unused zeros of its
  // region, found by shooting rays in every direction and noting the zeros
  // seen along the way, each with the segment that reaches it in that corridor.
  void propose(int from, std::vector<Candidate>& out) const
  {
    std::vector<char> target(m_.number_of_vertices, 0);
    for(std::size_t i = 0; i < zeros_.size(); ++i)
      if(!used_[i] && zeros_[i] != from)
        target[std::size_t(zeros_[i])] = 1;
    const double pi = 3.14159265358979323846;
    const double reach = options_.search_length * std::sqrt(flat_area_);
    const int rays = options_.rays_per_zero;
    for(int k = 0; k < rays; ++k)
    {
      // An irrational offset keeps the rays off the edges through `from`.
      const double angle = 2. * pi * (k + 0.3819660112501051) / rays;
      const Complex d(std::cos(angle), std::sin(angle));
      for(int start : tracer_.lifts(from, d))
      {
        tracer_.trace(start, d, reach, blocked_, [&](int f, Complex origin) {
          for(int h = 3 * f; h < 3 * f + 3; ++h)
          {
            const int v = m_.source(h);
            if(target[std::size_t(v)])
            {
              const Complex segment = traced_uv_[h] - origin;
              if(std::abs(segment) <= reach)
                out.push_back(Candidate{from, v, segment});
            }
          }
          return true;
        }, nullptr);
      }
    }
  }

  int first_corner(int v) const { return tracer_.corner_of(v); }

  // The corners around v counterclockwise (halfedges leaving v), each with
  // the translation from the first corner's frame to its own.
  bool star_of(int v, std::vector<int>& corners, std::vector<Complex>& shifts) const
  {
    corners.clear();
    shifts.clear();
    const int start = first_corner(v);
    int h = start;
    Complex shift(0., 0.);
    do
    {
      corners.push_back(h);
      shifts.push_back(shift);
      const int back = Indexed_mesh::prev(h);
      if(m_.twin[back] == no_index || corners.size() > m_.face_vertex.size())
        return false;
      shift += tracer_.transition(back);
      h = m_.twin[back];
    } while(h != start);
    return true;
  }

  // A piecewise linear map branches only at vertices, so the discrete map of
  // a form whose zero lies inside a face folds there instead (some faces
  // flip). For tracing, the zero is moved to a vertex u nearby and u to a
  // point around which the image of its link winds twice, so that its faces
  // cover a neighbourhood twice, as at a simple zero. True if such a point
  // exists; then the corners of u are moved (in `traced_uv_` only).
  bool place_branch_point(int u)
  {
    std::vector<int> corners;
    std::vector<Complex> shifts;
    if(!star_of(u, corners, shifts))
      return false;
    const std::size_t n = corners.size();
    std::vector<Complex> link(n);
    Complex mean(0., 0.);
    for(std::size_t k = 0; k < n; ++k)
    {
      link[k] = traced_uv_[std::size_t(Indexed_mesh::next(corners[k]))] - shifts[k];
      mean += link[k] / double(n);
    }
    const Complex position = traced_uv_[std::size_t(corners[0])];
    std::vector<Complex> trials{position, mean};
    for(std::size_t k = 0; k < n; ++k)
    {
      trials.push_back(0.5 * (position + link[k]));
      trials.push_back((position + link[k] + link[(k + 1) % n]) / 3.);
    }
    // Then a grid over the link's bounding box.
    double x0 = link[0].real(), x1 = x0, y0 = link[0].imag(), y1 = y0;
    for(const Complex& p : link)
    {
      x0 = std::min(x0, p.real()); x1 = std::max(x1, p.real());
      y0 = std::min(y0, p.imag()); y1 = std::max(y1, p.imag());
    }
    const int grid = 24;
    for(int i = 1; i < grid; ++i)
      for(int j = 1; j < grid; ++j)
        trials.push_back(Complex(x0 + (x1 - x0) * i / grid, y0 + (y1 - y0) * j / grid));
    const double pi = 3.14159265358979323846;
    for(const Complex& z : trials)
    {
      double turn = 0.;
      bool positive = true;
      for(std::size_t k = 0; k < n; ++k)
      {
        const Complex a = link[k] - z, b = link[(k + 1) % n] - z;
        positive = positive && cross2(a, b) > 0.;
        turn += std::arg(b / a);
      }
      if(positive && std::lround(turn / (2. * pi)) == 2)
      {
        for(int c : corners)
          traced_uv_[std::size_t(c)] += z - position;
        return true;
      }
    }
    return false;
  }

  // Moves each zero to the nearest vertex (itself, or breadth first within
  // four rings) where `place_branch_point` succeeds.
  bool place_zeros(std::string& failure)
  {
    std::vector<char> taken(m_.number_of_vertices, 0);
    for(int z : zeros_)
      taken[std::size_t(z)] = 1;
    for(int& zero : zeros_)
    {
      const int u = place_branch_point(zero) ? zero : nearby_vertex(zero, 4, [&](int w) {
        return !taken[std::size_t(w)] && place_branch_point(w);
      });
      if(u == no_index)
      {
        failure = "the map folds near the zero at vertex " + std::to_string(zero) +
                  " and no vertex nearby can carry the branch point: refine the mesh there";
        return false;
      }
      taken[std::size_t(zero)] = 0;
      taken[std::size_t(u)] = 1;
      zero = u;
    }
    return true;
  }

  // The lifts of the segment from `from` that end exactly at `to`, as vertex
  // paths along the edges next to the segment.
  std::vector<std::vector<int> > halves(const Candidate& c, double& deviation) const
  {
    const double length = std::abs(c.segment);
    const Complex d = c.segment / length;
    const double tolerance = 1e-7 * length;
    std::vector<std::vector<int> > paths;
    deviation = 0.;
    for(int start : tracer_.lifts(c.from, d))
    {
      std::vector<Flat_tracer::Crossing> crossings;
      Complex end_origin;
      const int end = tracer_.trace(start, d, length, blocked_, [&](int, Complex origin) {
        end_origin = origin;
        return true;
      }, &crossings);
      if(end == no_index)
        continue;
      bool reached = false;
      for(int h = 3 * end; h < 3 * end + 3; ++h)
        reached = reached || (m_.source(h) == c.to && std::abs(end_origin + c.segment - traced_uv_[h]) <= tolerance);
      if(!reached)
        continue;
      // Snap: at each crossed edge keep the end nearer to the crossing point.
      std::vector<int> path(1, c.from);
      for(const Flat_tracer::Crossing& x : crossings)
      {
        const int v = x.parameter < 0.5 ? m_.source(x.halfedge) : m_.target(x.halfedge);
        const double offset = (x.parameter < 0.5 ? x.parameter : 1. - x.parameter) *
                              std::abs(traced_uv_[Indexed_mesh::next(x.halfedge)] - traced_uv_[x.halfedge]);
        deviation = std::max(deviation, offset / length);
        append_simple(path, v);
      }
      append_simple(path, c.to);
      paths.push_back(path);
    }
    return paths;
  }

  // Appends v to a vertex path, cutting off the loop if v was visited before.
  static void append_simple(std::vector<int>& path, int v)
  {
    const auto seen = std::find(path.begin(), path.end(), v);
    if(seen != path.end())
      path.erase(seen + 1, path.end());
    else
      path.push_back(v);
  }

  // Genus of the faces of region r cut along every separator edge, and the
  // number of its boundary loops (the separators it touches).
  void region_topology(int r, int& genus, int& loops) const
  {
    std::vector<char> vertex_seen(m_.number_of_vertices, 0), edge_seen(m_.number_of_edges, 0);
    std::vector<char> separator_seen(separators_.size() + 1, 0);
    long long v = 0, e = 0, f = 0;
    loops = 0;
    for(std::size_t face = 0; face < m_.number_of_faces; ++face)
    {
      if(region_[face] != r)
        continue;
      ++f;
      for(std::size_t h = 3 * face; h < 3 * face + 3; ++h)
      {
        const int vertex = m_.source(int(h)), edge = m_.halfedge_edge[h];
        if(!vertex_seen[std::size_t(vertex)]) { vertex_seen[std::size_t(vertex)] = 1; ++v; }
        if(!edge_seen[std::size_t(edge)]) { edge_seen[std::size_t(edge)] = 1; ++e; }
        const int s = separator_of_edge_[std::size_t(edge)];
        if(s != no_index && !separator_seen[std::size_t(s)]) { separator_seen[std::size_t(s)] = 1; ++loops; }
      }
    }
    genus = int((2 - (v - e + f) - loops) / 2);
  }

  // Unused zeros other than the candidate's ends whose faces lie in region r.
  int interior_zeros(int r, const Candidate& c) const
  {
    int count = 0;
    for(std::size_t i = 0; i < zeros_.size(); ++i)
      if(!used_[i] && zeros_[i] != c.from && zeros_[i] != c.to &&
         region_[std::size_t(Indexed_mesh::face_of(first_corner(zeros_[i])))] == r)
        ++count;
    return count;
  }

  // Flood fill of region r across non-separator edges from `seed`, relabelling to `label`.
  void relabel(int seed, int r, int label)
  {
    std::vector<int> stack(1, seed);
    region_[std::size_t(seed)] = label;
    while(!stack.empty())
    {
      const int f = stack.back();
      stack.pop_back();
      for(int h = 3 * f; h < 3 * f + 3; ++h)
      {
        const int t = m_.twin[h];
        if(t == no_index || blocked_[std::size_t(m_.halfedge_edge[h])])
          continue;
        const int g = Indexed_mesh::face_of(t);
        if(region_[std::size_t(g)] == r)
        {
          region_[std::size_t(g)] = label;
          stack.push_back(g);
        }
      }
    }
  }

  // Tries a candidate: both halves must reach the other zero, form a simple
  // loop away from the earlier separators, and cut its region into two
  // parts that each hold at least one handle.
  bool try_candidate(const Candidate& c)
  {
    double deviation = 0.;
    const std::vector<std::vector<int> > paths = halves(c, deviation);
    if(paths.size() != 2)
      return false;
    std::vector<int> loop = paths[0];
    for(std::size_t i = paths[1].size() - 1; i-- > 1;)
      loop.push_back(paths[1][i]);
    std::vector<int> sorted = loop;
    std::sort(sorted.begin(), sorted.end());
    if(std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      return false; // not simple
    std::vector<int> loop_edges;
    for(std::size_t i = 0; i < loop.size(); ++i)
    {
      const int a = loop[i], b = loop[(i + 1) % loop.size()];
      if(on_separator_[std::size_t(a)])
        return false; // touches an earlier separator
      const int e = tracer_.edge_between(a, b);
      if(e == no_index)
        return false;
      loop_edges.push_back(e);
    }
    const int r = region_[std::size_t(Indexed_mesh::face_of(first_corner(c.from)))];
    const int id = int(separators_.size());
    for(int e : loop_edges) { blocked_[std::size_t(e)] = 1; separator_of_edge_[std::size_t(e)] = id; }

    // The two sides: relabel from a face on one side of the first edge.
    const int label = id + 1; // regions are numbered 0..separators
    const int h = m_.edge_halfedge[std::size_t(loop_edges[0])];
    const int side_a = Indexed_mesh::face_of(h), side_b = Indexed_mesh::face_of(m_.twin[h]);
    bool accepted = region_[std::size_t(side_a)] == r && region_[std::size_t(side_b)] == r;
    if(accepted)
    {
      relabel(side_a, r, label);
      accepted = region_[std::size_t(side_b)] == r; // the loop separates
      int genus_a = 0, genus_b = 0, loops_a = 0, loops_b = 0;
      if(accepted)
      {
        region_topology(label, genus_a, loops_a);
        region_topology(r, genus_b, loops_b);
        // Gauss-Bonnet for the flat metric: a part of genus h bounded by
        // separators holds 2h - 2 zeros inside.
        accepted = genus_a >= 1 && genus_b >= 1 && interior_zeros(label, c) == 2 * genus_a - 2 &&
                   interior_zeros(r, c) == 2 * genus_b - 2;
      }
      if(!accepted)
        relabel(side_a, label, r);
    }
    if(!accepted)
    {
      for(int e : loop_edges) { blocked_[std::size_t(e)] = 0; separator_of_edge_[std::size_t(e)] = no_index; }
      return false;
    }
    for(int v : loop)
      on_separator_[std::size_t(v)] = 1;
    Separator_data s;
    s.first_zero = c.from;
    s.second_zero = c.to;
    s.vertices = loop;
    s.segment = c.segment;
    s.deviation = deviation;
    separators_.push_back(s);
    for(std::size_t i = 0; i < zeros_.size(); ++i)
      if(zeros_[i] == c.from || zeros_[i] == c.to)
        used_[i] = 1;
    return true;
  }

  // Undoes the last `try_candidate()` that succeeded: its region takes back
  // the part it gave away, and the loop's edges, vertices and zeros are free again.
  void remove_last_separator()
  {
    const Separator_data& s = separators_.back();
    const int id = int(separators_.size()) - 1, part = id + 1; // the label of the part it cut off
    int region = no_index;                                     // the region it was cut from
    for(std::size_t e = 0; e < separator_of_edge_.size(); ++e)
      if(separator_of_edge_[e] == id)
      {
        const int h = m_.edge_halfedge[e];
        for(int f : {Indexed_mesh::face_of(h), Indexed_mesh::face_of(m_.twin[h])})
          if(region_[std::size_t(f)] != part)
            region = region_[std::size_t(f)];
        separator_of_edge_[e] = no_index;
        blocked_[e] = 0;
      }
    for(int& r : region_)
      if(r == part)
        r = region;
    for(int v : s.vertices)
      on_separator_[std::size_t(v)] = 0;
    for(std::size_t i = 0; i < zeros_.size(); ++i)
      if(zeros_[i] == s.first_zero || zeros_[i] == s.second_zero)
        used_[i] = 0;
    separators_.pop_back();
  }

  // Depth-first search for `remaining` more separators: the candidates of
  // each step shortest first, backtracking when a choice leaves no separator
  // for a later step; at most `budget` candidates are tried in all.
  bool add_separators(int remaining, std::size_t& budget, std::string& failure)
  {
    if(remaining == 0)
      return true;
    std::vector<Candidate> candidates;
    for(std::size_t i = 0; i < zeros_.size(); ++i)
      if(!used_[i])
        propose(zeros_[i], candidates);
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
      return std::abs(a.segment) < std::abs(b.segment);
    });
    std::vector<Candidate> tried;
    for(const Candidate& c : candidates)
    {
      if(tried.size() == options_.candidates_per_separator || budget == 0)
        break;
      const double tolerance = 1e-9 * std::abs(c.segment);
      bool repeated = false;
      for(const Candidate& t : tried)
        repeated = repeated || (t.from == c.from && t.to == c.to && std::abs(t.segment - c.segment) <= tolerance) ||
                   (t.from == c.to && t.to == c.from && std::abs(t.segment + c.segment) <= tolerance);
      if(repeated)
        continue;
      tried.push_back(c);
      --budget;
      if(try_candidate(c))
      {
        if(add_separators(remaining - 1, budget, failure))
          return true;
        remove_last_separator();
      }
    }
    if(failure.empty())
      failure = "no handle separator found among " + std::to_string(tried.size()) +
                " straight segments between zeros (separator " + std::to_string(separators_.size() + 1) +
                " of " + std::to_string(topo_.genus - 1) + ")";
    return false;
  }

  // Develops each region from one of its faces, reads its period lattice off
  // the loops of the development (intersection numbers with the generators
  // kept exactly), and places every face in the chart's parallelogram.
  void build_charts(Atlas_data& atlas)
  {
    const std::size_t nf = m_.number_of_faces, n = topo_.generators.size();
    // Intersection numbers of a crossing of each edge with each generator.
    std::vector<signed char> crossing(m_.number_of_edges * n, 0);
    for(std::size_t j = 0; j < n; ++j)
      for(int de : topo_.generators[j])
        crossing[std::size_t(edge_of(de)) * n + j] = static_cast<signed char>(direction_sign(de));

    const int charts = int(separators_.size()) + 1;
    atlas.face_chart = region_;
    atlas.corner_uv.assign(3 * nf, Complex(0., 0.));
    atlas.charts.assign(std::size_t(charts), Atlas_chart());
    std::vector<Complex> offset(nf, Complex(0., 0.));
    std::vector<long long> numbers(nf * n, 0);
    std::vector<char> placed(nf, 0);
    for(int r = 0; r < charts; ++r)
    {
      Atlas_chart& chart = atlas.charts[std::size_t(r)];
      Integer_span_with_periods lattice(n);
      int root = no_index;
      for(std::size_t f = 0; f < nf && root == no_index; ++f)
        if(region_[f] == r)
          root = int(f);
      std::vector<int> queue(1, root);
      placed[std::size_t(root)] = 1;
      bool lattice_ok = true;
      for(std::size_t head = 0; head < queue.size(); ++head)
      {
        const int f = queue[head];
        for(int h = 3 * f; h < 3 * f + 3; ++h)
        {
          const int t = m_.twin[h], e = m_.halfedge_edge[h];
          const int g = Indexed_mesh::face_of(t);
          if(blocked_[std::size_t(e)] || region_[std::size_t(g)] != r)
            continue;
          const Complex moved = offset[std::size_t(f)] + (uv_[Indexed_mesh::next(h)] - uv_[t] + uv_[h] - uv_[Indexed_mesh::next(t)]) * 0.5;
          const long long s = m_.halfedge_sign[h];
          if(!placed[std::size_t(g)])
          {
            placed[std::size_t(g)] = 1;
            offset[std::size_t(g)] = moved;
            for(std::size_t j = 0; j < n; ++j)
              numbers[std::size_t(g) * n + j] = numbers[std::size_t(f) * n + j] + s * crossing[std::size_t(e) * n + j];
            queue.push_back(g);
          }
          else if(h < t)
          {
            std::vector<long long> loop(n);
            bool trivial = true;
            for(std::size_t j = 0; j < n; ++j)
            {
              loop[j] = numbers[std::size_t(f) * n + j] + s * crossing[std::size_t(e) * n + j] - numbers[std::size_t(g) * n + j];
              trivial = trivial && loop[j] == 0;
            }
            const Complex period = moved - offset[std::size_t(g)];
            if(trivial)
              chart.closure_residual = std::max(chart.closure_residual, std::abs(period));
            else
              lattice_ok = lattice.insert(loop, period) && lattice_ok;
          }
        }
      }
      chart.faces = queue.size();
      int genus = 0;
      region_topology(r, genus, chart.boundary_loops);
      if(!lattice_ok || lattice.rank() != 2 || genus != 1)
      {
        atlas.failure = "chart " + std::to_string(r) + " is not a handle (genus " + std::to_string(genus) +
                        ", period lattice of rank " + std::to_string(lattice.rank()) + ")";
        return;
      }
      const Integer_matrix_type& K = topo_.intersection_form;
      for(std::size_t i = 0; i < n; ++i)
        for(std::size_t j = 0; j < n; ++j)
          chart.intersection_number += lattice.row(0)[i] * K(Eigen::Index(i), Eigen::Index(j)) * lattice.row(1)[j];
      chart.domain = reduced_domain(lattice.period(0), lattice.period(1));
      place_chart(r, offset, chart, atlas);
    }
    measure_transitions(atlas);
  }

  // Gauss-reduced, counterclockwise basis of the lattice spanned by a and b.
  static Chart_domain reduced_domain(Complex a, Complex b)
  {
    if(std::abs(a) < std::abs(b)) std::swap(a, b);
    for(int i = 0; i < 64 && std::abs(b) < std::abs(a); ++i)
    {
      const double q = std::round(std::real(a * std::conj(b)) / std::norm(b));
      a -= q * b;
      std::swap(a, b);
    }
    std::swap(a, b);
    Chart_domain domain;
    domain.first_side = a;
    domain.second_side = cross2(a, b) > 0. ? b : -b;
    domain.periodic = true;
    return domain;
  }

  void place_chart(int r, const std::vector<Complex>& offset, Atlas_chart& chart, Atlas_data& atlas) const
  {
    // Centre the chart on the middle of its first slit, so the slit lies inside.
    Chart_domain& domain = chart.domain;
    domain.origin = Complex(0., 0.);
    std::vector<int> corners;
    std::vector<Complex> shifts;
    bool centred = false;
    for(const Separator_data& s : atlas.separators)
      if(!centred && star_of(s.first_zero, corners, shifts))
        for(int h : corners)
          if(!centred && region_[std::size_t(Indexed_mesh::face_of(h))] == r)
          {
            const Complex zero = uv_[std::size_t(h)] + offset[std::size_t(Indexed_mesh::face_of(h))];
            domain.origin = zero + 0.5 * s.segment - 0.5 * (domain.first_side + domain.second_side);
            centred = true;
          }
    for(std::size_t f = 0; f < m_.number_of_faces; ++f)
    {
      if(region_[f] != r)
        continue;
      const Complex centroid = (uv_[3 * f] + uv_[3 * f + 1] + uv_[3 * f + 2]) / 3. + offset[f];
      double s = 0., t = 0.;
      domain.coordinates(centroid, s, t);
      const Complex shift = offset[f] - std::floor(s) * domain.first_side - std::floor(t) * domain.second_side;
      for(std::size_t h = 3 * f; h < 3 * f + 3; ++h)
        atlas.corner_uv[h] = uv_[h] + shift;
      const double area = triangle_area(int(f));
      chart.flat_area += area;
      if(area <= 0.)
        ++chart.flipped_faces;
    }
    chart.covering = chart.flat_area / domain.signed_area();
  }

  // Across each separator edge, the two charts' coordinates of the edge's
  // ends must differ by the same translation.
  void measure_transitions(Atlas_data& atlas) const
  {
    for(std::size_t h = 0; h < m_.face_vertex.size(); ++h)
    {
      const int t = m_.twin[h];
      if(t == no_index || !blocked_[std::size_t(m_.halfedge_edge[h])] || int(h) > t)
        continue;
      const Complex at_source = atlas.corner_uv[std::size_t(Indexed_mesh::next(t))] - atlas.corner_uv[h];
      const Complex at_target = atlas.corner_uv[std::size_t(t)] - atlas.corner_uv[std::size_t(Indexed_mesh::next(int(h)))];
      atlas.transition_residual = std::max(atlas.transition_residual, std::abs(at_source - at_target));
    }
  }

  const Topology_data& topo_;
  const Indexed_mesh& m_;
  const Eigen::VectorXcd& form_;
  Atlas_options options_;
  std::vector<Complex> uv_;           // the map of the fundamental domain
  std::vector<Complex> traced_uv_;    // the same, with each zero moved to where its star winds twice
  Flat_tracer tracer_;
  double flat_area_ = 0.;
  std::vector<int> zeros_;
  std::vector<char> used_;
  std::vector<int> region_;
  std::vector<int> separator_of_edge_;
  std::vector<char> blocked_;
  std::vector<char> on_separator_;
  std::vector<Separator_data> separators_;
};

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_CONFORMAL_ATLAS_H
