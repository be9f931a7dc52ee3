// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_UV_MAP_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_UV_MAP_H

#include <CGAL/Global_conformal_parameterization/internal/library_mode.h>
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

// The step of a complex 1-form along each face halfedge, in halfedge order
// (where the edges of neighbouring halfedges are mostly close): the input of
// walk_fundamental_domain(), which turns it into corner coordinates in place.
CGAL_GCP_INLINE_FUNCTION
std::vector<std::complex<double> > halfedge_steps(const Indexed_mesh& m, const Eigen::VectorXcd& form);

// Integrates a closed complex 1-form over the fundamental domain (the faces
// glued along every edge not in `cut`), by a breadth-first walk from face 0
// whose corner 0 is placed at the origin. `uv` holds the form's
// halfedge_steps() and receives one complex coordinate per corner, indexed
// like halfedges (corner h is the source of halfedge h): a face's corners
// hold its steps until the walk places it and reads them, from the cache
// lines it writes anyway, instead of fetching the form's value on a far edge
// for each face. `walk`, empty with room for F faces beforehand (so that it
// is never reallocated), receives the faces in the order they are placed;
// `placed`, if given, their number so far, stored with release order once
// each face's corners are written, for a reader that follows the walk. (A
// face the walk does not reach, which a cut graph leaves none of, would keep
// its steps.)
CGAL_GCP_INLINE_FUNCTION
void walk_fundamental_domain(const Indexed_mesh& m, const std::vector<char>& cut,
                             std::vector<std::complex<double> >& uv, std::vector<int>& walk,
                             std::atomic<std::size_t>* placed = nullptr);

// The corner coordinates of walk_fundamental_domain() alone.
CGAL_GCP_INLINE_FUNCTION
std::vector<std::complex<double> > integrate_over_fundamental_domain(
  const Indexed_mesh& m, const std::vector<char>& cut, const Eigen::VectorXcd& form);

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
  // Adds the faces face_at(i), i = first .. last - 1.
  template <class FaceAt>
  void add_faces(const Indexed_mesh& m, const std::vector<std::complex<double> >& uv, std::size_t first,
                 std::size_t last, FaceAt face_at)
  {
    const double degrees = 180. / 3.14159265358979323846;
    for(std::size_t i = first; i < last; ++i)
    {
      const std::size_t f = std::size_t(face_at(i));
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
      // s1 s2 = |det|: s2 from it, not from frobenius2 - disc, which cancels
      // to 0 on a nearly degenerate triangle (a huge Jacobian of small det).
      const double s1 = std::sqrt(0.5 * (frobenius2 + disc));
      const double qc = det != 0. ? s1 * s1 / std::abs(det) : std::numeric_limits<double>::infinity();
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

// Faces from which the distortion is measured on two threads (about 0.1 us
// per face; a thread costs about 0.05 ms).
constexpr std::size_t faces_per_distortion_thread = 20000;

// The distortion of a map measured in parts of consecutive faces (in some
// order), each part into its own sums, merged in the order of the parts: the
// result does not depend on which thread measured which part.
class Distortion_in_parts
{
public:
  static constexpr std::size_t faces_per_part = 4096;

  explicit Distortion_in_parts(std::size_t faces)
    : faces_(faces), sums_(std::max<std::size_t>(1, (faces + faces_per_part - 1) / faces_per_part))
  {}

  // Takes parts until none is left, each once the first `ready` faces cover
  // it, or once `over` is set (`ready` is then final, and the faces beyond it
  // are not measured). Several threads may call it at once.
  template <class FaceAt>
  void measure(const Indexed_mesh& m, const std::vector<std::complex<double> >& uv, FaceAt face_at,
               const std::atomic<std::size_t>& ready, const std::atomic<bool>& over)
  {
    for(std::size_t p = next_part_.fetch_add(1); p < sums_.size(); p = next_part_.fetch_add(1))
    {
      const std::size_t first = p * faces_per_part, last = std::min(first + faces_per_part, faces_);
      while(ready.load(std::memory_order_acquire) < last && !over.load(std::memory_order_acquire))
        std::this_thread::yield();
      const std::size_t end = std::min(last, ready.load(std::memory_order_acquire));
      if(first < end)
        sums_[p].add_faces(m, uv, first, end, face_at);
    }
  }

  // After every call of measure() has returned.
  Map_distortion result() const
  {
    Distortion_sums total = sums_.front();
    for(std::size_t p = 1; p < sums_.size(); ++p)
      total.merge(sums_[p]);
    return total.result();
  }

private:
  std::size_t faces_;
  std::vector<Distortion_sums> sums_;
  std::atomic<std::size_t> next_part_{0};
};

// The distortion of the map given by corner coordinates, on two threads on
// large meshes.
CGAL_GCP_INLINE_FUNCTION
Map_distortion measure_distortion(const Indexed_mesh& m, const std::vector<std::complex<double> >& uv);

// walk_fundamental_domain() of `form`, then `use(uv)` of its corner
// coordinates, and the distortion of the map, measured in parts of the walk's
// order. On large meshes a second thread takes the parts in turn as the walk
// places them (measuring a face costs more than placing it, so it seldom
// waits); once the walk is done, and `use` has run, the calling thread takes
// parts too.
template <class Use>
Map_distortion integrate_and_measure(const Indexed_mesh& m, const std::vector<char>& cut, const Eigen::VectorXcd& form,
                                     Use use)
{
  const std::size_t nf = m.number_of_faces;
  std::vector<std::complex<double> > uv = halfedge_steps(m, form);
  std::vector<int> walk;
  reserve_large(walk, nf);
  Distortion_in_parts parts(nf);
  std::atomic<std::size_t> placed(0);
  std::atomic<bool> walked(false);
  // Through the storage, which stays put, not the vector, which the walk grows.
  const int* const walk_faces = walk.data();
  auto measure = [&]() { parts.measure(m, uv, [walk_faces](std::size_t i) { return walk_faces[i]; }, placed, walked); };
  std::future<void> follower;
  if(nf >= faces_per_distortion_thread)
    follower = start_beside(measure);
  // Destroyed before `follower`: even if the walk throws, the follower is
  // told it is over before the future waits for it.
  struct Walk_end
  {
    std::atomic<bool>& walked;
    ~Walk_end() { walked.store(true, std::memory_order_release); }
  } walk_end{walked};
  walk_fundamental_domain(m, cut, uv, walk, &placed);
  walked.store(true, std::memory_order_release);
  use(std::as_const(uv));
  measure();
  if(follower.valid())
    follower.get();
  return parts.result();
}

// The image of each boundary loop under a map given by corner coordinates,
// loops in the order of their first border halfedge.
CGAL_GCP_INLINE_FUNCTION
std::vector<Boundary_image> boundary_images(const Indexed_mesh& m, const std::vector<std::complex<double> >& uv);

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#if !defined(CGAL_GCP_COMPILED_LIBRARY)
#include <CGAL/Global_conformal_parameterization/internal/uv_map_impl.h>
#endif

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_UV_MAP_H
