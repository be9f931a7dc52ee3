// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The definitions of the functions declared in conformal_atlas.h (see
// internal/library_mode.h for the two ways they are compiled).

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_CONFORMAL_ATLAS_IMPL_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_CONFORMAL_ATLAS_IMPL_H

#include <CGAL/Global_conformal_parameterization/internal/conformal_atlas.h>

#include <CGAL/Global_conformal_parameterization/Chart_domain.h>
#include <CGAL/Global_conformal_parameterization/Conformal_atlas.h>
#include <CGAL/Global_conformal_parameterization/internal/Topology_data.h>
#include <CGAL/Global_conformal_parameterization/internal/flat_triangulation.h>
#include <CGAL/Global_conformal_parameterization/internal/refined_map.h>
#include <CGAL/Global_conformal_parameterization/internal/second_thread.h>
#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <future>
#include <iterator>
#include <memory>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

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

// Integrals of the integer cocycles of the input mesh along paths of a
// refined map, from barycentric coordinates in the input faces (each
// cocycle is exact on a face: the integral is a difference of its linear
// potential).
class Cocycle_integrals
{
public:
  explicit Cocycle_integrals(const Topology_data& topology) : topology_(topology) {}

  std::size_t size() const { return topology_.cocycles.size(); }

  // Adds the integrals over the straight path from x to y inside input face f.
  void add(int f, const std::array<double, 3>& x, const std::array<double, 3>& y, std::vector<double>& out) const
  {
    const Indexed_mesh& m = topology_.mesh;
    const int h0 = 3 * f, h1 = 3 * f + 1;
    for(std::size_t k = 0; k < size(); ++k)
    {
      const std::vector<signed char>& z = topology_.cocycles[k];
      const double u1 = double(m.halfedge_sign[std::size_t(h0)]) * double(z[std::size_t(m.halfedge_edge[std::size_t(h0)])]);
      const double u2 = u1 + double(m.halfedge_sign[std::size_t(h1)]) * double(z[std::size_t(m.halfedge_edge[std::size_t(h1)])]);
      out[k] += (y[1] - x[1]) * u1 + (y[2] - x[2]) * u2;
    }
  }

  // Rounds integrals that must be integers; false if one is not within a quarter of one.
  static bool round(const std::vector<double>& x, std::vector<long long>& n)
  {
    n.resize(x.size());
    for(std::size_t k = 0; k < x.size(); ++k)
    {
      n[k] = std::llround(x[k]);
      if(!(std::abs(x[k] - double(n[k])) < 0.25))
        return false;
    }
    return true;
  }

  // Whether two paths with the same ends, given by their integrals (add()),
  // are homologous: the integrals over the loop they make round to zero.
  static bool homologous(const std::vector<double>& first, const std::vector<double>& second)
  {
    std::vector<double> loop(first.size());
    for(std::size_t k = 0; k < loop.size(); ++k)
      loop[k] = first[k] - second[k];
    std::vector<long long> n;
    return round(loop, n) && std::all_of(n.begin(), n.end(), [](long long x) { return x == 0; });
  }

private:
  const Topology_data& topology_;
};

inline std::array<double, 3> lerp(const std::array<double, 3>& a, const std::array<double, 3>& b, double s)
{
  return {{(1. - s) * a[0] + s * b[0], (1. - s) * a[1] + s * b[1], (1. - s) * a[2] + s * b[2]}};
}

// The atlas builder; one object per form. The map is cut along the separators.
class Atlas_builder
{
  friend struct Bent_pairs;

public:
  Atlas_builder(const Topology_data& topology, Refined_map& map, const Atlas_options& options, Search_steps steps,
                std::shared_ptr<Bent_pairs>& bent_pairs, const std::function<bool()>& needless)
    : topo_(topology), map_(map), options_(options), steps_(steps), integrals_(topology), kept_bent_(bent_pairs),
      needless_(needless)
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
    for(std::size_t f = 0; f < map_.number_of_faces(); ++f)
      flat_area_ += 0.5 * map_.doubled_area(int(f));
    if(g > 1 && !(find_zeros(atlas) && find_separators(atlas) && cut_separators(atlas)))
      return atlas;
    build_charts(atlas);
    return atlas;
  }

