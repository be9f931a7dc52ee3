// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_REFINED_MAP_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_REFINED_MAP_H

#include <CGAL/Global_conformal_parameterization/internal/Indexed_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <complex>
#include <cstddef>
#include <unordered_map>
#include <utility>
#include <vector>

// A map to the plane that is linear on the triangles of a refinement of the
// input mesh: most triangles are input faces, the others are pieces of input
// faces (where a zero of the form was made a vertex, or a handle separator
// cut a face). Every piece knows its input face and the barycentric
// coordinates of its corners in it, so the map reads back onto the input.

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

typedef std::complex<double> Complex;

inline double cross2(Complex a, Complex b) { return a.real() * b.imag() - a.imag() * b.real(); }

// The part of the convex polygon `polygon` on the left of the line through
// a along d (the line included), in doubles, into `clipped`.
inline void clip_to_left(const std::vector<Complex>& polygon, Complex a, Complex d, std::vector<Complex>& clipped)
{
  clipped.clear();
  for(std::size_t k = 0; k < polygon.size(); ++k)
  {
    const Complex p = polygon[k], q = polygon[(k + 1) % polygon.size()];
    const double sp = cross2(d, p - a), sq = cross2(d, q - a);
    if(sp >= 0.)
      clipped.push_back(p);
    if((sp >= 0.) != (sq >= 0.))
      clipped.push_back(p + (sp / (sp - sq)) * (q - p));
  }
}

// The sign of the orientation of three plane points, exactly (the doubles
// as given, no round-off in the decision): the determinant in doubles when
// it exceeds Shewchuk's bound on its error (orient2d's first stage), CGAL's
// exact predicate otherwise.
inline int orientation_sign(Complex a, Complex b, Complex c)
{
  const double left = (b.real() - a.real()) * (c.imag() - a.imag());
  const double right = (b.imag() - a.imag()) * (c.real() - a.real());
  const double det = left - right, bound = 3.3306690738754716e-16 * (std::abs(left) + std::abs(right));
  if(det > bound)
    return 1;
  if(det < -bound)
    return -1;
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_2 Point;
  return int(CGAL::orientation(Point(a.real(), a.imag()), Point(b.real(), b.imag()), Point(c.real(), c.imag())));
}

// A vertex created inside an input face: the face and its barycentric
// coordinates, in the indexed corner order.
struct Face_point
{
  int face = no_index;
  std::array<double, 3> weights{{0., 0., 0.}};
};

// Halfedge h = 3 f + i runs from face_vertex[h] to face_vertex[next(h)], as in
// Indexed_mesh; uv[h] is the image of its source in face f.
class Refined_map
{
public:
  Refined_map() = default;

  // The input mesh itself with corner coordinates `uv` (3F).
  Refined_map(const Indexed_mesh& m, std::vector<Complex> uv)
    : input_(&m), face_vertex_(m.face_vertex), twin_(m.twin), uv_(std::move(uv)),
      piece_(m.number_of_faces, no_index), vertex_out_(m.number_of_vertices, no_index),
      input_vertices_(m.number_of_vertices)
  {
    parent_.resize(m.number_of_faces);
    for(std::size_t f = 0; f < parent_.size(); ++f)
      parent_[f] = int(f);
    for(std::size_t h = face_vertex_.size(); h-- > 0;)
      vertex_out_[std::size_t(face_vertex_[h])] = int(h);
  }

  const Indexed_mesh& input() const { return *input_; }
  std::size_t number_of_faces() const { return parent_.size(); }
  std::size_t number_of_vertices() const { return vertex_out_.size(); }
  std::size_t number_of_input_vertices() const { return input_vertices_; }

  int source(int h) const { return face_vertex_[std::size_t(h)]; }
  int target(int h) const { return face_vertex_[std::size_t(Indexed_mesh::next(h))]; }
  int twin(int h) const { return twin_[std::size_t(h)]; }
  int parent(int f) const { return parent_[std::size_t(f)]; }
  bool is_piece(int f) const { return piece_[std::size_t(f)] != no_index; }
  Complex& uv(int h) { return uv_[std::size_t(h)]; }
  Complex uv(int h) const { return uv_[std::size_t(h)]; }
  const std::vector<Complex>& uvs() const { return uv_; }
  const std::vector<int>& face_vertices() const { return face_vertex_; }
  const std::vector<int>& twins() const { return twin_; }
  int vertex_out(int v) const { return vertex_out_[std::size_t(v)]; }

