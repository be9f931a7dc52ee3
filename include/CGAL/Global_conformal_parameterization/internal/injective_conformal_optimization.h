// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INJECTIVE_CONFORMAL_OPTIMIZATION_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INJECTIVE_CONFORMAL_OPTIMIZATION_H

#include <CGAL/Global_conformal_parameterization/internal/library_mode.h>
#include <CGAL/Global_conformal_parameterization/internal/Indexed_mesh.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>
#include <CGAL/Global_conformal_parameterization/internal/image_orientation.h>
#include <CGAL/Global_conformal_parameterization/sparse_solvers.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// Minimization of the conformal distortion of a map of a triangle mesh to
// the plane or to the unit sphere.
//
// The distortion of a face is sigma1 / sigma2 + sigma2 / sigma1, the
// singular values being those of the linear map from the surface triangle
// to its image (in the plane, or the chord triangle on the sphere): 2 for a
// similarity, and without bound as the image flattens. In terms of the Gram
// matrix (a, b; b, d) of two edges of the surface triangle, of area A, and
// the image edges e1, e2, it is c L / A' with c = 1 / (2 A),
// L = d |e1|^2 - 2 b e1.e2 + a |e2|^2 and A' = |e1 x e2| (twice the image
// area). The energy is its mean weighted by the surface areas.
//
// Two uses:
// - keeping a map one-to-one (`barrier`): from a map whose faces all turn
//   the right way, the steps never go past the first time, along the segment
//   from the current points, at which an image triangle flattens (on the
//   sphere: at which its chord plane reaches the centre). The orientation
//   along the segment is a polynomial of degree 3 in the step length, whose
//   first positive root is found by bisection between its critical points;
//   the points after a step are also checked with exact predicates, and a
//   step that fails the check is halved. The map thus passes through maps
//   that all are one-to-one: on a closed surface the degree cannot change,
//   and with a convex boundary held fixed no fold can appear. On the sphere
//   a share of 1/64 of the energy measures the image area signed, as
//   det(x0, e1, e2) (twice the chord triangle's area times the distance of
//   its plane to the centre), a barrier against a chord plane reaching the
//   centre, which turns a large chord triangle over without flattening it.
// - untangling (`untangle`): from a map with some faces turned over, the
//   area A'' = det(p0, e1, e2) (p0 = x0 on the sphere, (0, 0, 1) in the
//   plane) is used signed, and 1 / q with q = A'' / (c L) is replaced by
//   1 / chi(q) with chi(q) = (q + sqrt(eps^2 + q^2)) / 2, finite for every
//   q (Garanzha, Kaporin, Kudryavtseva, Protais, Ray, Sokolov, "Foldover-free
//   maps in 50 lines of code", ACM TOG 2021); eps shrinks from step to step
//   until every face turns the right way. Nothing is guaranteed: the caller
//   checks the result.
//
// The steps are projected Newton steps (each face's Hessian made positive
// semi-definite, and a relative damping for the directions the energy does
// not see: translations, rotations, Moebius transformations), taken in the
// tangent planes of the vertices; on the sphere each point is then put back
// on it, which does not change the sign of any orientation.

// The surface triangle of a face: Gram matrix of its edges from corner 0,
// and its share of the total area.
struct Conformal_energy_face
{
  double a = 0., b = 0., d = 0.;      // |e1|^2, e1.e2, |e2|^2
  double inverse_twice_area = 0.;     // 1 / (2 A)
  double weight = 0.;                 // A / total area
};

CGAL_GCP_INLINE_FUNCTION
std::vector<Conformal_energy_face> conformal_energy_faces(const Indexed_mesh& m);

typedef Eigen::Matrix<double, 6, 1> Vector6;
typedef Eigen::Matrix<double, 6, 6> Matrix6;
typedef Eigen::Matrix<double, 9, 1> Vector9;
typedef Eigen::Matrix<double, 9, 9> Matrix9;

// A function of the variables (x0, e1, e2) of a face (9 numbers), with its
// gradient and Hessian when they are asked for.
struct Face_function
{
  double value = 0.;
  Vector9 gradient = Vector9::Zero();
  Matrix9 hessian = Matrix9::Zero();
};

// The cross-product matrix [a]x, with [a]x b = a x b.
inline Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& a)
{
  Eigen::Matrix3d m;
  m << 0., -a[2], a[1], a[2], 0., -a[0], -a[1], a[0], 0.;
  return m;
}

// The distortion term weight psi(q), q = area / (c L), psi(q) = 1 / q
// (epsilon = 0, where q > 0 is required) or 1 / chi(q) (see above), added
// to `value` and, if given, to the derivatives.
CGAL_GCP_INLINE_FUNCTION
bool add_distortion(double weight, double c, const Face_function& l, const Face_function& area,
                    double epsilon, bool derivatives, Face_function& f);