private:
  // The vertices where the map turns twice or more (every corner is positive).
  bool find_zeros(Atlas_data& atlas)
  {
    std::vector<double> angle(map_.number_of_vertices(), 0.);
    for(std::size_t h = 0; h < 3 * map_.number_of_faces(); ++h)
      angle[std::size_t(map_.source(int(h)))] += corner_angle(int(h));
    const double two_pi = 2. * 3.14159265358979323846;
    for(std::size_t v = 0; v < angle.size(); ++v)
    {
      const long turns = std::lround(angle[v] / two_pi);
      if(turns == 1 || map_.vertex_out(int(v)) == no_index)
        continue;
      if(turns != 2)
      {
        atlas.failure = "the form has a zero of multiplicity " + std::to_string(turns - 1) + " (near input face " +
                        std::to_string(map_.location(int(v)).face) + "); handle separators need simple zeros";
        return false;
      }
      zeros_.push_back(int(v));
    }
    atlas.report.zeros = zeros_.size();
    if(zeros_.size() != std::size_t(2 * topo_.genus - 2))
    {
      atlas.failure = "the zeros do not add up to 2g - 2";
      return false;
    }
    return true;
  }

  double corner_angle(int h) const
  {
    return std::arg((map_.uv(Indexed_mesh::prev(h)) - map_.uv(h)) / (map_.uv(Indexed_mesh::next(h)) - map_.uv(h)));
  }

  // ---------------------------------------------------------------------
  // Straight lines.

  // A point of the map inside face `face`: its position in the face's
  // frame and its barycentric coordinates in the face's parent.
  struct Map_point
  {
    int face = no_index;
    Complex uv;
    std::array<double, 3> barycentric{{0., 0., 0.}};
    double least_weight = 0.; // its smallest barycentric coordinate in `face`
  };

  Map_point map_point(int f, Complex x) const
  {
    Map_point m;
    m.face = f;
    m.uv = x;
    const Complex u0 = map_.uv(3 * f), u1 = map_.uv(3 * f + 1), u2 = map_.uv(3 * f + 2);
    const double area = cross2(u1 - u0, u2 - u0);
    const double w[3] = {cross2(u1 - x, u2 - x) / area, cross2(u2 - x, u0 - x) / area, cross2(u0 - x, u1 - x) / area};
    m.least_weight = std::min({w[0], w[1], w[2]});
    for(int k = 0; k < 3; ++k)
    {
      const std::array<double, 3> c = map_.barycentric(3 * f + k);
      for(int i = 0; i < 3; ++i)
        m.barycentric[std::size_t(i)] += w[k] * c[std::size_t(i)];
    }
    return m;
  }

  // A straight piece of a path inside one face: its ends in the face's
  // frame (x, y) and in barycentric coordinates of the face's parent.
  struct Face_piece
  {
    int face;
    Complex x, y;
    std::array<double, 3> bx, by;
  };

  struct Step
  {
    int halfedge;      // crossed, of the face being left (source right of the line, target left)
    Complex p, q;      // its ends, developed
  };

  enum Walk_end { LENGTH_REACHED, TARGET_REACHED, VERTEX_HIT, STOPPED };

  // Walks the straight line from the vertex of corner `start` (at
  // a = uv(start)) towards b (in the frame of face(start)), for at most
  // `length`, noting the edges it crosses in `steps`. Stops at `target`
  // when it is the vertex across the edge just crossed and developed within
  // `near` of b (then *end is its developed position: a long line passes
  // near the same zero more than once), or at any vertex exactly on the line.
  Walk_end walk(int start, Complex b, double length, int target, double near, std::vector<Step>& steps,
                Complex* end, Map_point* stop = nullptr) const
  {
    const Complex a = map_.uv(start);
    const int x = map_.target(start), y = map_.source(Indexed_mesh::prev(start));
    const Complex px = map_.uv(Indexed_mesh::next(start)), py = map_.uv(Indexed_mesh::prev(start));
    const int ox = orientation_sign(a, b, px), oy = orientation_sign(a, b, py);
    // The target at the other end of an edge of the corner: the segment is
    // that edge (a bend made a vertex in the face of the one before is).
    for(const std::pair<int, Complex>& end_of_edge : {std::make_pair(x, px), std::make_pair(y, py)})
      if(end_of_edge.first == target && std::abs(end_of_edge.second - b) <= near)
      {
        *end = end_of_edge.second;
        return TARGET_REACHED;
      }
    if(ox == 0 || oy == 0)
    {
      const int v = ox == 0 ? x : y;
      if(v == target && std::abs((ox == 0 ? px : py) - b) <= near)
      {
        *end = ox == 0 ? px : py;
        return TARGET_REACHED;
      }
      return VERTEX_HIT;
    }
    if(!(ox < 0 && oy > 0))
      return STOPPED;
    return walk_across(a, b, length, target, near, Indexed_mesh::next(start), steps, end, stop);
  }

  // The same line from point `from` inside its face, towards b (both in the
  // frame of that face); when the length is reached, *stop is the point
  // there (if not null).
  Walk_end walk(const Map_point& from, Complex b, double length, int target, double near, std::vector<Step>& steps,
                Complex* end, Map_point* stop) const
  {
    const Complex a = from.uv;
    int exit = no_index;
    for(int h = 3 * from.face; h < 3 * from.face + 3; ++h)
    {
      const Complex p = map_.uv(h);
      const int o = orientation_sign(a, b, p);
      if(map_.source(h) == target && std::abs(p - b) <= near)
      {
        *end = p;
        return TARGET_REACHED;
      }
      if(o == 0)
        return VERTEX_HIT;
      if(o < 0 && orientation_sign(a, b, map_.uv(Indexed_mesh::next(h))) > 0)
        exit = h;
    }
    return exit == no_index ? STOPPED : walk_across(a, b, length, target, near, exit, steps, end, stop);
  }

  // The walk from the face of halfedge `exit`, which the line from a
  // towards b leaves across it.
  Walk_end walk_across(Complex a, Complex b, double length, int target, double near, int exit, std::vector<Step>& steps,
                       Complex* end, Map_point* stop) const
  {
    const Complex d = (b - a) / std::abs(b - a);
    Complex shift(0., 0.);
    for(std::size_t guard = 0; guard < 4 * map_.number_of_faces() + 8; ++guard)
    {
      const Complex p = map_.uv(exit) + shift, q = map_.uv(Indexed_mesh::next(exit)) + shift;
      const double sp = cross2(d, p - a), sq = cross2(d, q - a);
      const Complex crossing = p + (sp / (sp - sq)) * (q - p);
      if(std::real((crossing - a) * std::conj(d)) >= length)
      {
        if(stop != nullptr)
          *stop = map_point(Indexed_mesh::face_of(exit), a + length * d - shift);
        return LENGTH_REACHED;
      }
      steps.push_back(Step{exit, p, q});
      const int t = map_.twin(exit);
      if(t == no_index)
        return STOPPED;
      shift -= map_.transition(exit);
      const int w = map_.source(Indexed_mesh::prev(t));
      const Complex pw = map_.uv(Indexed_mesh::prev(t)) + shift;
      if(w == target && std::abs(pw - b) <= near)
      {
        *end = pw;
        return TARGET_REACHED;
      }
      const int ow = orientation_sign(a, b, pw);
      if(ow == 0)
        return VERTEX_HIT;
      exit = ow > 0 ? Indexed_mesh::next(t) : Indexed_mesh::prev(t);
    }
    return STOPPED;
  }

  // The saddle connection from the vertex of corner `start` to `to`, near
  // the segment s: the corridor the line towards s crosses until `to` is
  // across, then the segment to `to`'s developed position, checked exactly
  // against that corridor. False if there is none.
  bool trace(int start, int to, Complex s, Saddle_connection& sc) const
  {
    std::vector<Step> steps;
    Complex end;
    Complex a = map_.uv(start);
    if(walk(start, a + s, std::abs(s) * (1. + 1e-6) + 1e-300, to, 1e-6 * std::abs(s), steps, &end) != TARGET_REACHED)
      return false;
    // The exact check, on the segment from a to the end.
    Complex b = end;
    if(steps.empty())
    {
      // An edge: from the corner of the face on its left.
      if(map_.target(start) != to)
      {
        const int t = map_.twin(Indexed_mesh::prev(start));
        if(t == no_index || map_.target(t) != to)
          return false;
        start = t;
        a = map_.uv(start);
        b = map_.uv(Indexed_mesh::next(start));
      }
    }
    else if(!(orientation_sign(a, b, map_.uv(Indexed_mesh::next(start))) < 0 &&
              orientation_sign(a, b, map_.uv(Indexed_mesh::prev(start))) > 0))
      return false;
    for(const Step& st : steps)
      if(!(orientation_sign(a, b, st.p) < 0 && orientation_sign(a, b, st.q) > 0))
        return false;
    sc.from = map_.source(start);
    sc.to = to;
    sc.start = start;
    sc.holonomy = b - a;
    sc.crossed.clear();
    sc.parameter.clear();
    for(const Step& st : steps)
    {
      const double sp = cross2(b - a, st.p - a), sq = cross2(b - a, st.q - a);
      sc.crossed.push_back(st.halfedge);
      sc.parameter.push_back(sp / (sp - sq));
    }
    sc.homology.assign(integrals_.size(), 0.);
    for_each_piece(sc, [&](int f, const std::array<double, 3>& x, const std::array<double, 3>& y, Complex, Complex) {
      integrals_.add(map_.parent(f), x, y, sc.homology);
    });
    return true;
  }

  // The end corner of a saddle connection: the halfedge leaving `to` in its last face.
  int end_corner(const Saddle_connection& sc) const
  {
    if(sc.crossed.empty())
      return Indexed_mesh::next(sc.start);
    return Indexed_mesh::prev(map_.twin(sc.crossed.back()));
  }

  // Calls piece(face, x, y, ux, uy) for the part of the segment in each
  // face it crosses: the barycentric coordinates of its ends in the face's
  // parent and their images in the face's frame.
  template <class Piece>
  void for_each_piece(const Saddle_connection& sc, Piece piece) const
  {
    int h_in = sc.start;   // a corner of the current face at the entry point
    double s_in = 0.;      // the entry point: along h_in from its source
    for(std::size_t k = 0; k <= sc.crossed.size(); ++k)
    {
      int h_out;
      double s_out;
      if(k < sc.crossed.size())
      {
        h_out = sc.crossed[k];
        s_out = sc.parameter[k];
      }
      else
      {
        h_out = end_corner(sc);
        s_out = 0.;
      }
      const int f = Indexed_mesh::face_of(h_in);
      piece(f, lerp(map_.barycentric(h_in), map_.barycentric(Indexed_mesh::next(h_in)), s_in),
            lerp(map_.barycentric(h_out), map_.barycentric(Indexed_mesh::next(h_out)), s_out),
            (1. - s_in) * map_.uv(h_in) + s_in * map_.uv(Indexed_mesh::next(h_in)),
            (1. - s_out) * map_.uv(h_out) + s_out * map_.uv(Indexed_mesh::next(h_out)));
      if(k < sc.crossed.size())
      {
        h_in = map_.twin(h_out);
        s_in = 1. - s_out;
      }
    }
  }

  // ---------------------------------------------------------------------
  // The search.

  // A separator candidate: two halves from the first zero to the second
  // with the same image, `legs` from bend to bend (one leg: a pair of
  // saddle connections).
  struct Pair
  {
    std::vector<Complex> legs;
    std::vector<Saddle_connection> traced[2]; // each half leg by leg, once its bends are vertices of the map
    std::vector<Map_point> bends[2];          // where the halves bend, until then
    std::vector<Face_piece> pieces[2];
    double length;
    std::size_t zeros[2]; // indices into zeros_ of the first and second zero
  };

  std::size_t zero_index(int v) const
  {
    return std::size_t(std::find(zeros_.begin(), zeros_.end(), v) - zeros_.begin());
  }

  // Whether corner h holds direction s (up to round-off).
  bool holds(int h, Complex s) const
  {
    const Complex a = map_.uv(h), e1 = map_.uv(Indexed_mesh::next(h)) - a, e2 = map_.uv(Indexed_mesh::prev(h)) - a;
    const double slack = 1e-9 * std::abs(s);
    return !(cross2(e1, s) < -slack * std::abs(e1) || cross2(s, e2) < -slack * std::abs(e2));
  }

  // Calls leave(h) for the corners of v that hold direction s, in order,
  // until one per sheet of v has returned true (on each sheet, the first
  // corner that gets somewhere from there).
  template <class Leave>
  void on_each_sheet(int v, Complex s, Leave leave) const
  {
    std::vector<int> corners;
    std::vector<double> position; // where each corner starts, as an angle around v
    map_.corners_around(v, corners);
    position.assign(corners.size() + 1, 0.);
    for(std::size_t i = 0; i < corners.size(); ++i)
      position[i + 1] = position[i] + corner_angle(corners[i]);
    const double total = position.back();
    std::vector<double> sheet; // the angles of the directions that got somewhere
    for(std::size_t i = 0; i < corners.size(); ++i)
    {
      const int h = corners[i];
      if(!holds(h, s))
        continue;
      const double at = position[i] + std::max(0., std::arg(s / (map_.uv(Indexed_mesh::next(h)) - map_.uv(h))));
      if(std::any_of(sheet.begin(), sheet.end(), [&](double x) {
           const double d = std::fmod(std::abs(x - at), total);
           return std::min(d, total - d) < 1.;
         }))
        continue;
      if(leave(h))
        sheet.push_back(at);
    }
  }

  // The saddle connections from zero v to `to` with holonomy s (up to
  // round-off), traced on the map from every corner of v that holds the
  // direction of s: one per sheet of v.
  void trace_on_each_sheet(int v, int to, Complex s, std::vector<Saddle_connection>& out) const
  {
    out.clear();
    on_each_sheet(v, s, [&](int h) {
      Saddle_connection sc;
      if(!trace(h, to, s, sc))
        return false;
      out.push_back(sc);
      return true;
    });
  }

  std::vector<Face_piece> pieces(const Saddle_connection& sc) const
  {
    std::vector<Face_piece> out;
    for_each_piece(sc, [&](int f, const std::array<double, 3>& x, const std::array<double, 3>& y, Complex ux, Complex uy) {
      out.push_back(Face_piece{f, ux, uy, x, y});
    });
    return out;
  }

  // Walks `legs` from corner `start` (the last to `to`), noting the pieces
  // of the path, its bends and its cocycle integrals; false where it does
  // not get there or bends within 1e-9 of an edge.
  bool walk_legs(int start, const std::vector<Complex>& legs, int to, std::vector<Face_piece>& path,
                 std::vector<Map_point>& bends, std::vector<double>& homology) const
  {
    path.clear();
    bends.clear();
    homology.assign(integrals_.size(), 0.);
    Face_piece in{Indexed_mesh::face_of(start), map_.uv(start), map_.uv(start), map_.barycentric(start),
                  map_.barycentric(start)};
    std::vector<Step> steps;
    for(std::size_t i = 0; i < legs.size(); ++i)
    {
      const bool last = i + 1 == legs.size();
      const double length = std::abs(legs[i]);
      const Complex a = in.x, b = a + legs[i];
      steps.clear();
      Complex end;
      Map_point stop;
      const int target = last ? to : no_index;
      const double reach = last ? length * (1. + 1e-6) : length, near = 1e-6 * length;
      const Walk_end e = i == 0 ? walk(start, b, reach, target, near, steps, &end, &stop)
                                : walk(bends.back(), b, reach, target, near, steps, &end, &stop);
      if(e != (last ? TARGET_REACHED : LENGTH_REACHED))
        return false;
      for(const Step& st : steps)
      {
        const double sp = cross2(b - a, st.p - a), sq = cross2(b - a, st.q - a), t = sp / (sp - sq);
        const int h = st.halfedge, n = Indexed_mesh::next(h), w = map_.twin(h);
        in.y = map_.uv(h) + t * (map_.uv(n) - map_.uv(h));
        in.by = lerp(map_.barycentric(h), map_.barycentric(n), t);
        path.push_back(in);
        in.face = Indexed_mesh::face_of(w);
        in.x = map_.uv(w) + (1. - t) * (map_.uv(Indexed_mesh::next(w)) - map_.uv(w));
        in.bx = lerp(map_.barycentric(w), map_.barycentric(Indexed_mesh::next(w)), 1. - t);
      }
      if(last)
      {
        int corner = no_index;
        for(int h = 3 * in.face; h < 3 * in.face + 3; ++h)
          if(map_.source(h) == to)
            corner = h;
        if(corner == no_index)
          return false;
        in.y = map_.uv(corner);
        in.by = map_.barycentric(corner);
      }
      else
      {
        if(stop.face != in.face || !(stop.least_weight > 1e-9))
          return false;
        in.y = stop.uv;
        in.by = stop.barycentric;
        bends.push_back(stop);
      }
      path.push_back(in);
      in.x = in.y;
      in.bx = in.by;
    }
    for(const Face_piece& piece : path)
      integrals_.add(map_.parent(piece.face), piece.bx, piece.by, homology);
    return true;
  }

  static bool meet(Complex x, Complex y, Complex u, Complex v)
  {
    return orientation_sign(x, y, u) * orientation_sign(x, y, v) <= 0 &&
           orientation_sign(u, v, x) * orientation_sign(u, v, y) <= 0;
  }

  // Whether the halves of a bent pair meet each other or themselves
  // (pieces that follow each other, and the first and last pieces of the
  // two halves, which share a zero, excepted).
  bool crosses_itself(const Pair& p) const
  {
    std::vector<std::tuple<int, int, std::size_t> > order; // (face, half, piece)
    for(int k = 0; k < 2; ++k)
      for(std::size_t i = 0; i < p.pieces[k].size(); ++i)
        order.emplace_back(p.pieces[k][i].face, k, i);
    std::sort(order.begin(), order.end());
    for(std::size_t i = 0; i < order.size(); ++i)
      for(std::size_t j = i + 1; j < order.size() && std::get<0>(order[j]) == std::get<0>(order[i]); ++j)
      {
        const int k = std::get<1>(order[i]), l = std::get<1>(order[j]);
        const std::size_t a = std::get<2>(order[i]), b = std::get<2>(order[j]);
        if(k == l && (a + 1 == b || b + 1 == a))
          continue;
        if(k != l && ((a == 0 && b == 0) || (a + 1 == p.pieces[k].size() && b + 1 == p.pieces[l].size())))
          continue;
        const Face_piece &x = p.pieces[k][a], &y = p.pieces[l][b];
        if(meet(x.x, x.y, y.x, y.y))
          return true;
      }
    return false;
  }

  // Calls task(z) for every zero z but the last (a pair is listed from its
  // first zero, and no zero comes after the last), the odd ones on a second
  // thread where one can be started (internal::start_beside()), and no more
  // once the search is needless; the tasks of two zeros must not share what
  // they write.
  template <class Task>
  void for_each_first_zero(Task task) const
  {
    const std::size_t end = zeros_.empty() ? 0 : zeros_.size() - 1;
    std::future<void> odd = start_beside([this, &task, end] {
      for(std::size_t z = 1; z < end && !needless_(); z += 2)
        task(z);
    });
    for(std::size_t z = 0; z < end && !needless_(); z += 2)
      task(z);
    odd.get();
  }

  // The bent pairs from zero z to zeros after it, up to `reach` (their
  // image's length) and `max_cells` cells of the search, null-homologous and
  // crossing neither each other nor themselves (Flat_triangulation::parallel_arcs).
  void bent_pairs_from(const Flat_triangulation& flat, std::size_t z, double reach, std::vector<Pair>& pairs) const
  {
    std::vector<Flat_triangulation::Parallel_arcs> found;
    std::vector<Face_piece> path;
    std::vector<Map_point> bends;
    std::vector<double> homology;
    flat.parallel_arcs(zeros_[z], reach, std::sqrt(flat_area_), max_cells,
                       [&](const Flat_triangulation::Parallel_arcs& arcs) {
                         if(zero_index(arcs.to) > z)
                           found.push_back(arcs);
                       });
    for(const Flat_triangulation::Parallel_arcs& arcs : found)
    {
      Pair p;
      std::vector<double> halves[2];
      int count = 0;
      on_each_sheet(zeros_[z], arcs.legs[0], [&](int h) {
        if(count == 2 || !walk_legs(h, arcs.legs, arcs.to, path, bends, homology))
          return false;
        p.pieces[count] = path;
        p.bends[count] = bends;
        halves[count] = homology;
        ++count;
        return true;
      });
      if(count != 2)
        continue;
      if(!Cocycle_integrals::homologous(halves[0], halves[1]) || crosses_itself(p))
        continue;
      p.legs = arcs.legs;
      p.length = 0.;
      for(const Complex& leg : arcs.legs)
        p.length += std::abs(leg);
      p.zeros[0] = z;
      p.zeros[1] = zero_index(arcs.to);
      pairs.push_back(p);
    }
  }

  // The bent pairs between zeros (bent_pairs_from() for every zero but the
  // last), added to `pairs` in the order of their first zero.
  void bent_candidates(const Flat_triangulation& flat, double reach, std::vector<Pair>& pairs,
                       Atlas_search_report& report) const
  {
    std::vector<std::vector<Pair> > from(zeros_.size());
    for_each_first_zero([&](std::size_t z) { bent_pairs_from(flat, z, reach, from[z]); });
    for(std::vector<Pair>& some : from)
    {
      report.bent_pairs += some.size();
      std::move(some.begin(), some.end(), std::back_inserter(pairs));
    }
  }

  // The bent pairs of bent_candidates(), or those an earlier search of this
  // form on the same map kept in kept_bent_ (defined below Bent_pairs): the
  // reach is the same at every step, and the zeros and the flat
  // triangulation are those of the map.
  void listed_or_kept_bent_pairs(const Flat_triangulation& flat, double reach, std::vector<Pair>& pairs,
                                 Atlas_search_report& report) const;

  // The saddle connections from a zero to zeros after it, listed so far,
  // and where their listing stopped (straight_pairs_from()).
  struct Straight_listing
  {
    Flat_triangulation::Listing listing;
    std::vector<Flat_triangulation::Connection> found;
  };

  // The null-homologous pairs of saddle connections from zero z to zeros
  // after it, up to `reach`: the flat triangulation lists the saddle
  // connections (going on from where `listed` stopped, at a shorter reach);
  // two with the same ends and holonomy (the same segment on both sheets of
  // the first zero) are traced on the map, and kept when the integer
  // cocycles integrate to zero along their closed curve. Returns the number
  // of saddle connections listed.
  std::size_t straight_pairs_from(const Flat_triangulation& flat, std::size_t z, double reach,
                                  Straight_listing& listed, std::vector<Pair>& pairs) const
  {
    typedef Flat_triangulation::Connection Connection;
    const double tolerance = 1e-9 * std::sqrt(flat_area_);
    std::vector<Connection>& found = listed.found;
    std::vector<Saddle_connection> traced;
    listed.listing.from = zeros_[z];
    flat.saddle_connections(listed.listing, reach, [&](const Connection& c) {
      if(zero_index(c.to) > z)
        found.push_back(c);
    });
    // A total order: the pairs do not depend on the order of the listing.
    std::sort(found.begin(), found.end(), [](const Connection& a, const Connection& b) {
      return std::make_tuple(a.to, a.holonomy.real(), a.holonomy.imag()) <
             std::make_tuple(b.to, b.holonomy.real(), b.holonomy.imag());
    });
    for(std::size_t i = 0; i < found.size(); ++i)
      for(std::size_t j = i + 1; j < found.size() && found[j].to == found[i].to &&
                                 found[j].holonomy.real() - found[i].holonomy.real() <= tolerance;
          ++j)
      {
        if(std::abs(found[j].holonomy - found[i].holonomy) > tolerance)
          continue;
        trace_on_each_sheet(zeros_[z], found[i].to, found[i].holonomy, traced);
        if(traced.size() != 2)
          continue;
        if(!Cocycle_integrals::homologous(traced[0].homology, traced[1].homology))
          continue;
        Pair p;
        p.legs.assign(1, found[i].holonomy);
        for(int k = 0; k < 2; ++k)
        {
          p.traced[k].assign(1, traced[std::size_t(k)]);
          p.pieces[k] = pieces(traced[std::size_t(k)]);
        }
        p.length = 0.5 * (traced[0].length() + traced[1].length());
        p.zeros[0] = z;
        p.zeros[1] = zero_index(found[i].to);
        pairs.push_back(p);
      }
    return found.size();
  }

  // The null-homologous pairs of saddle connections between zeros, up to
  // `reach` (straight_pairs_from() for every zero but the last), shortest
  // first.
  std::vector<Pair> separator_candidates(const Flat_triangulation& flat, double reach,
                                         std::vector<Straight_listing>& listed, Atlas_search_report& report) const
  {
    std::vector<std::vector<Pair> > from(zeros_.size());
    std::vector<std::size_t> count(zeros_.size(), 0);
    for_each_first_zero([&](std::size_t z) { count[z] = straight_pairs_from(flat, z, reach, listed[z], from[z]); });
    std::vector<Pair> pairs;
    for(std::size_t z = 0; z < zeros_.size(); ++z)
    {
      report.saddle_connections += count[z];
      std::move(from[z].begin(), from[z].end(), std::back_inserter(pairs));
    }
    std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.length < b.length; });
    return pairs;
  }

  // Which pairs cannot both be separators (row-major, pairs.size() squared):
  // those with a common zero, and those whose segments meet (touching
  // counts), decided exactly in each face crossed by both. `known` is the
  // matrix of the first `known_count` straight pairs (the candidates of the
  // step before, listed in the same order); `straight_index[p]` is the index
  // of pairs[p] among the straight pairs (not_straight for a bent one).
  // Between two known pairs the answer is copied; each new pair is compared
  // with the pairs in the faces it crosses, but only with those not yet in
  // conflict with it (rows of bits, 64 pairs at a time): long pairs share
  // many faces, and most of them are in conflict after the first few.
  std::vector<char> conflicts(const std::vector<const Pair*>& pairs, const std::vector<std::size_t>& straight_index,
                              const std::vector<char>& known, std::size_t known_count) const
  {
    typedef std::uint64_t Word;
    const std::size_t m = pairs.size(), words = (m + 63) / 64;
    std::vector<Word> rows(m * words, 0);
    auto in_conflict = [&](std::size_t p, std::size_t q) {
      rows[p * words + q / 64] |= Word(1) << (q % 64);
      rows[q * words + p / 64] |= Word(1) << (p % 64);
    };
    std::vector<char> is_new(m);
    for(std::size_t p = 0; p < m; ++p)
      is_new[p] = straight_index[p] >= known_count;
    for(std::size_t p = 0; p < m; ++p)
      for(std::size_t q = p; q < m; ++q)
      {
        const Pair &a = *pairs[p], &b = *pairs[q];
        if(!is_new[p] && !is_new[q] ? known[straight_index[p] * known_count + straight_index[q]] != 0
                                    : p == q || a.zeros[0] == b.zeros[0] || a.zeros[0] == b.zeros[1] ||
                                        a.zeros[1] == b.zeros[0] || a.zeros[1] == b.zeros[1])
          in_conflict(p, q);
      }
    // The pieces in each face that a new pair crosses, in the order of their
    // pairs: those of face f are chords[start[f]] to chords[start[f + 1]].
    struct Chord
    {
      std::size_t pair;
      Complex x, y;
    };
    const std::size_t faces = map_.number_of_faces();
    std::vector<char> crossed(faces, 0);
    for(std::size_t p = 0; p < m; ++p)
      if(is_new[p])
        for(const std::vector<Face_piece>& half : pairs[p]->pieces)
          for(const Face_piece& piece : half)
            crossed[std::size_t(piece.face)] = 1;
    std::vector<std::size_t> start(faces + 1, 0);
    for(std::size_t p = 0; p < m; ++p)
      for(const std::vector<Face_piece>& half : pairs[p]->pieces)
        for(const Face_piece& piece : half)
          start[std::size_t(piece.face) + 1] += crossed[std::size_t(piece.face)];
    for(std::size_t f = 0; f < faces; ++f)
      start[f + 1] += start[f];
    std::vector<Chord> chords(start[faces]);
    std::vector<std::size_t> end(start.begin(), start.end() - 1);
    for(std::size_t p = 0; p < m; ++p)
      for(const std::vector<Face_piece>& half : pairs[p]->pieces)
        for(const Face_piece& piece : half)
          if(crossed[std::size_t(piece.face)])
            chords[end[std::size_t(piece.face)]++] = Chord{p, piece.x, piece.y};
    std::vector<Word> present(words), compared(words); // the pairs in the face; the new ones compared already
    std::vector<std::size_t> first(m);                 // where the chords of a pair in the face start
    for(std::size_t f = 0; f < faces; ++f)
    {
      if(start[f] == start[f + 1])
        continue;
      const Chord *c = chords.data() + start[f], *c_end = chords.data() + start[f + 1];
      std::fill(present.begin(), present.end(), Word(0));
      std::fill(compared.begin(), compared.end(), Word(0));
      for(const Chord* i = c_end; i-- != c;)
      {
        present[i->pair / 64] |= Word(1) << (i->pair % 64);
        first[i->pair] = std::size_t(i - c);
      }
      for(const Chord* i = c; i != c_end; ++i)
      {
        const std::size_t p = i->pair;
        if(!is_new[p] || first[p] != std::size_t(i - c))
          continue;
        for(std::size_t w = 0; w < words; ++w)
          for(Word open = present[w] & ~compared[w] & ~rows[p * words + w]; open != 0; open &= open - 1)
          {
            const std::size_t q = 64 * w + lowest_bit(open);
            bool touch = false;
            for(const Chord* a = i; a != c_end && a->pair == p && !touch; ++a)
              for(const Chord* b = c + first[q]; b != c_end && b->pair == q && !touch; ++b)
                touch = meet(a->x, a->y, b->x, b->y);
            if(touch)
              in_conflict(p, q);
          }
        compared[p / 64] |= Word(1) << (p % 64);
      }
    }
    std::vector<char> conflict(m * m);
    for(std::size_t p = 0; p < m; ++p)
      for(std::size_t q = 0; q < m; ++q)
        conflict[p * m + q] = char((rows[p * words + q / 64] >> (q % 64)) & 1);
    return conflict;
  }

  // The index of the lowest bit set in w (not 0).
  static int lowest_bit(std::uint64_t w)
  {
#if defined(__GNUC__)
    return __builtin_ctzll(w);
#else
    int i = 0;
    for(; (w & 1) == 0; w >>= 1)
      ++i;
    return i;
#endif
  }

  // Depth-first search for `remaining` more separators among the pairs
  // `open` (shortest first, none in conflict with those held): the free zero
  // with the fewest open pairs is paired first, each way in turn, so that a
  // zero left without a pair ends the branch at once. Each try costs one
  // unit of `budget`; the deepest set held is kept in `deepest`.
  bool depth_first(const std::vector<const Pair*>& pairs, const std::vector<char>& conflict,
                   const std::vector<std::size_t>& open, std::vector<char>& used, int remaining, std::size_t& budget,
                   std::vector<std::size_t>& held, std::vector<std::size_t>& deepest, Atlas_search_report& report) const
  {
    if(remaining == 0)
      return true;
    std::vector<std::size_t> count(zeros_.size(), 0);
    for(std::size_t p : open)
    {
      ++count[pairs[p]->zeros[0]];
      ++count[pairs[p]->zeros[1]];
    }
    std::size_t zero = zeros_.size();
    for(std::size_t z = 0; z < zeros_.size(); ++z)
      if(!used[z] && (zero == zeros_.size() || count[z] < count[zero]))
        zero = z;
    if(count[zero] == 0)
      return false;
    const std::size_t m = pairs.size();
    for(std::size_t p : open)
    {
      if(pairs[p]->zeros[0] != zero && pairs[p]->zeros[1] != zero)
        continue;
      if(budget == 0)
        return false;
      --budget;
      ++report.tried;
      held.push_back(p);
      if(held.size() > deepest.size())
        deepest = held;
      report.found = std::max(report.found, held.size());
      std::vector<std::size_t> rest;
      for(std::size_t q : open)
        if(!conflict[p * m + q])
          rest.push_back(q);
      used[pairs[p]->zeros[0]] = used[pairs[p]->zeros[1]] = 1;
      if(depth_first(pairs, conflict, rest, used, remaining - 1, budget, held, deepest, report))
        return true;
      used[pairs[p]->zeros[0]] = used[pairs[p]->zeros[1]] = 0;
      held.pop_back();
    }
    return false;
  }

  // The search: every zero to the search length, then twice as far; then
  // the bent pairs beside those straight ones; then straight ones four and
  // eight times as far (up to Atlas_options::search_doublings), and the bent
  // pairs beside all of them. Each step has the budget of tries of
  // Atlas_options::candidates_per_separator per separator. The bent pairs
  // come before the long straight ones because they are short, and a short
  // separator crosses fewer others; they are listed once, to the longest
  // reach. All on the flat triangulation of the map with the zeros as its
  // only vertices.
  bool find_separators(Atlas_data& atlas)
  {
    const std::string needless = "the search was left: a form tried before this one has an atlas";
    if(needless_())
    {
      atlas.failure = needless;
      return false;
    }
    const int g = topo_.genus;
    const double unit = std::sqrt(flat_area_);
    Atlas_search_report& r = atlas.report;
    std::vector<char> is_zero(map_.number_of_vertices(), 0);
    for(int z : zeros_)
      is_zero[std::size_t(z)] = 1;
    const Flat_triangulation flat(map_, is_zero);
    if(!flat.closed())
    {
      atlas.failure = "the map has a border";
      return false;
    }
    r.flat_triangles = flat.number_of_faces();
    r.flat_vertices_left = flat.flat_vertices_left();
    const Separator_shapes shapes = options_.separator_shapes;
    const int doublings = options_.search_doublings;
    // The steps: (doublings of the reach, whether the bent pairs are added).
    // The near steps reach 2^near_doublings times the search length, the
    // far ones farther (has_far_steps()); steps_ says which run.
    std::vector<std::pair<int, bool> > steps;
    const int before_bent = std::min(near_doublings, doublings);
    const bool near = steps_ != Search_steps::FAR, far = steps_ != Search_steps::NEAR;
    for(int d = 0; d <= doublings; ++d)
    {
      if(!(d <= before_bent ? near : far))
        continue;
      if(shapes != Separator_shapes::BENT_ONLY)
        steps.emplace_back(d, false);
      if(shapes == Separator_shapes::STRAIGHT_THEN_BENT && (d == before_bent || d == doublings))
        steps.emplace_back(d, true);
    }
    if(shapes == Separator_shapes::BENT_ONLY && near)
      steps.emplace_back(doublings, true);
    std::vector<Straight_listing> listed(zeros_.size()); // from each zero, taken farther at each straight step
    std::vector<Pair> straight, bent; // the straight pairs of the last reach; the bent ones, once listed
    bool bent_listed = false;
    std::vector<char> straight_conflict; // the conflicts of the first straight_known straight pairs
    std::size_t straight_known = 0;
    for(const std::pair<int, bool>& step : steps)
    {
      if(needless_())
        break;
      const double reach = std::ldexp(options_.search_length, step.first);
      if(!step.second)
      {
        r.saddle_connections = 0;
        straight = separator_candidates(flat, reach * unit, listed, r);
        straight_known = 0;
        for(std::size_t z = 0; z < listed.size(); ++z)
          if(listed[z].listing.over_budget)
          {
            r.listing_over_budget = true;
            atlas.failure = "the listing of saddle connections from the zero near input face " +
                            std::to_string(map_.location(zeros_[z]).face) + " went past its budget (" +
                            std::to_string(Flat_triangulation::max_vertices_seen) + " vertices seen or " +
                            std::to_string(Flat_triangulation::max_crossings) + " triangles crossed) within " +
                            std::to_string(reach) + " times the square root of the flat area";
            return false;
          }
      }
      else if(!bent_listed)
      {
        listed_or_kept_bent_pairs(flat, std::ldexp(options_.search_length, doublings) * unit, bent, r);
        bent_listed = true;
      }
      // The candidates, shortest first and at most max_pairs; the straight
      // pairs' conflicts are kept from their own step for the bent step that
      // follows, which only compares the bent pairs with the others.
      // Candidate k is straight[k] below straight.size(), else a bent pair.
      const std::size_t with_bent = straight.size() + (step.second ? bent.size() : 0);
      std::vector<std::size_t> order(with_bent);
      for(std::size_t k = 0; k < with_bent; ++k)
        order[k] = k;
      auto candidate = [&](std::size_t k) -> const Pair& {
        return k < straight.size() ? straight[k] : bent[k - straight.size()];
      };
      if(step.second) // the straight pairs alone are sorted already
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return candidate(a).length < candidate(b).length; });
      if(order.size() > max_pairs)
        order.resize(max_pairs);
      std::vector<const Pair*> pairs;
      std::vector<std::size_t> straight_index;
      for(std::size_t k : order)
      {
        pairs.push_back(&candidate(k));
        straight_index.push_back(k < straight.size() ? k : not_straight);
      }
      r.pairs = pairs.size();
      r.search_length = reach;
      const std::vector<char> conflict = conflicts(pairs, straight_index, straight_conflict, straight_known);
      if(!step.second)
      {
        straight_conflict = conflict;
        straight_known = pairs.size();
      }
      std::vector<std::size_t> open(pairs.size()), held, deepest;
      for(std::size_t p = 0; p < open.size(); ++p)
        open[p] = p;
      std::vector<char> used(zeros_.size(), 0);
      std::size_t budget = options_.candidates_per_separator * std::size_t(g - 1);
      if(!needless_() && depth_first(pairs, conflict, open, used, g - 1, budget, held, deepest, r))
      {
        for(std::size_t p : held)
          accepted_.push_back(*pairs[p]);
        return true;
      }
    }
    if(needless_())
    {
      atlas.failure = needless;
      return false;
    }
    atlas.failure = "no " + std::to_string(g - 1) + " disjoint handle separators among " + std::to_string(r.pairs) +
                    " null-homologous pairs (" + std::to_string(r.bent_pairs) + " of them bent; the straight ones from " +
                    std::to_string(r.saddle_connections) +
                    " saddle connections up to " + std::to_string(r.search_length) +
                    " times the square root of the flat area; " + std::to_string(r.tried) +
                    " pairs tried, at most " + std::to_string(r.found) + " held at once)";
    return false;
  }

  // Makes the bends of the separators found vertices of the map (each
  // splits the face it is in into three), then traces every separator
  // again, leg by leg between vertices, with the exact checks of trace().
  // All the bends are inserted before any separator is traced: a split
  // reuses the slot of the face it replaces, so a trace made before a
  // later split would name faces that are no longer there.
  bool make_bends_vertices()
  {
    std::unordered_map<int, std::vector<int> > split; // face the bend was found in -> the faces it is now
    std::vector<std::array<std::vector<int>, 2> > chains(accepted_.size()); // each half's vertices, zero to zero
    for(std::size_t i = 0; i < accepted_.size(); ++i)
    {
      Pair& p = accepted_[i];
      for(int k = 0; k < 2; ++k)
      {
        std::vector<int>& chain = chains[i][std::size_t(k)];
        chain.assign(1, zeros_[p.zeros[0]]);
        for(const Map_point& bend : p.bends[k])
        {
          std::vector<int>& faces = split[bend.face];
          if(faces.empty())
            faces.push_back(bend.face);
          auto inside = std::find_if(faces.begin(), faces.end(), [&](int f) {
            for(int h = 3 * f; h < 3 * f + 3; ++h)
              if(orientation_sign(map_.uv(h), map_.uv(Indexed_mesh::next(h)), bend.uv) <= 0)
                return false;
            return true;
          });
          if(inside == faces.end())
            return false;
          const int f = *inside;
          const Map_point at = map_point(f, bend.uv);
          const int v = map_.add_vertex();
          std::vector<Refined_map::Triangle> triangles;
          for(int h = 3 * f; h < 3 * f + 3; ++h)
          {
            const int n = Indexed_mesh::next(h);
            triangles.push_back(Refined_map::Triangle{{{map_.source(h), map_.source(n), v}},
                                                      {{map_.uv(h), map_.uv(n), bend.uv}},
                                                      {{map_.barycentric(h), map_.barycentric(n), at.barycentric}},
                                                      map_.parent(f)});
          }
          faces.erase(inside);
          for(int g : map_.retriangulate(std::vector<int>(1, f), triangles))
            faces.push_back(g);
          chain.push_back(v);
        }
        chain.push_back(zeros_[p.zeros[1]]);
      }
    }
    std::vector<int> corners;
    for(std::size_t j = 0; j < accepted_.size(); ++j)
    {
      Pair& p = accepted_[j];
      p.bends[0].clear();
      p.bends[1].clear();
      p.traced[0].clear();
      p.traced[1].clear();
      for(int k = 0; k < 2; ++k)
        for(std::size_t i = 0; i < p.legs.size(); ++i)
        {
          const std::vector<int>& chain = chains[j][std::size_t(k)];
          map_.corners_around(chain[i], corners);
          bool traced = false;
          for(std::size_t c = 0; c < corners.size() && !traced; ++c)
          {
            const int h = corners[c];
            if(!holds(h, p.legs[i]) || (k == 1 && i == 0 && h == p.traced[0].front().start))
              continue;
            Saddle_connection sc;
            traced = trace(h, chain[i + 1], p.legs[i], sc);
            if(traced)
              p.traced[k].push_back(sc);
          }
          if(!traced)
            return false;
        }
    }
    return true;
  }

  // Cuts the map exactly along both halves of every separator and blocks
  // the edges of the cut.
  bool cut_separators(Atlas_data& atlas)
  {
    atlas.map_changed = true;
    if(std::any_of(accepted_.begin(), accepted_.end(), [](const Pair& p) { return p.legs.size() > 1; }) &&
       !make_bends_vertices())
    {
      atlas.failure = "a bent handle separator cannot be traced again through its bends";
      return false;
    }
    Segment_cutter cutter(map_);
    std::vector<std::vector<int> > paths;
    for(std::size_t i = 0; i < accepted_.size(); ++i)
      for(int half = 0; half < 2; ++half)
      {
        std::vector<int> path(1, zeros_[accepted_[i].zeros[0]]);
        for(const Saddle_connection& sc : accepted_[i].traced[half])
        {
          int entry = sc.from;
          for(std::size_t c = 0; c < sc.crossed.size(); ++c)
          {
            const int x = cutter.crossing(sc.crossed[c], sc.parameter[c]);
            cutter.chord(Indexed_mesh::face_of(sc.crossed[c]), entry, x);
            path.push_back(x);
            entry = x;
          }
          if(!sc.crossed.empty()) // else the leg is an edge already
            cutter.chord(Indexed_mesh::face_of(map_.twin(sc.crossed.back())), entry, sc.to);
          path.push_back(sc.to);
        }
        paths.push_back(path);
      }
    if(!cutter.cut([&](int h) { return map_.uv(h); }))
    {
      atlas.failure = "a handle separator cannot be cut in round-off";
      return false;
    }
    blocked_.assign(3 * map_.number_of_faces(), 0);
    std::vector<int> corners;
    for(std::size_t i = 0; i < accepted_.size(); ++i)
    {
      Separator_data s;
      s.from = zeros_[accepted_[i].zeros[0]];
      s.to = zeros_[accepted_[i].zeros[1]];
      s.legs = accepted_[i].legs;
      for(const Complex& leg : s.legs)
        s.holonomy += leg;
      const std::vector<int>& first = paths[2 * i];
      const std::vector<int>& second = paths[2 * i + 1];
      s.vertices = first;
      for(std::size_t k = second.size() - 1; k-- > 1;)
        s.vertices.push_back(second[k]);
      for(const std::vector<int>* path : {&first, &second})
        for(std::size_t k = 0; k + 1 < path->size(); ++k)
        {
          const int u = (*path)[k], v = (*path)[k + 1];
          map_.corners_around(u, corners);
          int h = no_index;
          for(int c : corners)
            if(map_.target(c) == v)
              h = c;
          if(h == no_index)
          {
            atlas.failure = "a handle separator is not a path of edges after the cut";
            return false;
          }
          blocked_[std::size_t(h)] = 1;
          blocked_[std::size_t(map_.twin(h))] = 1;
        }
      atlas.separators.push_back(s);
    }
    return true;
  }

  // ---------------------------------------------------------------------
  // Charts.

  void build_charts(Atlas_data& atlas)
  {
    const std::size_t nf = map_.number_of_faces(), n = integrals_.size();
    if(blocked_.empty())
      blocked_.assign(3 * nf, 0);
    // The inverse of K, whose transpose gives the intersection numbers of
    // cycles written in the generators (K is unimodular: the inverse is integer).
    const Eigen::MatrixXd K = topo_.intersection_form.cast<double>();
    const Eigen::MatrixXd K_inverse = K.inverse();
    std::vector<int> region(nf, no_index), roots;
    int charts = 0;
    for(std::size_t f = 0; f < nf; ++f)
    {
      if(region[f] != no_index)
        continue;
      roots.push_back(int(f));
      std::vector<int> stack(1, int(f));
      region[f] = charts;
      while(!stack.empty())
      {
        const int x = stack.back();
        stack.pop_back();
        for(int h = 3 * x; h < 3 * x + 3; ++h)
        {
          const int t = map_.twin(h);
          if(t == no_index || blocked_[std::size_t(h)] || region[std::size_t(Indexed_mesh::face_of(t))] != no_index)
            continue;
          region[std::size_t(Indexed_mesh::face_of(t))] = charts;
          stack.push_back(Indexed_mesh::face_of(t));
        }
      }
      ++charts;
    }
    if(charts != topo_.genus)
    {
      atlas.failure = "the separators cut the surface into " + std::to_string(charts) + " parts, not g";
      return;
    }
    atlas.face_chart = region;
    atlas.corner_uv.assign(3 * nf, Complex(0., 0.));
    atlas.charts.assign(std::size_t(charts), Atlas_chart());
    std::vector<Complex> offset(nf, Complex(0., 0.));
    std::vector<double> reach(nf * n, 0.);   // per face: the cocycle integrals from its root's centroid
    std::vector<char> placed(nf, 0);
    std::vector<int> stamp(map_.number_of_vertices(), no_index);
    std::vector<double> step(n), loop(n);
    std::vector<long long> loop_class;
    auto centroid = [&](int f) {
      return lerp(lerp(map_.barycentric(3 * f), map_.barycentric(3 * f + 1), 0.5), map_.barycentric(3 * f + 2), 1. / 3.);
    };
    auto midpoint = [&](int h) { return lerp(map_.barycentric(h), map_.barycentric(Indexed_mesh::next(h)), 0.5); };
    for(int r = 0; r < charts; ++r)
    {
      Atlas_chart& chart = atlas.charts[std::size_t(r)];
      Integer_span_with_periods lattice(n);
      const int root = roots[std::size_t(r)];
      std::vector<int> queue(1, root);
      placed[std::size_t(root)] = 1;
      bool lattice_ok = true;
      for(std::size_t head = 0; head < queue.size(); ++head)
      {
        const int f = queue[head];
        for(int h = 3 * f; h < 3 * f + 3; ++h)
        {
          const int t = map_.twin(h);
          if(t == no_index || blocked_[std::size_t(h)])
            continue;
          const int g = Indexed_mesh::face_of(t);
          const Complex moved = offset[std::size_t(f)] - map_.transition(h);
          std::copy(reach.begin() + std::ptrdiff_t(std::size_t(f) * n), reach.begin() + std::ptrdiff_t(std::size_t(f) * n + n),
                    step.begin());
          integrals_.add(map_.parent(f), centroid(f), midpoint(h), step);
          integrals_.add(map_.parent(g), midpoint(t), centroid(g), step);
          if(!placed[std::size_t(g)])
          {
            placed[std::size_t(g)] = 1;
            offset[std::size_t(g)] = moved;
            std::copy(step.begin(), step.end(), reach.begin() + std::ptrdiff_t(std::size_t(g) * n));
            queue.push_back(g);
          }
          else if(h < t)
          {
            for(std::size_t k = 0; k < n; ++k)
              loop[k] = step[k] - reach[std::size_t(g) * n + k];
            const Complex period = moved - offset[std::size_t(g)];
            if(!Cocycle_integrals::round(loop, loop_class))
              lattice_ok = false;
            else if(std::all_of(loop_class.begin(), loop_class.end(), [](long long x) { return x == 0; }))
              chart.closure_residual = std::max(chart.closure_residual, std::abs(period));
            else
              lattice_ok = lattice.insert(loop_class, period) && lattice_ok;
          }
        }
      }
      chart.faces = queue.size();
      int genus = 0;
      chart_topology(queue, r, stamp, genus, chart.boundary_loops);
      if(!lattice_ok || lattice.rank() != 2 || genus != 1)
      {
        atlas.failure = "chart " + std::to_string(r) + " is not a handle (genus " + std::to_string(genus) +
                        ", period lattice of rank " + std::to_string(lattice.rank()) + ")";
        return;
      }
      double crossing = 0.;
      for(std::size_t i = 0; i < n; ++i)
        for(std::size_t j = 0; j < n; ++j)
          crossing += double(lattice.row(0)[i]) * K_inverse(Eigen::Index(j), Eigen::Index(i)) * double(lattice.row(1)[j]);
      chart.intersection_number = std::llround(crossing);
      chart.domain = reduced_domain(lattice.period(0), lattice.period(1));
      place_chart(queue, region, r, offset, chart, atlas);
    }
    measure_transitions(atlas);
  }

  // Genus of the faces `faces` of a chart, and the number of its border
  // loops (the slits); `stamp` marks the vertices seen (with `mark`).
  void chart_topology(const std::vector<int>& faces, int mark, std::vector<int>& stamp, int& genus, int& loops) const
  {
    long long vertices = 0, e2 = 0;
    for(int face : faces)
      for(int h = 3 * face; h < 3 * face + 3; ++h)
      {
        int& seen = stamp[std::size_t(map_.source(h))];
        if(seen != mark)
        {
          seen = mark;
          ++vertices;
        }
        e2 += blocked_[std::size_t(h)] ? 2 : 1;
      }
    // Each border loop once: from a border halfedge, the next one leaves its
    // target, found by turning around the target inside the chart.
    loops = 0;
    std::unordered_map<int, char> visited;
    for(int face : faces)
      for(int h = 3 * face; h < 3 * face + 3; ++h)
      {
        if(!blocked_[std::size_t(h)] || visited.count(h))
          continue;
        ++loops;
        for(int c = h; visited.emplace(c, 1).second;)
        {
          int next = Indexed_mesh::next(c);
          while(!blocked_[std::size_t(next)])
            next = Indexed_mesh::next(map_.twin(next));
          c = next;
        }
      }
    const long long euler = vertices - e2 / 2 + (long long)(faces.size());
    genus = int((2 - euler - loops) / 2);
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

  // Translates every face of chart r by a period into the chart's
  // parallelogram, centred on the middle of its first slit.
  void place_chart(const std::vector<int>& faces, const std::vector<int>& region, int r,
                   const std::vector<Complex>& offset, Atlas_chart& chart, Atlas_data& atlas) const
  {
    Chart_domain& domain = chart.domain;
    domain.origin = Complex(0., 0.);
    bool centred = false;
    std::vector<int> corners;
    for(const Separator_data& s : atlas.separators)
    {
      map_.corners_around(s.from, corners);
      for(int h : corners)
        if(!centred && region[std::size_t(Indexed_mesh::face_of(h))] == r)
        {
          const Complex zero = map_.uv(h) + offset[std::size_t(Indexed_mesh::face_of(h))];
          domain.origin = zero + 0.5 * s.holonomy - 0.5 * (domain.first_side + domain.second_side);
          centred = true;
        }
    }
    for(int face : faces)
    {
      const std::size_t f = std::size_t(face);
      const Complex centroid = (map_.uv(int(3 * f)) + map_.uv(int(3 * f + 1)) + map_.uv(int(3 * f + 2))) / 3. + offset[f];
      double s = 0., t = 0.;
      domain.coordinates(centroid, s, t);
      const Complex shift = offset[f] - std::floor(s) * domain.first_side - std::floor(t) * domain.second_side;
      for(std::size_t h = 3 * f; h < 3 * f + 3; ++h)
        atlas.corner_uv[h] = map_.uv(int(h)) + shift;
      const double area = 0.5 * map_.doubled_area(int(f));
      chart.flat_area += area;
      if(orientation_sign(atlas.corner_uv[3 * f], atlas.corner_uv[3 * f + 1], atlas.corner_uv[3 * f + 2]) <= 0)
        ++chart.flipped_faces;
    }
    chart.covering = chart.flat_area / domain.signed_area();
  }

  // Across each separator edge, the two charts' coordinates of the edge's
  // ends must differ by the same translation.
  void measure_transitions(Atlas_data& atlas) const
  {
    for(std::size_t h = 0; h < 3 * map_.number_of_faces(); ++h)
    {
      const int t = map_.twin(int(h));
      if(t == no_index || !blocked_[h] || int(h) > t)
        continue;
      const Complex at_source = atlas.corner_uv[std::size_t(Indexed_mesh::next(t))] - atlas.corner_uv[h];
      const Complex at_target = atlas.corner_uv[std::size_t(t)] - atlas.corner_uv[std::size_t(Indexed_mesh::next(int(h)))];
      atlas.transition_residual = std::max(atlas.transition_residual, std::abs(at_source - at_target));
    }
  }

  const Topology_data& topo_;
  Refined_map& map_;
  Atlas_options options_;
  Search_steps steps_;
  Cocycle_integrals integrals_;
  std::shared_ptr<Bent_pairs>& kept_bent_;
  const std::function<bool()>& needless_;
  double flat_area_ = 0.;
  std::vector<int> zeros_;
  std::vector<Pair> accepted_;      // the separators found
  // The shortest pairs kept for the search (their conflicts are a square table).
  static constexpr std::size_t max_pairs = 3000;
  static constexpr std::size_t not_straight = std::size_t(-1);
  // The cells of the search for bent pairs from each zero: 15000 find an
  // atlas on the same form as 30000 on every mesh tried (botijo, boot,
  // couplingdown, botijo and boot Loop-subdivided once; the same atlas but
  // on boot L1), in about half the time; 10000 change boot's
  // (benchmark/RESULTS.md).
  static constexpr std::size_t max_cells = 15000;
  std::vector<char> blocked_;       // per halfedge of the cut map: on a separator
};

struct Bent_pairs
{
  std::vector<Atlas_builder::Pair> pairs;
};

inline void Atlas_builder::listed_or_kept_bent_pairs(const Flat_triangulation& flat, double reach,
                                                     std::vector<Pair>& pairs, Atlas_search_report& report) const
{
  if(kept_bent_)
    report.bent_pairs += kept_bent_->pairs.size();
  else
  {
    kept_bent_ = std::make_shared<Bent_pairs>();
    bent_candidates(flat, reach, kept_bent_->pairs, report);
  }
  pairs.insert(pairs.end(), kept_bent_->pairs.begin(), kept_bent_->pairs.end());
}

CGAL_GCP_INLINE_FUNCTION
Atlas_data build_conformal_atlas(const Topology_data& topology, Refined_map& map, const Atlas_options& options,
                                 Search_steps steps, std::shared_ptr<Bent_pairs>& bent_pairs,
                                 const std::function<bool()>& needless)
{
  return Atlas_builder(topology, map, options, steps, bent_pairs, needless).run();
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_CONFORMAL_ATLAS_IMPL_H