  // Barycentric coordinates of corner h in the input face parent(face(h)).
  std::array<double, 3> barycentric(int h) const
  {
    const int p = piece_[std::size_t(Indexed_mesh::face_of(h))];
    std::array<double, 3> w{{0., 0., 0.}};
    if(p == no_index)
      w[std::size_t(h % 3)] = 1.;
    else
      for(int k = 0; k < 3; ++k)
        w[std::size_t(k)] = piece_corners_[std::size_t(p)][std::size_t(3 * (h % 3) + k)];
    return w;
  }

  // Where vertex v lies on the input mesh.
  Face_point location(int v) const
  {
    const int h = vertex_out_[std::size_t(v)];
    return Face_point{parent(Indexed_mesh::face_of(h)), barycentric(h)};
  }

  std::array<double, 3> point(int v) const
  {
    if(std::size_t(v) < input_vertices_)
      return input_->points[std::size_t(v)];
    const Face_point l = location(v);
    std::array<double, 3> p{{0., 0., 0.}};
    for(int i = 0; i < 3; ++i)
    {
      const std::array<double, 3>& q = input_->points[std::size_t(input_->face_vertex[std::size_t(3 * l.face + i)])];
      for(int k = 0; k < 3; ++k)
        p[std::size_t(k)] += l.weights[std::size_t(i)] * q[std::size_t(k)];
    }
    return p;
  }

  // Doubled signed area of the image of face f.
  double doubled_area(int f) const
  {
    return cross2(uv_[std::size_t(3 * f + 1)] - uv_[std::size_t(3 * f)], uv_[std::size_t(3 * f + 2)] - uv_[std::size_t(3 * f)]);
  }
  // Whether the image of face f is a counterclockwise triangle, decided exactly.
  bool is_positive(int f) const
  {
    return orientation_sign(uv_[std::size_t(3 * f)], uv_[std::size_t(3 * f + 1)], uv_[std::size_t(3 * f + 2)]) > 0;
  }

  // The halfedges leaving v, counterclockwise (from the border halfedge
  // leaving v if v is on the border).
  void corners_around(int v, std::vector<int>& corners) const
  {
    corners.clear();
    int h = vertex_out_[std::size_t(v)];
    // Turn clockwise to the border, if any: the halfedge before h is next(twin(h)).
    for(std::size_t guard = 0; guard <= face_vertex_.size(); ++guard)
    {
      const int t = twin_[std::size_t(h)];
      if(t == no_index)
        break;
      const int before = Indexed_mesh::next(t);
      if(before == vertex_out_[std::size_t(v)])
        break; // closed fan
      h = before;
    }
    const int start = h;
    do
    {
      corners.push_back(h);
      const int back = twin_[std::size_t(Indexed_mesh::prev(h))];
      if(back == no_index || corners.size() > face_vertex_.size())
        return;
      h = back;
    } while(h != start);
  }

  // Translation from the frame of face(h) to that of face(twin(h)).
  Complex transition(int h) const
  {
    const int t = twin_[std::size_t(h)];
    return 0.5 * ((uv_[std::size_t(t)] - uv_[std::size_t(Indexed_mesh::next(h))]) +
                  (uv_[std::size_t(Indexed_mesh::next(t))] - uv_[std::size_t(h)]));
  }

  // Splits the edge of halfedge h (a -> b) at a + s (b - a), 0 < s < 1, and
  // the one or two faces beside it; the map stays the same. Returns the new
  // vertex. Face(h) keeps its index as (a, q, c); the new faces are appended.
  int split_edge(int h, double s)
  {
    const int q = new_vertex();
    const int t = twin_[std::size_t(h)];
    const int hf = split_side(h, s, q);
    if(t != no_index)
    {
      const int tf = split_side(t, 1. - s, q);
      // h is now a -> q and t is b -> q; the new faces start q -> b and q -> a.
      twin_[std::size_t(h)] = 3 * tf;
      twin_[std::size_t(3 * tf)] = h;
      twin_[std::size_t(t)] = 3 * hf;
      twin_[std::size_t(3 * hf)] = t;
    }
    else
      twin_[std::size_t(3 * hf)] = no_index;
    vertex_out_[std::size_t(q)] = Indexed_mesh::next(h);
    return q;
  }

