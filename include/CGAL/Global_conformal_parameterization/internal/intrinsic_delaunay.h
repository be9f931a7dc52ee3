// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INTRINSIC_DELAUNAY_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INTRINSIC_DELAUNAY_H

#include <CGAL/Global_conformal_parameterization/internal/library_mode.h>
#include <CGAL/Global_conformal_parameterization/internal/Indexed_mesh.h>
#include <CGAL/Global_conformal_parameterization/internal/Topology_data.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <deque>
#include <limits>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// The intrinsic Delaunay triangulation of a mesh (Bobenko and Springborn,
// 2007): the same vertices and the same flat metric (each triangle keeps its
// shape), re-triangulated by edge flips until the two angles facing every
// interior edge sum to at most pi. Its cotangent weights are then never
// negative, and its Laplacian is the one of that metric however badly the
// input is triangulated (Fisher et al., 2007). Only edge lengths are kept:
// a flipped edge is a geodesic segment across the two triangles it replaced,
// not a straight chord in space.
//
// Edge e keeps its index through flips (a flip replaces the edge in place),
// so values on the input's edges carry over by replaying the flips: the new
// edge c -> d across the quadrilateral (a, b, c, d) is the path c -> a -> d,
// which gives a closed 1-form its value exactly (transport()).
//
// Flips that would glue a triangle to itself or join a vertex to itself
// (possible in an intrinsic triangulation, but not handled by Indexed_mesh)
// are skipped; such an edge stays non-Delaunay, and skipped_edges() counts
// them at the end.
class Intrinsic_delaunay_triangulation
{
public:
  explicit Intrinsic_delaunay_triangulation(const Indexed_mesh& m)
    : mesh_(m), length_(m.number_of_edges)
  {
    for(std::size_t e = 0; e < m.number_of_edges; ++e)
      length_[e] = std::sqrt(m.squared_length(int(e)));
    flip_to_delaunay();
    finish_mesh();
  }

  // The flipped triangulation: the input's vertices, faces and edge indices;
  // `points` are the input's and do not give the flipped edges' lengths.
  const Indexed_mesh& mesh() const { return mesh_; }
  // Per edge of mesh(): its intrinsic length.
  const std::vector<double>& lengths() const { return length_; }
  std::size_t number_of_flips() const { return flips_.size(); }
  // Interior edges left with negative weight (their flip was not possible).
  std::size_t skipped_edges() const
  {
    std::size_t count = 0;
    const std::vector<double> star = cotangent_star();
    for(std::size_t e = 0; e < mesh_.number_of_edges; ++e)
      count += std::size_t(!mesh_.is_border_edge(int(e)) && star[e] < -delaunay_tolerance);
    return count;
  }

  // The diagonal Hodge star (cot alpha + cot beta) / 2 per edge of mesh(),
  // from the intrinsic lengths.
  std::vector<double> cotangent_star() const
  {
    std::vector<double> star(mesh_.number_of_edges, 0.);
    for(std::size_t h = 0; h < 3 * mesh_.number_of_faces; ++h)
      star[std::size_t(mesh_.halfedge_edge[h])] += 0.5 * cotangent_facing(int(h));
    return star;
  }

  // The values of a closed 1-form on mesh()'s edges, from its values
  // `form[e]` on the input's edges (each oriented from its smaller to its
  // larger vertex index, as Indexed_mesh orients them). Exact in integers.
  template <class T>
  std::vector<T> transport(std::vector<T> form) const
  {
    for(const Flip& f : flips_)
      form[std::size_t(f.edge)] = T(f.sign) * (T(f.first_sign) * form[std::size_t(f.first)] +
                                               T(f.second_sign) * form[std::size_t(f.second)]);
    return form;
  }

private:
  // Below this, the angle sum of an edge exceeds pi by more than round-off.
  static constexpr double delaunay_tolerance = 1e-12;

  // The edge `edge` became c -> d, whose value is that of c -> a (`first`)
  // plus that of a -> d (`second`); the signs orient each edge.
  struct Flip
  {
    int edge, first, second;
    int sign, first_sign, second_sign;
  };

