// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_UV_MAP_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_UV_MAP_H

#include <CGAL/Global_conformal_parameterization/quality_measures.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>
#include <CGAL/Global_conformal_parameterization/internal/large_arrays.h>
#include <CGAL/Global_conformal_parameterization/internal/second_thread.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <complex>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// Integrates a closed complex 1-form over the fundamental domain (the faces
// glued along every edge not in `cut`), by a breadth-first walk from face 0
// whose corner 0 is placed at the origin. Returns one complex coordinate per
// corner, indexed like halfedges: corner h is the source of halfedge h.
inline std::vector<std::complex<double> > integrate_over_fundamental_domain(
  const Indexed_mesh& m, const std::vector<char>& cut, const Eigen::VectorXcd& form)
{
  const std::size_t nf = m.number_of_faces;
  std::vector<std::complex<double> > uv = large_vector<std::complex<double> >(3 * nf);
  std::vector<char> placed = large_vector<char>(nf, 0);
  auto along = [&](int h) { return double(m.halfedge_sign[h]) * form[m.halfedge_edge[h]]; };
  std::vector<int> queue;
  reserve_large(queue, nf);
  uv[0] = 0.;
  uv[1] = along(0);
  uv[2] = uv[1] + along(1);
  placed[0] = 1;
  queue.push_back(0);
  for(std::size_t head = 0; head < queue.size(); ++head)
  {
    const int f = queue[head];
    for(int h = 3 * f; h < 3 * f + 3; ++h)
    {
      const int t = m.twin[h];
      if(t == no_index || cut[m.halfedge_edge[h]] || placed[Indexed_mesh::face_of(t)])
        continue;
      // t runs target(h) -> source(h): its two ends are already placed.
      uv[t] = uv[Indexed_mesh::next(h)];
      uv[Indexed_mesh::next(t)] = uv[h];
      uv[Indexed_mesh::prev(t)] = uv[Indexed_mesh::next(t)] + along(Indexed_mesh::next(t));
      placed[Indexed_mesh::face_of(t)] = 1;
      queue.push_back(Indexed_mesh::face_of(t));
    }
  }
  return uv;
}

// The unsigned angle between two plane vectors, held as dot + i |cross|,
// whose argument (in [0, pi]) it is.
struct Corner_angle
{
  double dot, cross;
  bool has_zero_vector() const { return dot == 0. && cross == 0.; }
};

inline Corner_angle corner_angle(double ax, double ay, double bx, double by)
{
  return Corner_angle{ax * bx + ay * by, std::abs(ax * by - ay * bx)};
}

// angle(p) - angle(q) with one atan2 instead of two: the argument of
// p conj(q). An angle at a zero vector counts as 0.
inline double angle_difference(const Corner_angle& p, const Corner_angle& q)
{
  if(p.has_zero_vector() || q.has_zero_vector())
    return std::atan2(p.cross, p.dot) - std::atan2(q.cross, q.dot);
  return std::atan2(p.cross * q.dot - p.dot * q.cross, p.dot * q.dot + p.cross * q.cross);
}

// Conformal factors of the faces of a map (image area over surface area):
// their range and the area-weighted standard deviation of their log.
class Area_scale_statistics
{
public:
  void add(double surface_area, double scale)
  {
    min_ = std::min(min_, scale);
    max_ = std::max(max_, scale);
    if(scale > 0.)
    {
      const double l = std::log(scale);
      log_sum_ += surface_area * l;
      log_square_sum_ += surface_area * l * l;
      area_sum_ += surface_area;
    }
  }

  void merge(const Area_scale_statistics& other)
  {
    min_ = std::min(min_, other.min_);
    max_ = std::max(max_, other.max_);
    log_sum_ += other.log_sum_;
    log_square_sum_ += other.log_square_sum_;
    area_sum_ += other.area_sum_;
  }

  void write(Map_distortion& d) const
  {
    d.area_scale_min = min_;
    d.area_scale_max = max_;
    if(area_sum_ > 0.)
    {
      const double mean = log_sum_ / area_sum_;
      d.log_area_scale_std = std::sqrt(std::max(log_square_sum_ / area_sum_ - mean * mean, 0.));
    }
  }

private:
  double min_ = std::numeric_limits<double>::infinity(), max_ = 0.;
  double log_sum_ = 0., log_square_sum_ = 0., area_sum_ = 0.;
};