  // Splits face f at the point of barycentric coordinates w (in the face's
  // corner order, all positive) into three faces; returns the new vertex.
  int split_face(int f, const std::array<double, 3>& w)
  {
    const int p = new_vertex();
    const int h0 = 3 * f;
    std::array<int, 3> v;
    std::array<Complex, 3> z;
    std::array<std::array<double, 3>, 3> b;
    std::array<int, 3> outer;
    for(int i = 0; i < 3; ++i)
    {
      v[std::size_t(i)] = face_vertex_[std::size_t(h0 + i)];
      z[std::size_t(i)] = uv_[std::size_t(h0 + i)];
      b[std::size_t(i)] = barycentric(h0 + i);
      outer[std::size_t(i)] = twin_[std::size_t(h0 + i)];
    }
    Complex zp(0., 0.);
    std::array<double, 3> bp{{0., 0., 0.}};
    for(int i = 0; i < 3; ++i)
    {
      zp += w[std::size_t(i)] * z[std::size_t(i)];
      for(int k = 0; k < 3; ++k)
        bp[std::size_t(k)] += w[std::size_t(i)] * b[std::size_t(i)][std::size_t(k)];
    }
    // Face i (f itself for i = 0) is (v_i, v_i+1, p): halfedges v_i -> v_i+1, v_i+1 -> p, p -> v_i.
    std::array<int, 3> faces{{f, new_face(parent(f)), new_face(parent(f))}};
    for(int i = 0; i < 3; ++i)
    {
      const int g = faces[std::size_t(i)], j = (i + 1) % 3;
      set_corner(3 * g, v[std::size_t(i)], z[std::size_t(i)], b[std::size_t(i)]);
      set_corner(3 * g + 1, v[std::size_t(j)], z[std::size_t(j)], b[std::size_t(j)]);
      set_corner(3 * g + 2, p, zp, bp);
      twin_[std::size_t(3 * g)] = outer[std::size_t(i)];
      if(outer[std::size_t(i)] != no_index)
        twin_[std::size_t(outer[std::size_t(i)])] = 3 * g;
      twin_[std::size_t(3 * g + 1)] = 3 * faces[std::size_t(j)] + 2;
      twin_[std::size_t(3 * faces[std::size_t(j)] + 2)] = 3 * g + 1;
      vertex_out_[std::size_t(v[std::size_t(i)])] = 3 * g;
    }
    vertex_out_[std::size_t(p)] = 3 * f + 2;
    return p;
  }

  // Replaces faces `old_faces` of this map (a disk whose border edges the
  // patch keeps) by the faces of `patch`, whose vertex i is vertex
  // patch_vertex[i] of this map, or a new vertex if that is no_index.
  // `across[v]`, for a vertex v of the patch's border, is the halfedge of
  // this map across the border halfedge leaving v (no_index on the border
  // of the mesh).
  void replace(const std::vector<int>& old_faces, const Refined_map& patch, std::vector<int> patch_vertex,
               const std::vector<int>& across)
  {
    for(int& v : patch_vertex)
      if(v == no_index)
        v = new_vertex();
    std::vector<int> slot(patch.number_of_faces());
    for(std::size_t i = 0; i < slot.size(); ++i)
      slot[i] = i < old_faces.size() ? old_faces[i] : new_face(0);
    for(std::size_t i = 0; i < slot.size(); ++i)
    {
      const int f = slot[i];
      parent_[std::size_t(f)] = patch.parent(int(i));
      for(int k = 0; k < 3; ++k)
      {
        const int ph = int(3 * i) + k, h = 3 * f + k;
        set_corner(h, patch_vertex[std::size_t(patch.source(ph))], patch.uv(ph), patch.barycentric(ph));
        const int pt = patch.twin(ph);
        const int t = pt != no_index ? 3 * slot[std::size_t(Indexed_mesh::face_of(pt))] + pt % 3
                                     : across[std::size_t(patch.source(ph))];
        twin_[std::size_t(h)] = t;
        if(t != no_index)
          twin_[std::size_t(t)] = h;
        vertex_out_[std::size_t(face_vertex_[std::size_t(h)])] = h;
      }
    }
    // A vertex on the border of the mesh must keep its border halfedge first.
    for(std::size_t i = 0; i < slot.size(); ++i)
      for(int k = 0; k < 3; ++k)
      {
        const int h = 3 * slot[i] + k;
        if(twin_[std::size_t(h)] == no_index)
          vertex_out_[std::size_t(face_vertex_[std::size_t(h)])] = h;
      }
  }

