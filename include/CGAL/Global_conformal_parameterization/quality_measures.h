// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_QUALITY_MEASURES_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_QUALITY_MEASURES_H

#include <cstddef>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationForms
/// How far the computed forms are from the identities they satisfy in the
/// smooth setting, so that a caller can see how much to trust a result.
struct Form_residuals
{
  /// Largest \f$|d\omega|\f$ on a face, relative to the largest edge value of the face.
  double closedness = 0.;
  /// Largest \f$|d_0^T \star_1 \omega|\f$ at a vertex, relative to the sum of the absolute values of its
  /// terms, or to the mean of these sums over the vertices where that is larger (at a zero of a form the
  /// terms are small, and the ratio to their sum would be round-off over round-off).
  double coclosedness = 0.;
  /// \f$\max |W - K|\f$, W the wedge matrix of the harmonic forms, K the exact intersection form
  /// (W depends on the cohomology classes only: this measures round-off).
  double intersection_form = 0.;
  /// \f$\|G' - G'^T\|_F / \|G'\|_F\f$ for the Gram matrix computed as
  /// \f$G'_{kl} = \langle \zeta_k, \omega_l \rangle\f$ from the integer cocycles \f$\zeta_k\f$:
  /// it equals \f$\langle \omega_k, \omega_l \rangle\f$, symmetric, for exactly co-closed forms
  /// (the Gram matrix reported is the symmetric part).
  double gram_symmetry = 0.;
  /// \f$\|\Lambda^2 + I\|_F / \|I\|_F\f$, \f$\|I\|_F = \sqrt{2g}\f$ (falls at second order under refinement).
  double conjugate = 0.;
  /// \f$\|\Omega - \Omega^T\|_F / \|\Omega\|_F\f$.
  double period_symmetry = 0.;
  /// Smallest eigenvalue of the symmetric part of \f$\mathrm{Im}\,\Omega\f$ (must be positive).
  double im_period_min_eigenvalue = 0.;
  /// Bordered meshes: how far the real parts are from mirror-symmetric and the
  /// conjugates from mirror-antisymmetric (relative), and the action of the mirror
  /// on cohomology from an integer matrix; 0 for closed meshes.
  double mirror_symmetry = 0.;
};

/// \ingroup PkgGlobalConformalParameterizationForms
/// Distortion of a map to the plane given by corner coordinates.
struct Map_distortion
{
  double angle_mean_deg = 0.;     ///< Mean over corners of the angle error, in degrees.
  double angle_max_deg = 0.;      ///< Largest angle error, in degrees.
  double qc_mean = 0.;            ///< Mean over faces of the quasi-conformal distortion \f$\sigma_1/\sigma_2\f$.
  double qc_max = 0.;             ///< Largest \f$\sigma_1/\sigma_2\f$.
  double area_scale_min = 0.;     ///< Smallest conformal factor (image area / surface area).
  double area_scale_max = 0.;     ///< Largest conformal factor.
  double log_area_scale_std = 0.; ///< Area-weighted standard deviation of the log of the conformal factor.
  std::size_t flipped_faces = 0;  ///< Faces mapped with reversed orientation.
};

/// \ingroup PkgGlobalConformalParameterizationForms
/// How one boundary loop of a bordered mesh is mapped by a holomorphic form
/// whose real part is mirror-symmetric: every boundary edge should map to a
/// horizontal segment.
struct Boundary_image
{
  std::size_t edges = 0;          ///< Number of edges of the loop.
  double image_length = 0.;       ///< Sum of the lengths of the images of its edges.
  /// Largest \f$|\Delta \mathrm{Im}|\f$ of an edge image, over the mean length of the
  /// edge images of the loop (0 when every edge maps to a horizontal segment). Not
  /// divided edge by edge: near a zero of the form on the boundary edge images are tiny.
  double vertical_deviation = 0.;
};

/// \ingroup PkgGlobalConformalParameterizationForms
/// Wall-clock time of each stage, in milliseconds (0 for a stage not run).
struct Stage_timings
{
  double validation_ms = 0.;    ///< Input validation.
  double topology_ms = 0.;      ///< Indexing, tree-cotree, cocycles, intersection form, symplectic basis, cut graph.
  double homology_ms = 0.;      ///< The part of `topology_ms` after indexing: tree-cotree to cut graph.
  double assembly_ms = 0.;      ///< Hodge star and Laplacian assembly.
  double factorization_ms = 0.; ///< Factorization of the Laplacian, symbolic and numeric.
  double symbolic_factorization_ms = 0.; ///< The symbolic part of `factorization_ms` (0 when the solver has none apart), with the pattern built for it under `concurrent_assembly`.
  double homology_wait_ms = 0.; ///< Time the back-solves waited for the concurrent homology after the factorization.
  double solves_ms = 0.;        ///< The 2g back-solves and the harmonic forms.
  double periods_ms = 0.;       ///< Gram and wedge matrices, conjugates, period matrix, residuals.
  /// The part of `periods_ms` spent on the dense \f$2g \times 2g\f$ matrices: conjugates
  /// (with the exact complex structure), change to the symplectic basis, period matrix,
  /// normalization, and their residuals.
  double dense_ms = 0.;
  /// True when the homology (`homology_ms`) ran on a second thread
  /// beside assembly and factorization (see
  /// `Holomorphic_options::concurrent_topology`): the stages then overlap,
  /// and their sum exceeds the wall-clock time.
  bool concurrent_topology = false;
  /// True when the assembly (`assembly_ms`) also ran on that second thread,
  /// before the homology, while the calling thread ran the symbolic
  /// factorization on the Laplacian's pattern alone (with a solver that can,
  /// as `Cholmod_supernodal_llt`): `factorization_ms` then includes any wait
  /// for the assembly, and the assembly is not on the critical path.
  bool concurrent_assembly = false;
};

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_QUALITY_MEASURES_H
