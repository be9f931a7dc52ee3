// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_FLAT_TRIANGULATION_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_FLAT_TRIANGULATION_H

#include <CGAL/Global_conformal_parameterization/internal/refined_map.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

// The flat metric of a map whose triangles are all positive, triangulated
// again with the fewest vertices: every vertex of cone angle 2 pi is taken
// out (its star re-triangulated by ear clipping in the plane, which is exact
// for a flat vertex), so that a translation surface of genus g with 2g - 2
// simple zeros keeps 8g - 8 triangles, whatever the resolution of the mesh.
// Saddle connections are then listed by unfolding these triangles along
// wedges of directions from each zero (each wedge split at every vertex it
// sees), which finds every one up to a length at a cost of the triangles
// crossed, not of the mesh's faces. The edges carry the holonomies (the
// integrals of the form), summed in doubles: the saddle connections found
// are candidates, to be traced and checked exactly on the map itself.

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

class Flat_triangulation
{
public:
  /// A straight segment from vertex `from` to vertex `to` of the map, through no other vertex.
  struct Connection
  {
    int from, to;
    Complex holonomy;
  };

  // `keep` flags the vertices of `map` not to take out (the zeros); every
  // other vertex is taken out when its star develops into the plane.
  Flat_triangulation(const Refined_map& map, const std::vector<char>& keep)
    : source_(map.face_vertices()), twin_(map.twins()), next_(source_.size()), vector_(source_.size()),
      out_(map.number_of_vertices(), no_index), keep_(keep)
  {
    for(std::size_t h = 0; h < source_.size(); ++h)
    {
      next_[h] = Indexed_mesh::next(int(h));
      const int t = twin_[h];
      if(t == no_index)
      {
        closed_ = false;
        return;
      }
      // One vector per edge, the mean of its two faces' (equal up to round-off).
      vector_[h] = 0.5 * ((map.uv(next_[h]) - map.uv(int(h))) - (map.uv(Indexed_mesh::next(t)) - map.uv(t)));
    }
    for(std::size_t v = 0; v < out_.size(); ++v)
      out_[v] = map.vertex_out(int(v));
    remove_flat_vertices();
  }

  // Whether the map had no border (the triangulation is only built then).
  bool closed() const { return closed_; }
  // Vertices left that are not kept: flat vertices whose star could not be
  // re-triangulated (they are harmless: wedges pass them by).
  std::size_t flat_vertices_left() const { return flat_left_; }
  std::size_t number_of_faces() const
  {
    std::size_t halfedges = 0;
    for(std::size_t v = 0; v < out_.size(); ++v)
      if(out_[v] != no_index)
        halfedges += spokes(int(v)).size();
    return halfedges / 3;
  }

  // Calls found(connection) for every saddle connection from kept vertex
  // `from` to a kept vertex, of length at most `reach`, once per direction
  // on each sheet of `from`. A guard of 10^8 triangles crossed stops the
  // unfolding should round-off have made some triangle degenerate.
  void saddle_connections(int from, double reach, const std::function<void(const Connection&)>& found) const
  {
    if(!closed_ || out_[std::size_t(from)] == no_index)
      return;
    struct Wedge
    {
      int crossing;      // the halfedge being crossed, from its right end p to its left end q
      Complex p, q;      // developed, with `from` at the origin
      Complex right, left; // the directions bounding the wedge (open)
    };
    std::vector<Wedge> stack;
    for(int h : spokes(from))
    {
      const int to = source_[std::size_t(next_[std::size_t(h)])];
      const Complex p = vector_[std::size_t(h)], q = p + vector_[std::size_t(next_[std::size_t(h)])];
      if(keep_[std::size_t(to)] && std::abs(p) <= reach)
        found(Connection{from, to, p});
      stack.push_back(Wedge{next_[std::size_t(h)], p, q, p, q});
    }
    for(std::size_t guard = 0; guard < 100000000 && !stack.empty(); ++guard)
    {
      const Wedge w = stack.back();
      stack.pop_back();
      if(distance_to_segment(w.p, w.q) > reach)
        continue;
      const int t = twin_[std::size_t(w.crossing)];
      const int after = next_[std::size_t(t)], before = next_[std::size_t(after)]; // p -> r, r -> q
      const Complex r = w.p + vector_[std::size_t(after)];
      const bool right_of_left = cross2(r, w.left) > 0., left_of_right = cross2(w.right, r) > 0.;
      if(right_of_left && left_of_right)
      {
        const int apex = source_[std::size_t(before)];
        if(keep_[std::size_t(apex)] && std::abs(r) <= reach)
          found(Connection{from, apex, r});
        stack.push_back(Wedge{after, w.p, r, w.right, r});
        stack.push_back(Wedge{before, r, w.q, r, w.left});
      }
      else if(left_of_right)
        stack.push_back(Wedge{after, w.p, r, w.right, w.left}); // r is left of the wedge
      else
        stack.push_back(Wedge{before, r, w.q, w.right, w.left}); // r is right of the wedge
    }
  }

private:
  int prev(int h) const { return next_[std::size_t(next_[std::size_t(h)])]; }