  // A copy of faces `faces` as a separate map (a patch), with local vertex
  // numbers; `vertices` receives this map's vertex of each local vertex, and
  // `across[v]`, for a vertex v that starts a border halfedge of the patch,
  // the halfedge of this map across it (no_index on the border of the mesh).
  Refined_map extract(const std::vector<int>& faces, std::vector<int>& vertices, std::vector<int>& across) const
  {
    Refined_map patch;
    patch.input_ = input_;
    std::unordered_map<int, int> local_face, local_vertex;
    for(std::size_t i = 0; i < faces.size(); ++i)
      local_face.emplace(faces[i], int(i));
    vertices.clear();
    auto local = [&](int v) {
      const auto inserted = local_vertex.emplace(v, int(vertices.size()));
      if(inserted.second)
      {
        vertices.push_back(v);
        patch.vertex_out_.push_back(no_index);
      }
      return inserted.first->second;
    };
    std::vector<std::pair<int, int> > border; // (local source, halfedge across)
    for(std::size_t i = 0; i < faces.size(); ++i)
    {
      const int f = faces[i];
      const int g = patch.new_face(parent(f));
      for(int k = 0; k < 3; ++k)
      {
        const int h = 3 * f + k, ph = 3 * g + k;
        patch.set_corner(ph, local(face_vertex_[std::size_t(h)]), uv_[std::size_t(h)], barycentric(h));
        const int t = twin_[std::size_t(h)];
        const auto lt = t == no_index ? local_face.end() : local_face.find(Indexed_mesh::face_of(t));
        patch.twin_[std::size_t(ph)] = lt == local_face.end() ? no_index : 3 * lt->second + t % 3;
        if(lt == local_face.end())
          border.emplace_back(patch.face_vertex_[std::size_t(ph)], t);
      }
    }
    across.assign(vertices.size(), no_index);
    for(const auto& b : border)
      across[std::size_t(b.first)] = b.second;
    for(std::size_t h = patch.face_vertex_.size(); h-- > 0;)
      patch.vertex_out_[std::size_t(patch.face_vertex_[h])] = int(h);
    for(std::size_t h = 0; h < patch.face_vertex_.size(); ++h)
      if(patch.twin_[h] == no_index)
        patch.vertex_out_[std::size_t(patch.face_vertex_[h])] = int(h);
    return patch;
  }

  // A triangle to put in the map: its corners (vertices, images,
  // barycentric coordinates in `parent`), counterclockwise.
  struct Triangle
  {
    std::array<int, 3> vertex;
    std::array<Complex, 3> uv;
    std::array<std::array<double, 3>, 3> barycentric;
    int parent;
  };

  int add_vertex() { return new_vertex(); }