// How the distortion of a face is measured (see the comment at the top).
struct Distortion_measure
{
  Image_surface surface = Image_surface::PLANE;
  double untangling_epsilon = 0.; // 0: the barrier
  double radial_share = 1. / 64.; // sphere, barrier: the share measured with det(x0, e1, e2)
};

// The weighted distortion of one face whose image has corners x0, x1, x2,
// with its derivatives with respect to (x0, e1, e2) if asked. False (and an
// infinite value) for a face that the barrier forbids.
CGAL_GCP_INLINE_FUNCTION
bool face_distortion(const Conformal_energy_face& r, const Distortion_measure& measure, const Point_array& x0,
                     const Point_array& x1, const Point_array& x2, bool derivatives, Face_function& f);

CGAL_GCP_INLINE_FUNCTION
double conformal_energy(const Indexed_mesh& m, const std::vector<Conformal_energy_face>& faces,
                        const Distortion_measure& measure, const std::vector<Point_array>& x);

// The least q = det(p0, e1, e2) / (c L) over the faces (see the comment at
// the top): 1/2 for a similarity, negative for a face turned over.
CGAL_GCP_INLINE_FUNCTION
double smallest_normalized_area(const Indexed_mesh& m, const std::vector<Conformal_energy_face>& faces,
                                Image_surface surface, const std::vector<Point_array>& x);

// The mean distortion sigma1/sigma2 + sigma2/sigma1 of a map whose faces all
// turn the right way (2 for a conformal map), infinite otherwise: the figure
// reported to users.
CGAL_GCP_INLINE_FUNCTION
double mean_conformal_distortion(const Indexed_mesh& m, Image_surface surface, const std::vector<Point_array>& x);

// The first t in (0, 1] at which c0 + c1 t + c2 t^2 + c3 t^3 vanishes, given
// c0 > 0, or infinity if it stays positive there: bisection on the first
// interval between critical points where it changes sign.
CGAL_GCP_INLINE_FUNCTION
double first_positive_root(double c0, double c1, double c2, double c3);

inline double determinant(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c)
{
  return dot(a, cross(b, c));
}

// The largest step length in (0, 1] along which no image triangle of a face
// touched by `step` becomes flat (infinity if none does in [0, 1]), 0 if one
// is flat already. `step[v]` is the displacement of vertex v for a step of
// length 1.
CGAL_GCP_INLINE_FUNCTION
double largest_safe_step(const Indexed_mesh& m, Image_surface surface, const std::vector<Point_array>& x,
                         const std::vector<Point_array>& step);

// An orthonormal basis of the plane in which a vertex at x moves.
CGAL_GCP_INLINE_FUNCTION
std::array<Point_array, 2> tangent_basis(Image_surface surface, const Point_array& x);

// The solver's matrix type holding `s` (both triangles given).
template <class Matrix>
Matrix matrix_from_eigen(const Eigen::SparseMatrix<double>& s)
{
  if constexpr(Wraps_eigen_matrix<Matrix>::value)
    return Matrix(s);
  else
  {
    Matrix a(int(s.rows()), int(s.cols()));
    for(int c = 0; c < s.outerSize(); ++c)
      for(Eigen::SparseMatrix<double>::InnerIterator it(s, c); it; ++it)
        a.add_coef(int(it.row()), int(it.col()), it.value());
    return a;
  }
}

// Solves the damped Newton systems of one descent. Their sparsity pattern is
// the same at every step, so a solver whose symbolic analysis runs apart
// (Has_pattern_analysis) orders the matrix once and only refactorizes.
template <class SolverTraits>
class Newton_system_solver
{
public:
  explicit Newton_system_solver(SolverTraits& solver) : solver_(solver) {}

  // Solves a d = b; false when the factorization or the solve fails.
  bool solve(const Eigen::SparseMatrix<double>& a, const Eigen::VectorXd& b, Eigen::VectorXd& d)
  {
    typedef typename SolverTraits::Matrix Matrix;
    typedef typename SolverTraits::NT NT;
    Matrix matrix = matrix_from_eigen<Matrix>(a);
    d.resize(b.size());
    if constexpr(Has_pattern_analysis<SolverTraits>::value)
    {
      // info() is read after factorize() only: Eigen's SparseLU leaves it
      // unset by analyzePattern().
      if(!analyzed_)
        solver_.solver().analyzePattern(matrix.eigen_object());
      solver_.solver().factorize(matrix.eigen_object());
      analyzed_ = solver_.solver().info() == Eigen::Success;
      return analyzed_ && solve_columns(solver_, NT(1), b, d);
    }
    else
    {
      typedef typename SolverTraits::Vector Vector;
      NT denominator = 1;
      Vector rhs(b.size()), x(b.size());
      for(Eigen::Index i = 0; i < b.size(); ++i)
        rhs[i] = b[i];
      if(!solver_.factor(matrix, denominator) || !solver_.linear_solver(rhs, x))
        return false;
      for(Eigen::Index i = 0; i < b.size(); ++i)
        d[i] = double(x[i] / denominator);
      return true;
    }
  }

private:
  SolverTraits& solver_;
  bool analyzed_ = false;
};

