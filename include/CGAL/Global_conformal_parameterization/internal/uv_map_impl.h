// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The definitions of the functions declared in uv_map.h (see
// internal/library_mode.h for the two ways they are compiled).

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_UV_MAP_IMPL_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_UV_MAP_IMPL_H

#include <CGAL/Global_conformal_parameterization/internal/uv_map.h>

#include <CGAL/Global_conformal_parameterization/quality_measures.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>
#include <CGAL/Global_conformal_parameterization/internal/large_arrays.h>
#include <CGAL/Global_conformal_parameterization/internal/second_thread.h>
#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <complex>
#include <thread>
#include <utility>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

CGAL_GCP_INLINE_FUNCTION
std::vector<std::complex<double> > halfedge_steps(const Indexed_mesh& m, const Eigen::VectorXcd& form)
{
  std::vector<std::complex<double> > steps;
  reserve_large(steps, 3 * m.number_of_faces); // filled once, not zeroed first
  for(std::size_t h = 0; h < 3 * m.number_of_faces; ++h)
    steps.push_back(double(m.halfedge_sign[h]) * form[m.halfedge_edge[h]]);
  return steps;
}

CGAL_GCP_INLINE_FUNCTION
void walk_fundamental_domain(const Indexed_mesh& m, const std::vector<char>& cut,
                             std::vector<std::complex<double> >& uv, std::vector<int>& walk,
                             std::atomic<std::size_t>* placed)
{
  std::vector<char> reached = large_vector<char>(m.number_of_faces, 0);
  // Published every `batch` faces, not each: the reader's loads of the
  // counter would pull its cache line away from the walk at every face.
  const std::size_t batch = 1024;
  auto publish = [&]() {
    if(placed != nullptr && walk.size() % batch == 0)
      placed->store(walk.size(), std::memory_order_release);
  };
  const std::complex<double> first_step = uv[0];
  uv[2] = first_step + uv[1];
  uv[1] = first_step;
  uv[0] = 0.;
  reached[0] = 1;
  walk.push_back(0);
  publish();
  for(std::size_t head = 0; head < walk.size(); ++head)
  {
    const int f = walk[head];
    for(int h = 3 * f; h < 3 * f + 3; ++h)
    {
      const int t = m.twin[h];
      if(t == no_index || cut[m.halfedge_edge[h]] || reached[Indexed_mesh::face_of(t)])
        continue;
      // t runs target(h) -> source(h): its two ends are already placed.
      const std::complex<double> step = uv[Indexed_mesh::next(t)];
      uv[t] = uv[Indexed_mesh::next(h)];
      uv[Indexed_mesh::next(t)] = uv[h];
      uv[Indexed_mesh::prev(t)] = uv[h] + step;
      reached[Indexed_mesh::face_of(t)] = 1;
      walk.push_back(Indexed_mesh::face_of(t));
      publish();
    }
  }
  if(placed != nullptr)
    placed->store(walk.size(), std::memory_order_release);
}

CGAL_GCP_INLINE_FUNCTION
std::vector<std::complex<double> > integrate_over_fundamental_domain(
  const Indexed_mesh& m, const std::vector<char>& cut, const Eigen::VectorXcd& form)
{
  std::vector<std::complex<double> > uv = halfedge_steps(m, form);
  std::vector<int> walk;
  reserve_large(walk, m.number_of_faces);
  walk_fundamental_domain(m, cut, uv, walk);
  return uv;
}

CGAL_GCP_INLINE_FUNCTION
Map_distortion measure_distortion(const Indexed_mesh& m, const std::vector<std::complex<double> >& uv)
{
  const std::size_t nf = m.number_of_faces;
  Distortion_in_parts parts(nf);
  const std::atomic<std::size_t> ready(nf);
  const std::atomic<bool> over(true);
  auto measure = [&]() { parts.measure(m, uv, [](std::size_t i) { return i; }, ready, over); };
  std::future<void> other;
  if(nf >= faces_per_distortion_thread)
    other = start_beside(measure);
  measure();
  if(other.valid())
    other.get();
  return parts.result();
}

CGAL_GCP_INLINE_FUNCTION
std::vector<Boundary_image> boundary_images(const Indexed_mesh& m, const std::vector<std::complex<double> >& uv)
{
  std::vector<Boundary_image> images;
  for(const std::vector<int>& loop : boundary_loops(m))
  {
    Boundary_image image;
    for(int c : loop)
    {
      const std::complex<double> step = uv[Indexed_mesh::next(c)] - uv[c];
      ++image.edges;
      image.image_length += std::abs(step);
      image.vertical_deviation = std::max(image.vertical_deviation, std::abs(step.imag()));
    }
    if(image.image_length > 0.)
      image.vertical_deviation /= image.image_length / double(image.edges);
    images.push_back(image);
  }
  return images;
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_UV_MAP_IMPL_H
