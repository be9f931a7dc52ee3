// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_FLAT_TRIANGULATION_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_FLAT_TRIANGULATION_H

#include <CGAL/Global_conformal_parameterization/internal/refined_map.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <array>
#include <functional>
#include <set>
#include <tuple>
#include <queue>
#include <cstdint>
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
    make_delaunay();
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

  /// A wedge of directions from the vertex listed from, open, crossing a
  /// halfedge (saddle_connections()).
  struct Wedge
  {
    int crossing;        // the halfedge being crossed, from its right end p to its left end q
    Complex p, q;        // developed, with the vertex listed from at the origin
    Complex right, left; // the directions bounding the wedge
  };

  /// A listing of the saddle connections from one vertex, to be taken
  /// farther: the reach it went to, the wedges it stopped at, and the
  /// connections it saw beyond that reach; and the work it has done, which
  /// its budget bounds.
  struct Listing
  {
    int from = -1;
    double reach = -1.; // nothing listed yet
    std::vector<Wedge> frontier;
    std::vector<Connection> beyond;
    std::size_t vertices_seen = 0; // where the wedges split: the connections and the flat vertices left
    std::size_t crossings = 0;     // triangles crossed
    bool over_budget = false;      // stopped by max_vertices_seen or max_crossings: farther calls list nothing
  };

  /// The budget of one listing, over all its calls. A flat metric with a
  /// thin cylinder (a form nearly zero on a handle) has saddle connections
  /// winding around it in numbers that grow as the reach over the
  /// cylinder's width, and wedges crossing it at a shallow angle cross as
  /// many triangles: without a bound, the listing's memory grew to 15 GB on
  /// a mesh of genus 8. The wedges kept for the next call, and the
  /// connections, are at most the vertices seen, so the memory of a listing
  /// stays below 30 MB. The largest listings measured stay far below: 1.42
  /// million connections from the 59 first zeros of the soccer ball (genus
  /// 31) to zeros after them, to 8 times the search length.
  static constexpr std::size_t max_vertices_seen = std::size_t(1) << 18;
  static constexpr std::size_t max_crossings = std::size_t(1) << 25;

  // Calls found(connection) for every saddle connection from kept vertex
  // `listing.from` to a kept vertex, of length at most `reach` and more
  // than the reach of the listing's last call, once per direction on each
  // sheet of `from`: the first call starts from the spokes of `from`, the
  // next ones go on from the wedges the last one stopped at, so that
  // listing to 2, 4 and 8 times a length costs about as much as listing to
  // 8 times at once (the wedges seen, and so the connections found, are the
  // same; only their order differs). Past its budget (max_vertices_seen,
  // max_crossings, which also stops the unfolding should round-off have
  // made some triangle degenerate) the listing stops, over_budget.
  void saddle_connections(Listing& listing, double reach, const std::function<void(const Connection&)>& found) const
  {
    const int from = listing.from;
    if(!closed_ || from < 0 || out_[std::size_t(from)] == no_index || !(reach > listing.reach) ||
       listing.over_budget)
      return;
    const double reach2 = reach * reach;
    std::vector<Wedge> stack;
    std::vector<Connection> beyond;
    auto seen = [&](const Connection& c) {
      if(std::norm(c.holonomy) <= reach2)
        found(c);
      else
        beyond.push_back(c);
    };
    if(listing.reach < 0.)
      for(int h : spokes(from))
      {
        const int to = source_[std::size_t(next_[std::size_t(h)])];
        const Complex p = vector_[std::size_t(h)], q = p + vector_[std::size_t(next_[std::size_t(h)])];
        if(keep_[std::size_t(to)])
          seen(Connection{from, to, p});
        stack.push_back(Wedge{next_[std::size_t(h)], p, q, p, q});
      }
    else
    {
      for(const Connection& c : listing.beyond)
        seen(c);
      stack.swap(listing.frontier);
    }
    listing.reach = reach;
    listing.frontier.clear();
    while(!stack.empty())
    {
      if(listing.vertices_seen > max_vertices_seen || ++listing.crossings > max_crossings)
      {
        listing.over_budget = true;
        listing.frontier.clear();
        listing.beyond.clear();
        return;
      }
      const Wedge w = stack.back();
      stack.pop_back();
      if(!seen_within(w.p, w.q, w.right, w.left, reach))
      {
        listing.frontier.push_back(w);
        continue;
      }
      const int t = twin_[std::size_t(w.crossing)];
      const int after = next_[std::size_t(t)], before = next_[std::size_t(after)]; // p -> r, r -> q
      const Complex r = w.p + vector_[std::size_t(after)];
      const bool right_of_left = cross2(r, w.left) > 0., left_of_right = cross2(w.right, r) > 0.;
      if(right_of_left && left_of_right)
      {
        const int apex = source_[std::size_t(before)];
        ++listing.vertices_seen;
        if(keep_[std::size_t(apex)])
          seen(Connection{from, apex, r});
        stack.push_back(Wedge{after, w.p, r, w.right, r});
        stack.push_back(Wedge{before, r, w.q, r, w.left});
      }
      else if(left_of_right)
        stack.push_back(Wedge{after, w.p, r, w.right, w.left}); // r is left of the wedge
      else
        stack.push_back(Wedge{before, r, w.q, w.right, w.left}); // r is right of the wedge
    }
    listing.beyond.swap(beyond);
  }

  /// Two arcs with the same development point by point: from `from`, leaving
  /// it on its two sheets, to `to`, arriving on two of its sheets; `legs` are
  /// the straight pieces of their common image (two or more: one leg is a
  /// saddle connection, listed by saddle_connections()).
  struct Parallel_arcs
  {
    int from, to;
    std::vector<Complex> legs;
  };

  // Calls found(arcs) for pairs of parallel arcs from kept vertex `from` to
  // another kept vertex, whose image has length at most `reach`, exploring at
  // most `max_cells` cells. A pair of points moving in parallel (p in
  // triangle A, q in triangle B, at the same developed point) lives in a flat
  // surface whose cells are the overlaps of A with B developed beside it;
  // the cells are explored from those of the two sheets of `from`, shortest
  // first, and each arrival at a kept vertex of both A and B at one point is
  // a pair of arcs. Their common image is the shortest path through the
  // cells' shared sides with a tenth of each side left out at both ends, so
  // that neither arc comes near a vertex on the way (a zero inside an arc
  // would make a cone where the parts are glued). `scale` is the square root
  // of the flat area (the tolerance of coincidence is 1e-9 of it).
  void parallel_arcs(int from, double reach, double scale, std::size_t max_cells,
                     const std::function<void(const Parallel_arcs&)>& found) const
  {
    if(!closed_ || out_[std::size_t(from)] == no_index)
      return;
    const double tolerance = 1e-9 * scale;
    struct Cell
    {
      std::array<int, 3> a, b;       // the halfedges of A and B, counterclockwise
      std::array<Complex, 3> pa, pb; // the positions of their sources
      int parent;
      Complex left, right;           // the side entered by, as seen going in
      double cost;
      std::array<Complex, 6> sides;  // the overlap of A and B, counterclockwise (a triangle clipped three times)
      std::size_t number_of_sides;
    };
    const double tolerance2 = tolerance * tolerance;
    std::vector<Cell> cells;
    cells.reserve(max_cells + 6); // a cell explored adds at most one per side of its overlap
    std::vector<Complex> polygon, clipped;
    // Whether A and B of c overlap (in more than round-off), noting the overlap in c.
    auto overlap = [&](Cell& c) {
      polygon.assign(c.pa.begin(), c.pa.end());
      for(int j = 0; j < 3 && !polygon.empty(); ++j)
      {
        const Complex u = c.pb[std::size_t(j)];
        clip_to_left(polygon, u, c.pb[std::size_t((j + 1) % 3)] - u, clipped);
        polygon.clear();
        for(const Complex& x : clipped)
          if(polygon.empty() || std::norm(x - polygon.back()) > tolerance2)
            polygon.push_back(x);
        while(polygon.size() > 1 && std::norm(polygon.front() - polygon.back()) <= tolerance2)
          polygon.pop_back();
      }
      double area = 0.;
      for(std::size_t i = 0; i < polygon.size(); ++i)
        area += cross2(polygon[i], polygon[(i + 1) % polygon.size()]);
      if(polygon.size() < 3 || polygon.size() > c.sides.size() || !(area > tolerance * scale))
        return false;
      std::copy(polygon.begin(), polygon.end(), c.sides.begin());
      c.number_of_sides = polygon.size();
      return true;
    };
    auto develop = [&](int h, Complex at, std::array<int, 3>& t, std::array<Complex, 3>& p) {
      t = {{h, next_[std::size_t(h)], prev(h)}};
      p = {{at, at + vector_[std::size_t(h)], at + vector_[std::size_t(h)] + vector_[std::size_t(t[1])]}};
    };
    auto face_of = [&](const std::array<int, 3>& t) { return std::min_element(t.begin(), t.end()) - t.begin(); };
    // A cell is the pair of triangles (named by their least halfedge) and the
    // offset of B from A, rounded to 16 times the tolerance.
    Cell_keys visited(max_cells);
    // Whether c is new (its key not visited, and not on the diagonal, where
    // both points are at one place), noting its key; the overlap, which
    // costs more, is only computed for a new cell.
    Cell_keys::Key key;
    auto is_new = [&](const Cell& c) {
      const std::ptrdiff_t i = face_of(c.a), j = face_of(c.b);
      const Complex offset = c.pb[std::size_t(j)] - c.pa[std::size_t(i)];
      if(c.a[std::size_t(i)] == c.b[std::size_t(j)] && std::norm(offset) <= tolerance2)
        return false;
      key = Cell_keys::Key{c.a[std::size_t(i)], c.b[std::size_t(j)], std::llround(offset.real() / tolerance / 16.),
                           std::llround(offset.imag() / tolerance / 16.)};
      return !visited.contains(key);
    };
    typedef std::pair<double, int> Entry;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
    const std::vector<int> star = spokes(from);
    for(std::size_t i = 0; i < star.size(); ++i)
      for(std::size_t j = i + 1; j < star.size(); ++j)
      {
        Cell c;
        develop(star[i], Complex(0., 0.), c.a, c.pa);
        develop(star[j], Complex(0., 0.), c.b, c.pb);
        c.parent = -1;
        c.cost = 0.;
        if(is_new(c) && overlap(c))
        {
          visited.insert(key);
          cells.push_back(c);
          queue.emplace(0., int(cells.size()) - 1);
        }
      }
    std::set<std::tuple<int, long long, long long> > arrivals;
    std::vector<std::pair<Complex, Complex> > portals;
    while(!queue.empty() && cells.size() < max_cells)
    {
      const int index = queue.top().second;
      queue.pop();
      const Cell c = cells[std::size_t(index)];
      // Arrivals: a kept vertex of A and of B at one point.
      for(int i = 0; i < 3; ++i)
        for(int j = 0; j < 3; ++j)
        {
          const int v = source_[std::size_t(c.a[std::size_t(i)])];
          const Complex x = c.pa[std::size_t(i)];
          if(v == from || !keep_[std::size_t(v)] || source_[std::size_t(c.b[std::size_t(j)])] != v ||
             std::norm(x - c.pb[std::size_t(j)]) > tolerance2 || std::norm(x) > reach * reach || c.parent < 0 ||
             !arrivals.emplace(v, std::llround(x.real() / tolerance), std::llround(x.imag() / tolerance)).second)
            continue;
          portals.clear();
          for(int k = index; cells[std::size_t(k)].parent >= 0; k = cells[std::size_t(k)].parent)
            portals.emplace_back(cells[std::size_t(k)].left, cells[std::size_t(k)].right);
          std::reverse(portals.begin(), portals.end());
          Parallel_arcs arcs{from, v, shortest_path(portals, x)};
          if(arcs.legs.size() >= 2)
            found(arcs);
        }
      const Complex entry = c.parent < 0 ? Complex(0., 0.) : 0.5 * (c.left + c.right);
      for(std::size_t i = 0; i < c.number_of_sides; ++i)
      {
        const Complex x = c.sides[i], y = c.sides[(i + 1) % c.number_of_sides], middle = 0.5 * (x + y);
        if(std::norm(y - x) <= 100. * tolerance2 || std::norm(middle) > reach * reach)
          continue;
        // The sides of A and of B that x -> y lies on (squared: |cross| <= tolerance |w|).
        int side_of_a = -1, side_of_b = -1;
        for(int k = 0; k < 3; ++k)
        {
          auto on_side = [&](const std::array<Complex, 3>& p) {
            const Complex u = p[std::size_t(k)], w = p[std::size_t((k + 1) % 3)] - u;
            const double slack2 = tolerance2 * std::norm(w), sx = cross2(w, x - u), sy = cross2(w, y - u);
            return sx * sx <= slack2 && sy * sy <= slack2;
          };
          if(on_side(c.pa))
            side_of_a = k;
          if(on_side(c.pb))
            side_of_b = k;
        }
        if(side_of_a < 0 && side_of_b < 0)
          continue;
        Cell d = c;
        if(side_of_a >= 0)
          develop(twin_[std::size_t(c.a[std::size_t(side_of_a)])], c.pa[std::size_t((side_of_a + 1) % 3)], d.a, d.pa);
        if(side_of_b >= 0)
          develop(twin_[std::size_t(c.b[std::size_t(side_of_b)])], c.pb[std::size_t((side_of_b + 1) % 3)], d.b, d.pb);
        d.parent = index;
        d.left = y; // going out across x -> y (the cell on its left), y is on the left
        d.right = x;
        d.cost = c.cost + std::abs(middle - entry);
        if(d.cost > 2. * reach || !is_new(d) || !overlap(d))
          continue;
        visited.insert(key);
        cells.push_back(d);
        queue.emplace(d.cost, int(cells.size()) - 1);
      }
    }
  }