  // Replaces faces `old_faces` by `triangles`, which cover the same disk
  // and keep its border edges; returns the faces of the triangles (the old
  // slots first).
  std::vector<int> retriangulate(const std::vector<int>& old_faces, const std::vector<Triangle>& triangles)
  {
    std::unordered_map<long long, int> outside; // border edge (u, v) of the disk -> halfedge across
    const auto key = [](int u, int v) { return (long long)(u) << 32 | (long long)(unsigned(v)); };
    std::unordered_map<int, int> old_slot;
    for(int f : old_faces)
      old_slot.emplace(f, 0);
    for(int f : old_faces)
      for(int h = 3 * f; h < 3 * f + 3; ++h)
      {
        const int t = twin_[std::size_t(h)];
        if(t == no_index || !old_slot.count(Indexed_mesh::face_of(t)))
          outside.emplace(key(source(h), target(h)), t);
      }
    std::vector<int> faces(triangles.size());
    for(std::size_t i = 0; i < triangles.size(); ++i)
      faces[i] = i < old_faces.size() ? old_faces[i] : new_face(0);
    std::unordered_map<long long, int> inside;
    for(std::size_t i = 0; i < triangles.size(); ++i)
    {
      const Triangle& t = triangles[i];
      parent_[std::size_t(faces[i])] = t.parent;
      for(int k = 0; k < 3; ++k)
      {
        const int h = 3 * faces[i] + k;
        set_corner(h, t.vertex[std::size_t(k)], t.uv[std::size_t(k)], t.barycentric[std::size_t(k)]);
        inside.emplace(key(t.vertex[std::size_t(k)], t.vertex[std::size_t((k + 1) % 3)]), h);
      }
    }
    for(std::size_t i = 0; i < triangles.size(); ++i)
      for(int k = 0; k < 3; ++k)
      {
        const int h = 3 * faces[i] + k, u = source(h), v = target(h);
        const auto in = inside.find(key(v, u));
        int t = no_index;
        if(in != inside.end())
          t = in->second;
        else
        {
          const auto out = outside.find(key(u, v));
          t = out == outside.end() ? no_index : out->second;
          if(t != no_index)
            twin_[std::size_t(t)] = h;
        }
        twin_[std::size_t(h)] = t;
        vertex_out_[std::size_t(u)] = h;
      }
    return faces;
  }

private:
  int new_vertex()
  {
    vertex_out_.push_back(no_index);
    return int(vertex_out_.size()) - 1;
  }

  int new_face(int parent_face)
  {
    const int f = int(parent_.size());
    parent_.push_back(parent_face);
    piece_.push_back(int(piece_corners_.size()));
    piece_corners_.emplace_back();
    face_vertex_.resize(face_vertex_.size() + 3, no_index);
    twin_.resize(twin_.size() + 3, no_index);
    uv_.resize(uv_.size() + 3);
    return f;
  }

  // Makes face(h) a piece (with explicit barycentric coordinates).
  void make_piece(int f)
  {
    if(piece_[std::size_t(f)] != no_index)
      return;
    std::array<double, 9> corners{};
    for(int k = 0; k < 3; ++k)
      corners[std::size_t(4 * k)] = 1.;
    piece_[std::size_t(f)] = int(piece_corners_.size());
    piece_corners_.push_back(corners);
  }

  void set_corner(int h, int v, Complex z, const std::array<double, 3>& b)
  {
    const int f = Indexed_mesh::face_of(h);
    make_piece(f);
    face_vertex_[std::size_t(h)] = v;
    uv_[std::size_t(h)] = z;
    for(int k = 0; k < 3; ++k)
      piece_corners_[std::size_t(piece_[std::size_t(f)])][std::size_t(3 * (h % 3) + k)] = b[std::size_t(k)];
  }

  // Splits face(h) = (a, b, c), h = a -> b, at q = a + s (b - a): face(h)
  // becomes (a, q, c) and a new face (q, b, c) is returned, its halfedge
  // q -> b without a twin yet. Twins inside and on the far sides are set.
  int split_side(int h, double s, int q)
  {
    const int f = Indexed_mesh::face_of(h), n = Indexed_mesh::next(h), p = Indexed_mesh::prev(h);
    const int a = face_vertex_[std::size_t(h)], b = face_vertex_[std::size_t(n)], c = face_vertex_[std::size_t(p)];
    const Complex za = uv_[std::size_t(h)], zb = uv_[std::size_t(n)], zc = uv_[std::size_t(p)];
    const std::array<double, 3> ba = barycentric(h), bb = barycentric(n), bc = barycentric(p);
    std::array<double, 3> bq;
    for(int k = 0; k < 3; ++k)
      bq[std::size_t(k)] = (1. - s) * ba[std::size_t(k)] + s * bb[std::size_t(k)];
    const Complex zq = (1. - s) * za + s * zb;
    const int far_side = twin_[std::size_t(n)]; // b -> c's twin
    const int g = new_face(parent(f));
    // f = (a, q, c): keep slots h (a), n (q), p (c).
    set_corner(h, a, za, ba);
    set_corner(n, q, zq, bq);
    set_corner(p, c, zc, bc);
    // g = (q, b, c).
    set_corner(3 * g, q, zq, bq);
    set_corner(3 * g + 1, b, zb, bb);
    set_corner(3 * g + 2, c, zc, bc);
    twin_[std::size_t(n)] = 3 * g + 2;           // q -> c and c -> q
    twin_[std::size_t(3 * g + 2)] = n;
    twin_[std::size_t(3 * g + 1)] = far_side;    // b -> c
    if(far_side != no_index)
      twin_[std::size_t(far_side)] = 3 * g + 1;
    vertex_out_[std::size_t(a)] = h;
    vertex_out_[std::size_t(b)] = 3 * g + 1;
    vertex_out_[std::size_t(c)] = p;
    return g;
  }