  // The halfedges leaving v, counterclockwise.
  std::vector<int> spokes(int v) const
  {
    std::vector<int> out;
    const int first = out_[std::size_t(v)];
    int h = first;
    do
    {
      out.push_back(h);
      h = twin_[std::size_t(prev(h))];
    } while(h != first && out.size() <= source_.size());
    return out;
  }

  static double distance_to_segment(Complex p, Complex q)
  {
    const Complex d = q - p;
    const double n = std::norm(d);
    const double s = n > 0. ? std::clamp(-std::real(p * std::conj(d)) / n, 0., 1.) : 0.;
    return std::abs(p + s * d);
  }

  // Takes out the flat vertices, fewest spokes first (so that the stars
  // stay small), each when its star develops into the plane around it. A
  // vertex that cannot be taken out yet (a loop at it that no flip removes,
  // or no ear but ones that would make a loop at a flat vertex) is tried
  // again once others have been taken out, as long as that helps.
  void remove_flat_vertices()
  {
    typedef std::pair<std::size_t, int> Entry; // (spokes, vertex)
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
    for(std::size_t v = 0; v < out_.size(); ++v)
      if(out_[v] != no_index && !keep_[v])
        queue.emplace(spokes(int(v)).size(), int(v));
    std::vector<int> deferred;
    for(bool progress = true; progress && !queue.empty();)
    {
      progress = false;
      while(!queue.empty())
      {
        const Entry e = queue.top();
        queue.pop();
        const int v = e.second;
        if(out_[std::size_t(v)] == no_index)
          continue;
        std::vector<int> star = spokes(v);
        if(star.size() != e.first)
        {
          queue.emplace(star.size(), v); // its star changed since
          continue;
        }
        // Loops at v flipped away where they can be (each flip takes two spokes).
        for(std::size_t k = 0; k < star.size(); ++k)
          if(source_[std::size_t(next_[std::size_t(star[k])])] == v && flip(star[k]))
          {
            star = spokes(v);
            k = std::size_t(-1);
          }
        if(remove(v, star))
          progress = true;
        else
          deferred.push_back(v);
      }
      for(int v : deferred)
        queue.emplace(spokes(v).size(), v);
      deferred.clear();
    }
    flat_left_ = queue.size();
  }

  // Flips the edge of halfedge h (from a to b, in triangle a b c, its twin
  // in b a d) to c d when both new triangles are positive in the plane.
  bool flip(int h)
  {
    const int t = twin_[std::size_t(h)];
    const int h1 = next_[std::size_t(h)], h2 = next_[std::size_t(h1)];
    const int t1 = next_[std::size_t(t)], t2 = next_[std::size_t(t1)];
    if(t == h1 || t == h2) // both sides in one triangle
      return false;
    const Complex a(0., 0.), b = vector_[std::size_t(h)], c = b + vector_[std::size_t(h1)], d = vector_[std::size_t(t1)];
    if(orientation_sign(c, a, d) <= 0 || orientation_sign(d, b, c) <= 0)
      return false;
    const int va = source_[std::size_t(h)], vb = source_[std::size_t(t)];
    const int vc = source_[std::size_t(h2)], vd = source_[std::size_t(t2)];
    // Triangles c a d (h2, t1, h) and d b c (t2, h1, t).
    vector_[std::size_t(h)] = c - d;
    vector_[std::size_t(t)] = d - c;
    source_[std::size_t(h)] = vd;
    source_[std::size_t(t)] = vc;
    next_[std::size_t(h2)] = t1;
    next_[std::size_t(t1)] = h;
    next_[std::size_t(h)] = h2;
    next_[std::size_t(t2)] = h1;
    next_[std::size_t(h1)] = t;
    next_[std::size_t(t)] = t2;
    out_[std::size_t(va)] = t1;
    out_[std::size_t(vb)] = h1;
    out_[std::size_t(vc)] = h2;
    out_[std::size_t(vd)] = t2;
    return true;
  }