  static int orientation_sign(int from, int to) { return from < to ? 1 : -1; }

  int halfedge_edge(int h) const { return mesh_.halfedge_edge[std::size_t(h)]; }
  double length(int h) const { return length_[std::size_t(halfedge_edge(h))]; }

  // The cotangent of the angle of face(h) facing halfedge h.
  double cotangent_facing(int h) const
  {
    const double a = length(h), b = length(Indexed_mesh::next(h)), c = length(Indexed_mesh::prev(h));
    return (b * b + c * c - a * a) / (4. * triangle_area(a, b, c));
  }

  // Heron's formula in the order that keeps its digits (Kahan).
  static double triangle_area(double a, double b, double c)
  {
    if(a < b) std::swap(a, b);
    if(a < c) std::swap(a, c);
    if(b < c) std::swap(b, c);
    const double q = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
    return 0.25 * std::sqrt(std::max(q, 0.));
  }

  bool is_delaunay(int e) const
  {
    const int h = mesh_.edge_halfedge[std::size_t(e)];
    const int t = mesh_.twin[std::size_t(h)];
    return t == no_index || cotangent_facing(h) + cotangent_facing(t) >= -delaunay_tolerance;
  }

  // Flips edge e if the flip keeps a triangulation Indexed_mesh can hold.
  bool flip(int e)
  {
    std::vector<int>& fv = mesh_.face_vertex;
    std::vector<int>& twin = mesh_.twin;
    std::vector<int>& he = mesh_.halfedge_edge;
    const int h = mesh_.edge_halfedge[std::size_t(e)], t = twin[std::size_t(h)];
    const int f = Indexed_mesh::face_of(h), g = Indexed_mesh::face_of(t);
    if(f == g)
      return false;
    // Face f is (a, b, c) from h, face g is (b, a, d) from t.
    const int h1 = Indexed_mesh::next(h), h2 = Indexed_mesh::prev(h);
    const int t1 = Indexed_mesh::next(t), t2 = Indexed_mesh::prev(t);
    const int a = fv[std::size_t(h)], b = fv[std::size_t(h1)], c = fv[std::size_t(h2)], d = fv[std::size_t(t2)];
    const std::array<int, 4> outer{{twin[std::size_t(h2)], twin[std::size_t(t1)], twin[std::size_t(t2)],
                                    twin[std::size_t(h1)]}};
    for(int o : outer)
      if(o != no_index && (Indexed_mesh::face_of(o) == f || Indexed_mesh::face_of(o) == g))
        return false;
    if(c == d)
      return false;
    // Lay the two triangles out in the plane: a = (0, 0), b = (l_ab, 0), c
    // above, d below; the new length is |c - d|.
    const double ab = length_[std::size_t(e)];
    const double ca = length(h2), bc = length(h1), ad = length(t1), db = length(t2);
    const double cx = (ab * ab + ca * ca - bc * bc) / (2. * ab), cy = 2. * triangle_area(ab, bc, ca) / ab;
    const double dx = (ab * ab + ad * ad - db * db) / (2. * ab), dy = -2. * triangle_area(ab, db, ad) / ab;
    const double cd = std::hypot(cx - dx, cy - dy);
    if(!(cd > 0.) || !std::isfinite(cd))
      return false;

    const int e_ca = he[std::size_t(h2)], e_ad = he[std::size_t(t1)], e_db = he[std::size_t(t2)], e_bc = he[std::size_t(h1)];
    flips_.push_back(Flip{e, e_ca, e_ad, orientation_sign(c, d), orientation_sign(c, a), orientation_sign(a, d)});
    length_[std::size_t(e)] = cd;
    // Face f becomes (c, a, d), face g (d, b, c); the new edge is the third
    // halfedge of each.
    const int F = 3 * f, G = 3 * g;
    const std::array<int, 6> vertex{{c, a, d, d, b, c}};
    const std::array<int, 6> edge{{e_ca, e_ad, e, e_db, e_bc, e}};
    const std::array<int, 6> across{{outer[0], outer[1], G + 2, outer[2], outer[3], F + 2}};
    for(int i = 0; i < 6; ++i)
    {
      const std::size_t slot = std::size_t(i < 3 ? F + i : G + i - 3);
      fv[slot] = vertex[std::size_t(i)];
      he[slot] = edge[std::size_t(i)];
      twin[slot] = across[std::size_t(i)];
      if(across[std::size_t(i)] != no_index && i % 3 != 2)
        twin[std::size_t(across[std::size_t(i)])] = int(slot);
      mesh_.edge_halfedge[std::size_t(edge[std::size_t(i)])] = int(slot);
    }
    return true;
  }