// Running sums of the distortion of a set of faces.
class Distortion_sums
{
public:
  void add_faces(const Indexed_mesh& m, const std::vector<std::complex<double> >& uv, std::size_t first,
                 std::size_t last)
  {
    const double degrees = 180. / 3.14159265358979323846;
    for(std::size_t f = first; f < last; ++f)
    {
      // The surface triangle in an orthonormal frame of its plane.
      const std::array<double, 3>& p0 = m.points[m.face_vertex[3 * f]];
      const std::array<double, 3> e1 = difference(m.points[m.face_vertex[3 * f + 1]], p0);
      const std::array<double, 3> e2 = difference(m.points[m.face_vertex[3 * f + 2]], p0);
      const double l1 = std::sqrt(dot(e1, e1));
      const double x2 = dot(e1, e2) / l1;
      const std::array<double, 3> n = cross(e1, e2);
      const double y2 = std::sqrt(dot(n, n)) / l1;
      const double surface[3][2] = {{0., 0.}, {l1, 0.}, {x2, y2}};
      const std::complex<double> q1 = uv[3 * f + 1] - uv[3 * f], q2 = uv[3 * f + 2] - uv[3 * f];

      Corner_angle image[3], original[3];
      for(int c = 0; c < 3; ++c)
      {
        const int a = (c + 1) % 3, b = (c + 2) % 3;
        const std::complex<double> u = uv[3 * f + a] - uv[3 * f + c], v = uv[3 * f + b] - uv[3 * f + c];
        image[c] = corner_angle(u.real(), u.imag(), v.real(), v.imag());
        original[c] = corner_angle(surface[a][0] - surface[c][0], surface[a][1] - surface[c][1],
                                   surface[b][0] - surface[c][0], surface[b][1] - surface[c][1]);
      }
      // The angles of each triangle add up to pi (a flipped or flat image
      // included), so the three errors add up to 0: the third is minus the sum
      // of the others. Not so where an image edge is zero (its angles count as 0).
      double error[3];
      error[0] = angle_difference(image[0], original[0]);
      error[1] = angle_difference(image[1], original[1]);
      const bool image_has_zero_edge =
        image[0].has_zero_vector() || image[1].has_zero_vector() || image[2].has_zero_vector();
      error[2] = image_has_zero_edge ? angle_difference(image[2], original[2]) : -(error[0] + error[1]);
      for(double e : error)
      {
        angle_sum_ += std::abs(e) * degrees;
        d_.angle_max_deg = std::max(d_.angle_max_deg, std::abs(e) * degrees);
      }

      // Jacobian J = [q1 q2] [s1 s2]^-1 with s1 = (l1, 0), s2 = (x2, y2).
      const double j00 = q1.real() / l1, j10 = q1.imag() / l1;
      const double j01 = (q2.real() - x2 * j00) / y2, j11 = (q2.imag() - x2 * j10) / y2;
      const double det = j00 * j11 - j01 * j10;
      const double frobenius2 = j00 * j00 + j01 * j01 + j10 * j10 + j11 * j11;
      const double disc = std::sqrt(std::max(frobenius2 * frobenius2 - 4. * det * det, 0.));
      const double s1 = std::sqrt(0.5 * (frobenius2 + disc)), s2 = std::sqrt(std::max(0.5 * (frobenius2 - disc), 0.));
      const double qc = s2 > 0. ? s1 / s2 : std::numeric_limits<double>::infinity();
      qc_sum_ += qc;
      d_.qc_max = std::max(d_.qc_max, qc);
      if(det < 0.)
        ++d_.flipped_faces;
      scales_.add(0.5 * l1 * y2, std::abs(det));
      ++faces_;
    }
  }

  void merge(const Distortion_sums& other)
  {
    angle_sum_ += other.angle_sum_;
    qc_sum_ += other.qc_sum_;
    faces_ += other.faces_;
    d_.angle_max_deg = std::max(d_.angle_max_deg, other.d_.angle_max_deg);
    d_.qc_max = std::max(d_.qc_max, other.d_.qc_max);
    d_.flipped_faces += other.d_.flipped_faces;
    scales_.merge(other.scales_);
  }

  Map_distortion result() const
  {
    Map_distortion d = d_;
    d.angle_mean_deg = angle_sum_ / (3. * double(faces_));
    d.qc_mean = qc_sum_ / double(faces_);
    scales_.write(d);
    return d;
  }

private:
  Map_distortion d_;
  Area_scale_statistics scales_;
  double angle_sum_ = 0., qc_sum_ = 0.;
  std::size_t faces_ = 0;
};

// Faces from which measure_distortion() uses a second thread (measured: about
// 0.1 us per face, so 0.2M faces take 20 ms, and a thread 0.05 ms).
constexpr std::size_t faces_per_distortion_thread = 200000;

// The distortion of the map given by corner coordinates; on large meshes the
// faces are split between two threads (their sums are merged in a fixed
// order, so the result does not depend on timing).
inline Map_distortion measure_distortion(const Indexed_mesh& m, const std::vector<std::complex<double> >& uv)
{
  const std::size_t nf = m.number_of_faces;
  Distortion_sums first_half, second_half;
  if(nf < faces_per_distortion_thread)
  {
    first_half.add_faces(m, uv, 0, nf);
    return first_half.result();
  }
  std::future<void> other = start_beside([&]() { second_half.add_faces(m, uv, nf / 2, nf); });
  first_half.add_faces(m, uv, 0, nf / 2);
  other.get();
  first_half.merge(second_half);
  return first_half.result();
}

// The image of each boundary loop under a map given by corner coordinates,
// loops in the order of their first border halfedge.
inline std::vector<Boundary_image> boundary_images(const Indexed_mesh& m, const std::vector<std::complex<double> >& uv)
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

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_UV_MAP_H