  const Indexed_mesh* input_ = nullptr;
  std::vector<int> face_vertex_;
  std::vector<int> twin_;
  std::vector<Complex> uv_;
  std::vector<int> parent_;
  std::vector<int> piece_;                           // per face: index in piece_corners_, or no_index
  std::vector<std::array<double, 9> > piece_corners_; // barycentric coordinates of a piece's corners
  std::vector<int> vertex_out_;
  std::size_t input_vertices_ = 0;
};

// Cuts faces of a refined map along straight segments: the caller notes
// where each segment crosses edges (crossing()) and the chord it makes in
// each face (chord()), then cut() replaces each face holding chords by the
// convex pieces between them, each triangulated from one corner. The
// chords of a face come from segments that meet at most at their ends, so
// no three corners of a piece are collinear. Every piece lies in the face
// it was cut from: the map and the barycentric coordinates are interpolated.
class Segment_cutter
{
public:
  explicit Segment_cutter(Refined_map& map) : map_(map), first_new_vertex_(int(map.number_of_vertices())) {}

  // A new vertex where a segment crosses the edge of halfedge h at
  // parameter s from source(h): one per crossing, since a long segment may
  // cross an edge more than once.
  int crossing(int h, double s)
  {
    int u = map_.source(h), v = map_.target(h);
    if(u > v)
    {
      std::swap(u, v);
      s = 1. - s;
    }
    const int x = map_.add_vertex();
    crossings_.resize(std::size_t(x - first_new_vertex_) + 1, Crossing{no_index, no_index, 0.});
    crossings_.back() = Crossing{u, v, s};
    return x;
  }

  // A chord of face f between two of its points (corners or crossings).
  void chord(int f, int a, int b) { chords_[f].emplace_back(a, b); }

  // The crossings, each with the ends of its edge (smaller first) and its
  // parameter from the smaller end.
  template <class Function>
  void for_each_crossing(Function f) const
  {
    for(std::size_t k = 0; k < crossings_.size(); ++k)
      if(crossings_[k].u != no_index)
        f(first_new_vertex_ + int(k), crossings_[k].u, crossings_[k].v, crossings_[k].s);
  }

  // Cuts the faces with chords; `coordinates(h)` is the position of corner
  // h in the plane where the segments are straight. False if some piece is
  // not positive there (the map is then unchanged).
  template <class Coordinates>
  bool cut(Coordinates coordinates)
  {
    std::vector<int> old_faces;
    for(const auto& fc : chords_)
      old_faces.push_back(fc.first);
    std::sort(old_faces.begin(), old_faces.end());
    std::vector<Refined_map::Triangle> triangles;
    for(int f : old_faces)
      if(!cut_face(f, chords_[f], coordinates, triangles))
        return false;
    map_.retriangulate(old_faces, triangles);
    return true;
  }

private:
  struct Crossing
  {
    int u, v;  // the ends of the edge, smaller first
    double s;  // from u
  };
  // The crossing at vertex x, or null if x is not one.
  const Crossing* crossing_at(int x) const
  {
    const std::size_t k = std::size_t(x - first_new_vertex_);
    return x >= first_new_vertex_ && k < crossings_.size() && crossings_[k].u != no_index ? &crossings_[k] : nullptr;
  }