  void flip_to_delaunay()
  {
    const std::size_t ne = mesh_.number_of_edges;
    std::deque<int> queue;
    std::vector<char> queued(ne, 1);
    for(std::size_t e = 0; e < ne; ++e)
      queue.push_back(int(e));
    // Each flip lowers the Dirichlet energy of every function (Rippa), so the
    // loop ends; the cap only guards against round-off cycling.
    const std::size_t cap = 100 * ne + 1000;
    while(!queue.empty() && flips_.size() < cap)
    {
      const int e = queue.front();
      queue.pop_front();
      queued[std::size_t(e)] = 0;
      if(is_delaunay(e) || !flip(e))
        continue;
      const int h = mesh_.edge_halfedge[std::size_t(e)];
      for(int k : {Indexed_mesh::next(h), Indexed_mesh::prev(h), Indexed_mesh::next(mesh_.twin[std::size_t(h)]),
                   Indexed_mesh::prev(mesh_.twin[std::size_t(h)])})
      {
        const int neighbor = halfedge_edge(k);
        if(!queued[std::size_t(neighbor)])
        {
          queued[std::size_t(neighbor)] = 1;
          queue.push_back(neighbor);
        }
      }
    }
  }

  // The arrays that depend on the connectivity: signs, endpoints, and a
  // halfedge out of each vertex (the border one where there is one).
  void finish_mesh()
  {
    const std::size_t nh = mesh_.face_vertex.size();
    for(std::size_t h = 0; h < nh; ++h)
    {
      const int a = mesh_.source(int(h)), b = mesh_.target(int(h));
      mesh_.halfedge_sign[h] = static_cast<signed char>(orientation_sign(a, b));
      mesh_.edge_vertices[std::size_t(mesh_.halfedge_edge[h])] = {{std::min(a, b), std::max(a, b)}};
    }
    std::fill(mesh_.vertex_halfedge.begin(), mesh_.vertex_halfedge.end(), no_index);
    for(std::size_t h = 0; h < nh; ++h)
    {
      int& out = mesh_.vertex_halfedge[std::size_t(mesh_.face_vertex[h])];
      if(out == no_index || mesh_.twin[h] == no_index)
        out = int(h);
    }
  }

  Indexed_mesh mesh_;
  std::vector<double> length_;
  std::vector<Flip> flips_;
};

// The homology of `topology` carried onto the intrinsic Delaunay
// triangulation `idt` of its mesh, for the harmonic forms: the mesh, the
// cocycles (transported exactly, as integers) and their supports, the
// intersection form and the symplectic basis. False if a transported
// cocycle value does not fit the cocycles' type (an edge of the
// triangulation crossing a cut loop more than 127 times).
CGAL_GCP_INLINE_FUNCTION
bool transport_homology(const Intrinsic_delaunay_triangulation& idt, const Topology_data& topology,
                        Topology_data& flipped);

// What the forms are solved on with the intrinsic Delaunay Laplacian: the
// homology of `topology` carried onto the intrinsic Delaunay triangulation of
// its mesh (transport_homology()), in `flipped`, that triangulation's
// cotangent star and its number of flips. False as transport_homology().
CGAL_GCP_INLINE_FUNCTION
bool intrinsic_delaunay_homology(const Topology_data& topology, Topology_data& flipped,
                                std::vector<double>& star, std::size_t& flips);

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#if !defined(CGAL_GCP_COMPILED_LIBRARY)
#include <CGAL/Global_conformal_parameterization/internal/intrinsic_delaunay_impl.h>
#endif

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INTRINSIC_DELAUNAY_H
