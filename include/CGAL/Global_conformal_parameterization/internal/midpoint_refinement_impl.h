// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The definitions of the functions declared in midpoint_refinement.h (see
// internal/library_mode.h for the two ways they are compiled).

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_MIDPOINT_REFINEMENT_IMPL_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_MIDPOINT_REFINEMENT_IMPL_H

#include <CGAL/Global_conformal_parameterization/internal/midpoint_refinement.h>

#include <CGAL/Global_conformal_parameterization/internal/Topology_data.h>
#include <CGAL/Global_conformal_parameterization/internal/refined_map.h>
#include <array>
#include <limits>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

CGAL_GCP_INLINE_FUNCTION
bool refine_at_midpoints(const Topology_data& coarse, const std::vector<int>& coarse_input_face,
                         const std::vector<std::array<std::array<double, 3>, 3> >& coarse_corners,
                         Midpoint_refinement& out)
{
  const Indexed_mesh& m = coarse.mesh;
  const std::size_t nv = m.number_of_vertices, nf = m.number_of_faces;
  Indexed_mesh& r = out.topology.mesh;
  r = Indexed_mesh();
  r.number_of_vertices = nv + m.number_of_edges;
  r.number_of_faces = 4 * nf;
  r.points = m.points;
  r.points.resize(r.number_of_vertices);
  for(std::size_t e = 0; e < m.number_of_edges; ++e)
  {
    const std::array<double, 3>& p = m.points[std::size_t(m.edge_vertices[e][0])];
    const std::array<double, 3>& q = m.points[std::size_t(m.edge_vertices[e][1])];
    for(int k = 0; k < 3; ++k)
      r.points[nv + e][std::size_t(k)] = 0.5 * (p[std::size_t(k)] + q[std::size_t(k)]);
  }
  // The sub-faces' corners: (face, corner of the input face or 3 + its edge's corner).
  static constexpr int layout[4][3] = {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}, {3, 4, 5}};
  r.face_vertex.resize(12 * nf);
  for(std::size_t f = 0; f < nf; ++f)
    for(int s = 0; s < 4; ++s)
      for(int k = 0; k < 3; ++k)
      {
        const int c = layout[s][k];
        const int h = int(3 * f) + c % 3;
        r.face_vertex[12 * f + std::size_t(3 * s + k)] =
          c < 3 ? m.face_vertex[std::size_t(h)] : int(nv) + m.halfedge_edge[std::size_t(h)];
      }
  // The halves of input halfedge 3f + i: the first from its source, the second to its target.
  static constexpr int first_half[3] = {0, 4, 8}, second_half[3] = {3, 7, 2};
  static constexpr int inner[3][2] = {{1, 11}, {5, 9}, {6, 10}}; // twin pairs inside a face
  r.twin.assign(12 * nf, no_index);
  for(std::size_t f = 0; f < nf; ++f)
  {
    const int base = int(12 * f);
    for(const auto& pair : inner)
    {
      r.twin[std::size_t(base + pair[0])] = base + pair[1];
      r.twin[std::size_t(base + pair[1])] = base + pair[0];
    }
    for(int i = 0; i < 3; ++i)
    {
      const int t = m.twin[3 * f + std::size_t(i)];
      if(t == no_index)
        continue;
      const int tbase = 12 * Indexed_mesh::face_of(t), ti = t % 3;
      r.twin[std::size_t(base + first_half[i])] = tbase + second_half[ti];
      r.twin[std::size_t(base + second_half[i])] = tbase + first_half[ti];
    }
  }
  index_edges(r);

  // Each refined halfedge's value from the coarse one it halves (the value
  // goes to the half at the smaller vertex) or, inside, from the potential.
  Topology_data& t = out.topology;
  t.genus = coarse.genus;
  t.euler_characteristic = coarse.euler_characteristic;
  t.boundary_loops = coarse.boundary_loops;
  t.intersection_form = coarse.intersection_form;
  t.symplectic = coarse.symplectic;
  t.cocycles.assign(coarse.cocycles.size(), std::vector<signed char>(r.number_of_edges, 0));
  t.cocycle_supports.assign(coarse.cocycles.size(), std::vector<int>());
  t.cut.assign(r.number_of_edges, 0);
  auto coarse_value = [&](const std::vector<signed char>& z, int h) {
    return int(m.halfedge_sign[std::size_t(h)]) * int(z[std::size_t(m.halfedge_edge[std::size_t(h)])]);
  };
  for(std::size_t k = 0; k < coarse.cocycles.size(); ++k)
  {
    const std::vector<signed char>& z = coarse.cocycles[k];
    std::vector<signed char>& fine = t.cocycles[k];
    for(std::size_t f = 0; f < nf; ++f)
    {
      // The potential at the six corners: the input corners, then the midpoints.
      std::array<int, 6> phi{};
      phi[1] = coarse_value(z, int(3 * f));
      phi[2] = phi[1] + coarse_value(z, int(3 * f + 1));
      for(int i = 0; i < 3; ++i)
      {
        const int h = int(3 * f) + i;
        const bool from_source_smaller = m.halfedge_sign[std::size_t(h)] > 0;
        phi[std::size_t(3 + i)] = from_source_smaller ? phi[std::size_t((i + 1) % 3)] : phi[std::size_t(i)];
      }
      for(int s = 0; s < 4; ++s)
        for(int c = 0; c < 3; ++c)
        {
          const int h = int(12 * f) + 3 * s + c;
          const int value = phi[std::size_t(layout[s][(c + 1) % 3])] - phi[std::size_t(layout[s][c])];
          if(value < std::numeric_limits<signed char>::min() || value > std::numeric_limits<signed char>::max())
            return false;
          fine[std::size_t(r.halfedge_edge[std::size_t(h)])] =
            static_cast<signed char>(int(r.halfedge_sign[std::size_t(h)]) * value);
        }
    }
    for(std::size_t e = 0; e < r.number_of_edges; ++e)
      if(fine[e] != 0)
        t.cocycle_supports[k].push_back(int(e));
  }
  for(std::size_t h = 0; h < 3 * nf; ++h)
    if(coarse.cut[std::size_t(m.halfedge_edge[h])])
    {
      const std::size_t f = h / 3, i = h % 3;
      t.cut[std::size_t(r.halfedge_edge[12 * f + std::size_t(first_half[i])])] = 1;
      t.cut[std::size_t(r.halfedge_edge[12 * f + std::size_t(second_half[i])])] = 1;
    }

  // Where the new faces lie on the input.
  static constexpr double at[6][3] = {{1., 0., 0.}, {0., 1., 0.}, {0., 0., 1.}, {.5, .5, 0.}, {0., .5, .5}, {.5, 0., .5}};
  out.input_face.resize(4 * nf);
  out.corners.resize(4 * nf);
  for(std::size_t f = 0; f < nf; ++f)
    for(int s = 0; s < 4; ++s)
    {
      const std::size_t g = 4 * f + std::size_t(s);
      out.input_face[g] = coarse_input_face.empty() ? int(f) : coarse_input_face[f];
      for(int c = 0; c < 3; ++c)
        for(int j = 0; j < 3; ++j)
        {
          double w = 0.;
          for(int i = 0; i < 3; ++i)
            w += at[layout[s][c]][i] * (coarse_corners.empty() ? (i == j ? 1. : 0.) : coarse_corners[f][std::size_t(i)][std::size_t(j)]);
          out.corners[g][std::size_t(c)][std::size_t(j)] = w;
        }
    }
  return true;
}