// What minimize_conformal_energy() did.
struct Conformal_energy_descent
{
  int iterations = 0;
  bool converged = false; // the relative decrease fell below the tolerance (barrier), or all faces turn the right way (untangling)
};

// How minimize_conformal_energy() runs.
struct Conformal_energy_settings
{
  Image_surface surface = Image_surface::PLANE;
  bool untangle = false;      // else the barrier, which needs a start whose faces all turn the right way
  int max_iterations = 100;
  double tolerance = 1e-7;    // barrier: stop when a step lowers the energy by less than this fraction
};

// Lowers the conformal energy of the map `x` (unit vectors on the sphere,
// or points with a third coordinate 0 in the plane); vertices with
// `fixed[v]` do not move. With the barrier, `x` stays a map with every face
// positively oriented (exactly); untangling stops as soon as it is one.
template <class SolverTraits>
Conformal_energy_descent minimize_conformal_energy(const Indexed_mesh& m, const std::vector<char>& fixed,
                                                   SolverTraits& solver, const Conformal_energy_settings& settings,
                                                   std::vector<Point_array>& x)
{
  const Image_surface surface = settings.surface;
  const std::size_t nv = m.number_of_vertices;
  const std::vector<Conformal_energy_face> faces = conformal_energy_faces(m);
  std::vector<int> unknown(nv, no_index);
  int n = 0;
  for(std::size_t v = 0; v < nv; ++v)
    if(!fixed[v])
    {
      unknown[v] = n;
      n += 2;
    }
  Conformal_energy_descent report;
  if(settings.untangle && count_image_orientations(m, surface, x).all_positive())
  {
    report.converged = true;
    return report;
  }
  Distortion_measure measure;
  measure.surface = surface;
  measure.untangling_epsilon = settings.untangle ? 0.1 : 0.;
  double energy = conformal_energy(m, faces, measure, x);
  if(n == 0 || !std::isfinite(energy))
    return report;

  double damping = 1e-9; // relative to the mean diagonal of the Hessian
  std::vector<std::array<Point_array, 2> > basis(nv);
  std::vector<Eigen::Triplet<double> > triplets;
  Eigen::VectorXd gradient(n), d(n);
  Newton_system_solver<SolverTraits> newton(solver);
  std::vector<Point_array> step(nv), trial(nv);
  double stalled_worst = -std::numeric_limits<double>::infinity();
  int stalled_since = 0;
  Face_function f;
  for(report.iterations = 0; report.iterations < settings.max_iterations;)
  {
    for(std::size_t v = 0; v < nv; ++v)
      basis[v] = tangent_basis(surface, x[v]);
    triplets.clear();
    gradient.setZero();
    for(std::size_t fi = 0; fi < m.number_of_faces; ++fi)
    {
      const int* corner = &m.face_vertex[3 * fi];
      face_distortion(faces[fi], measure, x[std::size_t(corner[0])], x[std::size_t(corner[1])],
                      x[std::size_t(corner[2])], true, f);
      // d(x0, e1, e2) / d(tangent coordinates of the three corners).
      Eigen::Matrix<double, 9, 6> chain = Eigen::Matrix<double, 9, 6>::Zero();
      for(int i = 0; i < 3; ++i)
      {
        const std::size_t v = std::size_t(corner[i]);
        if(fixed[v])
          continue;
        for(int j = 0; j < 2; ++j)
          for(int k = 0; k < 3; ++k)
          {
            const double t = basis[v][std::size_t(j)][std::size_t(k)];
            if(i == 0)
            {
              chain(k, 2 * i + j) = t;
              chain(3 + k, 2 * i + j) = -t;
              chain(6 + k, 2 * i + j) = -t;
            }
            else
              chain(3 * i + k, 2 * i + j) = t;
          }
      }
      const Vector6 g = chain.transpose() * f.gradient;
      const Matrix6 h = chain.transpose() * f.hessian * chain;
      Eigen::SelfAdjointEigenSolver<Matrix6> eigen(h);
      const Matrix6 projected = eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.).asDiagonal() *
                                eigen.eigenvectors().transpose();
      for(int i = 0; i < 3; ++i)
      {
        const int ri = unknown[std::size_t(corner[i])];
        if(ri == no_index)
          continue;
        gradient[ri] += g[2 * i];
        gradient[ri + 1] += g[2 * i + 1];
        for(int j = 0; j < 3; ++j)
        {
          const int rj = unknown[std::size_t(corner[j])];
          if(rj == no_index)
            continue;
          for(int a = 0; a < 2; ++a)
            for(int b = 0; b < 2; ++b)
              triplets.emplace_back(ri + a, rj + b, projected(2 * i + a, 2 * j + b));
        }
      }
    }
    Eigen::SparseMatrix<double> hessian(n, n);
    hessian.setFromTriplets(triplets.begin(), triplets.end());
    double mean_diagonal = 0.;
    for(int i = 0; i < n; ++i)
      mean_diagonal += hessian.coeff(i, i);
    mean_diagonal = mean_diagonal > 0. ? mean_diagonal / n : 1.;

    // Solve (H + damping) d = -g; more damping when the factorization or the
    // step fails.
    bool stepped = false;
    double decrease = 0.;
    while(!stepped && damping < 1e6)
    {
      Eigen::SparseMatrix<double> damped = hessian;
      for(int i = 0; i < n; ++i)
        damped.coeffRef(i, i) += damping * mean_diagonal;
      if(!newton.solve(damped, -gradient, d))
      {
        damping *= 100.;
        continue;
      }
      const double slope = d.dot(gradient);
      if(!(slope < 0.))
      {
        damping *= 100.;
        continue;
      }
      for(std::size_t v = 0; v < nv; ++v)
      {
        step[v] = Point_array{{0., 0., 0.}};
        const int r = unknown[v];
        if(r == no_index)
          continue;
        for(int k = 0; k < 3; ++k)
          step[v][std::size_t(k)] = d[r] * basis[v][0][std::size_t(k)] +
                                    d[r + 1] * basis[v][1][std::size_t(k)];
      }
      double t = 1.;
      if(!settings.untangle)
      {
        const double safe = largest_safe_step(m, surface, x, step);
        t = safe > 1. ? 1. : 0.9 * safe;
      }
      for(; t > 1e-12; t *= 0.5)
      {
        for(std::size_t v = 0; v < nv; ++v)
        {
          for(int k = 0; k < 3; ++k)
            trial[v][std::size_t(k)] = x[v][std::size_t(k)] + t * step[v][std::size_t(k)];
          if(surface == Image_surface::UNIT_SPHERE)
          {
            const double norm = std::sqrt(dot(trial[v], trial[v]));
            for(double& c : trial[v])
              c /= norm;
          }
        }
        const double trial_energy = conformal_energy(m, faces, measure, trial);
        if(!(trial_energy <= energy + 1e-4 * t * slope))
          continue;
        if(!settings.untangle && !count_image_orientations(m, surface, trial).all_positive())
          continue;
        decrease = energy - trial_energy;
        x.swap(trial);
        energy = trial_energy;
        stepped = true;
        break;
      }
      if(stepped)
        damping = std::max(damping * 0.1, 1e-12);
      else
        damping *= 100.;
    }
    if(!stepped)
      break;
    ++report.iterations;
    if(settings.untangle)
    {
      if(count_image_orientations(m, surface, x).all_positive())
      {
        report.converged = true;
        break;
      }
      // Garanzha et al.'s rule: eps such that the worst face's chi shrinks by
      // the factor (1 - sigma), sigma the relative decrease of the step.
      const double sigma = std::max(decrease / (energy + decrease), 0.1);
      const double worst = smallest_normalized_area(m, faces, surface, x);
      const double e = measure.untangling_epsilon;
      const double mu = (1. - sigma) * 0.5 * (worst + std::sqrt(e * e + worst * worst));
      measure.untangling_epsilon = worst < mu ? 2. * std::sqrt(mu * (mu - worst)) : 1e-12;
      // Give up when the worst face has not come a tenth nearer to turning
      // the right way in 10 steps.
      if(worst > 0.9 * stalled_worst)
      {
        stalled_worst = worst;
        stalled_since = report.iterations;
      }
      else if(report.iterations - stalled_since >= 10)
        break;
      energy = conformal_energy(m, faces, measure, x);
    }
    else if(decrease < settings.tolerance * energy)
    {
      report.converged = true;
      break;
    }
  }
  return report;
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#if !defined(CGAL_GCP_COMPILED_LIBRARY)
#include <CGAL/Global_conformal_parameterization/internal/injective_conformal_optimization_impl.h>
#endif

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INJECTIVE_CONFORMAL_OPTIMIZATION_H