  // Replaces the star of flat vertex v (spokes counterclockwise) by a
  // triangulation of its link polygon, ears clipped in the plane.
  bool remove(int v, const std::vector<int>& star)
  {
    const std::size_t n = star.size();
    if(n < 3)
      return false;
    std::vector<Complex> p(n);
    std::vector<int> border(n); // border[k]: from the end of spoke k to the end of spoke k + 1
    double angle = 0.;
    for(std::size_t k = 0; k < n; ++k)
    {
      if(source_[std::size_t(next_[std::size_t(star[k])])] == v)
        return false; // a loop at v
      p[k] = vector_[std::size_t(star[k])];
      border[k] = next_[std::size_t(star[k])];
    }
    for(std::size_t k = 0; k < n; ++k)
    {
      const Complex a = p[k], b = p[(k + 1) % n];
      if(orientation_sign(Complex(0., 0.), a, b) <= 0)
        return false;
      angle += std::arg(b / a);
    }
    if(std::abs(angle - 2. * 3.14159265358979323846) > 1e-6)
      return false;
    // The ears first (the star is changed only once they are all found): no
    // ear whose diagonal would be a loop at a flat vertex, which could not
    // be taken out after it.
    std::vector<std::size_t> polygon(n), ears;
    for(std::size_t k = 0; k < n; ++k)
      polygon[k] = k;
    while(polygon.size() > 3)
    {
      const std::size_t m = polygon.size();
      std::size_t tip = m;
      for(std::size_t i = 0; i < m && tip == m; ++i)
      {
        const int ends = source_[std::size_t(border[polygon[(i + m - 1) % m]])];
        if((ends != source_[std::size_t(border[polygon[(i + 1) % m]])] || keep_[std::size_t(ends)]) &&
           is_ear(p, polygon, i))
          tip = i;
      }
      if(tip == m)
        return false;
      ears.push_back(tip);
      polygon.erase(polygon.begin() + std::ptrdiff_t(tip));
    }
    // Free halfedges: the spokes and their twins; 2 (n - 3) are needed for the diagonals.
    std::vector<int> free;
    for(int h : star)
    {
      free.push_back(h);
      free.push_back(twin_[std::size_t(h)]);
    }
    polygon.resize(n);
    for(std::size_t k = 0; k < n; ++k)
      polygon[k] = k;
    std::vector<int> edge(border); // edge[i]: the halfedge from polygon[i] to polygon[i + 1]
    std::vector<int> faces;        // halfedges of the new triangles, three by three
    for(std::size_t tip : ears)
    {
      const std::size_t m = polygon.size();
      const std::size_t a = (tip + m - 1) % m, c = (tip + 1) % m;
      const int inner = free.back(); // from polygon[c] to polygon[a], in the new triangle
      free.pop_back();
      const int outer = free.back(); // from polygon[a] to polygon[c], on the polygon left
      free.pop_back();
      vector_[std::size_t(inner)] = p[polygon[a]] - p[polygon[c]];
      vector_[std::size_t(outer)] = -vector_[std::size_t(inner)];
      twin_[std::size_t(inner)] = outer;
      twin_[std::size_t(outer)] = inner;
      source_[std::size_t(inner)] = source_[std::size_t(edge[c])];
      source_[std::size_t(outer)] = source_[std::size_t(edge[a])];
      faces.insert(faces.end(), {edge[a], edge[tip], inner});
      edge[a] = outer;
      polygon.erase(polygon.begin() + std::ptrdiff_t(tip));
      edge.erase(edge.begin() + std::ptrdiff_t(tip));
    }
    faces.insert(faces.end(), {edge[0], edge[1], edge[2]});
    for(std::size_t f = 0; f < faces.size(); f += 3)
      for(int k = 0; k < 3; ++k)
        next_[std::size_t(faces[f + std::size_t(k)])] = faces[f + std::size_t((k + 1) % 3)];
    for(std::size_t k = 0; k < n; ++k)
      out_[std::size_t(source_[std::size_t(border[k])])] = border[k];
    out_[std::size_t(v)] = no_index;
    return true;
  }

  // Whether corner i of the polygon (indices into p) is an ear: convex, and
  // no other corner in or on the triangle it cuts off.
  static bool is_ear(const std::vector<Complex>& p, const std::vector<std::size_t>& polygon, std::size_t i)
  {
    const std::size_t m = polygon.size();
    const Complex a = p[polygon[(i + m - 1) % m]], b = p[polygon[i]], c = p[polygon[(i + 1) % m]];
    if(orientation_sign(a, b, c) <= 0)
      return false;
    for(std::size_t j = 0; j < m; ++j)
    {
      if(j == i || j == (i + 1) % m || j == (i + m - 1) % m)
        continue;
      const Complex x = p[polygon[j]];
      if(orientation_sign(a, b, x) >= 0 && orientation_sign(b, c, x) >= 0 && orientation_sign(c, a, x) >= 0)
        return false;
    }
    return true;
  }

  std::vector<int> source_, twin_, next_;
  std::vector<Complex> vector_;
  std::vector<int> out_; // a halfedge leaving each vertex left, no_index once taken out
  const std::vector<char>& keep_;
  bool closed_ = true;
  std::size_t flat_left_ = 0;
};

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_FLAT_TRIANGULATION_H