CGAL_GCP_INLINE_FUNCTION
Refined_map map_on_input(const Indexed_mesh& input, const Midpoint_refinement& refinement, const Refined_map& fine)
{
  Refined_map map(input, std::vector<Complex>(3 * input.number_of_faces));
  for(std::size_t v = input.number_of_vertices; v < fine.number_of_vertices(); ++v)
    map.add_vertex();
  std::vector<Refined_map::Triangle> triangles(fine.number_of_faces());
  for(std::size_t f = 0; f < triangles.size(); ++f)
  {
    const int coarse = fine.parent(int(f));
    Refined_map::Triangle& t = triangles[f];
    t.parent = refinement.input_face[std::size_t(coarse)];
    for(int k = 0; k < 3; ++k)
    {
      const int h = int(3 * f) + k;
      t.vertex[std::size_t(k)] = fine.source(h);
      t.uv[std::size_t(k)] = fine.uv(h);
      const std::array<double, 3> w = fine.barycentric(h);
      for(int j = 0; j < 3; ++j)
      {
        double x = 0.;
        for(int i = 0; i < 3; ++i)
          x += w[std::size_t(i)] * refinement.corners[std::size_t(coarse)][std::size_t(i)][std::size_t(j)];
        t.barycentric[std::size_t(k)][std::size_t(j)] = x;
      }
    }
  }
  std::vector<int> all(input.number_of_faces);
  for(std::size_t f = 0; f < all.size(); ++f)
    all[f] = int(f);
  map.retriangulate(all, triangles);
  return map;
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_MIDPOINT_REFINEMENT_IMPL_H