private:
  // The keys of the cells parallel_arcs() has seen, in a table of open
  // addressing (linear probing, at most half full): with a node per key,
  // as in std::unordered_set, the keys took 8.6% of an atlas of boot.obj L1,
  // the rest of the search 21%.
  class Cell_keys
  {
  public:
    struct Key
    {
      int a, b;       // the least halfedges of the two triangles
      long long x, y; // the offset of the second from the first, rounded
      bool operator==(const Key& k) const { return a == k.a && b == k.b && x == k.x && y == k.y; }
    };
    explicit Cell_keys(std::size_t expected) : slots_(table_size(expected)), used_(slots_.size(), 0) {}
    bool contains(const Key& k) const { return used_[slot(k)] != 0; }
    void insert(const Key& k)
    {
      if(2 * (size_ + 1) > slots_.size())
        grow();
      const std::size_t s = slot(k);
      if(!used_[s])
      {
        slots_[s] = k;
        used_[s] = 1;
        ++size_;
      }
    }

  private:
    static std::size_t table_size(std::size_t expected)
    {
      std::size_t n = 16;
      while(n < 2 * expected)
        n *= 2;
      return n;
    }
    // splitmix64's finalizer over the four parts.
    static std::uint64_t mix(std::uint64_t h)
    {
      h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ULL;
      h = (h ^ (h >> 27)) * 0x94d049bb133111ebULL;
      return h ^ (h >> 31);
    }
    std::size_t slot(const Key& k) const
    {
      std::uint64_t h = mix(std::uint64_t(std::uint32_t(k.a)) << 32 | std::uint32_t(k.b));
      h = mix(h ^ std::uint64_t(k.x));
      h = mix(h ^ std::uint64_t(k.y));
      const std::size_t mask = slots_.size() - 1;
      std::size_t s = std::size_t(h) & mask;
      while(used_[s] && !(slots_[s] == k))
        s = (s + 1) & mask;
      return s;
    }
    void grow()
    {
      std::vector<Key> keys;
      for(std::size_t s = 0; s < slots_.size(); ++s)
        if(used_[s])
          keys.push_back(slots_[s]);
      slots_.assign(2 * slots_.size(), Key());
      used_.assign(slots_.size(), 0);
      size_ = 0;
      for(const Key& k : keys)
        insert(k);
    }
    std::vector<Key> slots_;
    std::vector<char> used_;
    std::size_t size_ = 0;
  };

  int prev(int h) const { return next_[std::size_t(next_[std::size_t(h)])]; }

  // The shortest path from the origin to `end` through the portals (each
  // seen from the origin's side: left end, right end), with a tenth of each
  // portal left out at both ends; its legs, from bend to bend.
  static std::vector<Complex> shortest_path(const std::vector<std::pair<Complex, Complex> >& portals, Complex end)
  {
    std::vector<Complex> left, right;
    for(const auto& p : portals)
    {
      left.push_back(p.first + 0.1 * (p.second - p.first));
      right.push_back(p.second + 0.1 * (p.first - p.second));
    }
    left.push_back(end);
    right.push_back(end);
    // The funnel's sides, right (0) and left (1), move in one after the
    // other; a side that would cross the other makes the other's end the
    // next bend, from which the scan starts again (a side still at the apex
    // cannot be crossed, so each bend is further along than the one before).
    std::vector<Complex> path(1, Complex(0., 0.));
    const std::vector<Complex>* ends[2] = {&right, &left};
    Complex apex(0., 0.), side[2] = {right[0], left[0]};
    std::size_t at[2] = {0, 0};
    for(std::size_t i = 1; i < left.size(); ++i)
      for(int k = 0; k < 2; ++k)
      {
        const double inwards = k == 0 ? 1. : -1.; // left of the right side, right of the left one
        const Complex p = (*ends[k])[i];
        if(inwards * cross2(side[k] - apex, p - apex) < 0.)
          continue;
        if(apex == side[k] || apex == side[1 - k] || inwards * cross2(side[1 - k] - apex, p - apex) < 0.)
        {
          side[k] = p;
          at[k] = i;
          continue;
        }
        apex = side[1 - k];
        path.push_back(apex);
        side[k] = apex;
        at[k] = at[1 - k];
        i = at[1 - k];
        break;
      }
    if(path.back() != end)
      path.push_back(end);
    std::vector<Complex> legs;
    for(std::size_t i = 1; i < path.size(); ++i)
      legs.push_back(path[i] - path[i - 1]);
    return legs;
  }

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

  // Whether the part of segment pq between the directions `right` and
  // `left` (counterclockwise, seen from the origin) comes within `reach` of
  // the origin: everything seen through that part is farther. Where round-off
  // leaves the part empty, the whole segment is measured instead.
  static bool seen_within(Complex p, Complex q, Complex right, Complex left, double reach)
  {
    const Complex d = q - p;
    double lo = 0., hi = 1.;
    bool empty = false;
    // Each side keeps the s where a + b s >= 0.
    for(const std::pair<double, double>& side : {std::make_pair(cross2(right, p), cross2(right, d)),
                                                 std::make_pair(cross2(p, left), cross2(d, left))})
    {
      const double a = side.first, b = side.second;
      if(b > 0.)
        lo = std::max(lo, -a / b);
      else if(b < 0.)
        hi = std::min(hi, -a / b);
      else if(a < 0.)
        empty = true;
    }
    if(empty || !(lo <= hi))
    {
      lo = 0.;
      hi = 1.;
    }
    const double n = std::norm(d);
    const double s = n > 0. ? std::clamp(-std::real(p * std::conj(d)) / n, lo, hi) : lo;
    return std::norm(p + s * d) <= reach * reach;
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

  // Flips edges until the triangulation is Delaunay in the flat metric
  // (the angles facing each edge add up to at most pi): the thin triangles
  // left by ear clipping have long edges, which the search for parallel
  // arcs would cross many times over.
  void make_delaunay()
  {
    std::vector<int> stack;
    std::vector<char> queued(source_.size(), 0);
    for(std::size_t v = 0; v < out_.size(); ++v)
      if(out_[v] != no_index)
        for(int h : spokes(int(v)))
        {
          stack.push_back(h);
          queued[std::size_t(h)] = 1;
        }
    const double pi = 3.14159265358979323846;
    for(std::size_t guard = 0; guard < 100 * source_.size() && !stack.empty(); ++guard)
    {
      const int h = stack.back();
      stack.pop_back();
      queued[std::size_t(h)] = 0;
      const int t = twin_[std::size_t(h)], h1 = next_[std::size_t(h)], t1 = next_[std::size_t(t)];
      const Complex b = vector_[std::size_t(h)], c = b + vector_[std::size_t(h1)], d = vector_[std::size_t(t1)];
      const double facing = std::abs(std::arg(-c / (b - c))) + std::abs(std::arg((b - d) / -d));
      if(!(facing > pi * (1. + 1e-12)) || !flip(h))
        continue;
      for(int e : {next_[std::size_t(h)], prev(h), next_[std::size_t(t)], prev(t)})
        if(!queued[std::size_t(e)])
        {
          stack.push_back(e);
          queued[std::size_t(e)] = 1;
        }
    }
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
    for(std::size_t k = 0; k < n; ++k)
    {
      if(source_[std::size_t(next_[std::size_t(star[k])])] == v)
        return false; // a loop at v
      p[k] = vector_[std::size_t(star[k])];
      border[k] = next_[std::size_t(star[k])];
    }
    // The star develops into the plane when each spoke turns left from the
    // one before (exactly) and they go around once: each turn is less than
    // pi, so the turns add up to 2 pi times the number of times the spokes
    // pass from below the real axis to on or above its positive half.
    auto upper = [](Complex z) { return z.imag() > 0. || (z.imag() == 0. && z.real() > 0.); };
    std::size_t around = 0;
    for(std::size_t k = 0; k < n; ++k)
    {
      const Complex a = p[k], b = p[(k + 1) % n];
      if(orientation_sign(Complex(0., 0.), a, b) <= 0)
        return false;
      if(!upper(a) && upper(b))
        ++around;
    }
    if(around != 1)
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