  struct Corner
  {
    Complex uv, position;
    std::array<double, 3> barycentric;
  };

  template <class Coordinates>
  bool cut_face(int f, const std::vector<std::pair<int, int> >& face_chords, Coordinates coordinates,
                std::vector<Refined_map::Triangle>& triangles) const
  {
    // The face's border with the crossings on its edges, counterclockwise.
    std::vector<int> border;
    std::unordered_map<int, Corner> corner;
    for(int k = 0; k < 3; ++k)
    {
      const int h = 3 * f + k, n = Indexed_mesh::next(h), p = map_.source(h), q = map_.target(h);
      const Corner cp{map_.uv(h), coordinates(h), map_.barycentric(h)};
      const Corner cq{map_.uv(n), coordinates(n), map_.barycentric(n)};
      border.push_back(p);
      corner[p] = cp;
      std::vector<std::pair<double, int> > on_edge;
      for(const auto& chord : face_chords)
        for(int x : {chord.first, chord.second})
        {
          const Crossing* e = crossing_at(x);
          if(e == nullptr || !((e->u == p && e->v == q) || (e->u == q && e->v == p)))
            continue;
          on_edge.emplace_back(e->u == p ? e->s : 1. - e->s, x);
        }
      std::sort(on_edge.begin(), on_edge.end());
      on_edge.erase(std::unique(on_edge.begin(), on_edge.end()), on_edge.end());
      for(const auto& e : on_edge)
      {
        border.push_back(e.second);
        Corner c;
        c.uv = (1. - e.first) * cp.uv + e.first * cq.uv;
        c.position = (1. - e.first) * cp.position + e.first * cq.position;
        for(int i = 0; i < 3; ++i)
          c.barycentric[std::size_t(i)] =
            (1. - e.first) * cp.barycentric[std::size_t(i)] + e.first * cq.barycentric[std::size_t(i)];
        corner[e.second] = c;
      }
    }
    std::vector<std::vector<int> > pieces(1, border);
    for(const auto& chord : face_chords)
    {
      bool cut = false;
      for(std::size_t i = 0; i < pieces.size() && !cut; ++i)
      {
        std::vector<int>& piece = pieces[i];
        const auto ia = std::find(piece.begin(), piece.end(), chord.first);
        const auto ib = std::find(piece.begin(), piece.end(), chord.second);
        if(ia == piece.end() || ib == piece.end())
          continue;
        std::size_t a = std::size_t(ia - piece.begin()), b = std::size_t(ib - piece.begin());
        if(a > b)
          std::swap(a, b);
        if(b == a + 1 || (a == 0 && b + 1 == piece.size()))
          return false; // the chord runs along the border
        std::vector<int> other(piece.begin() + std::ptrdiff_t(a), piece.begin() + std::ptrdiff_t(b) + 1);
        piece.erase(piece.begin() + std::ptrdiff_t(a) + 1, piece.begin() + std::ptrdiff_t(b));
        pieces.push_back(other);
        cut = true;
      }
      if(!cut)
        return false;
    }
    for(const std::vector<int>& piece : pieces)
      for(std::size_t i = 1; i + 1 < piece.size(); ++i)
      {
        Refined_map::Triangle t;
        t.vertex = {{piece[0], piece[i], piece[i + 1]}};
        t.parent = map_.parent(f);
        std::array<Complex, 3> x;
        for(int c = 0; c < 3; ++c)
        {
          const Corner& cc = corner[t.vertex[std::size_t(c)]];
          t.uv[std::size_t(c)] = cc.uv;
          t.barycentric[std::size_t(c)] = cc.barycentric;
          x[std::size_t(c)] = cc.position;
        }
        if(orientation_sign(x[0], x[1], x[2]) <= 0)
          return false;
        triangles.push_back(t);
      }
    return true;
  }

  Refined_map& map_;
  const int first_new_vertex_;
  std::vector<Crossing> crossings_; // of vertex first_new_vertex_ + k (u = no_index: not a crossing)
  std::unordered_map<int, std::vector<std::pair<int, int> > > chords_;
};

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_REFINED_MAP_H
