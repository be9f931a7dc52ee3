// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_GLOBAL_CONFORMAL_MAP_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_GLOBAL_CONFORMAL_MAP_H

#include <CGAL/Global_conformal_parameterization/Holomorphic_one_forms.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Core>

#include <string>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationForms
/// What the one-shot functions return.
struct Global_conformal_map_result
{
  Error_code code = Error_code::OK;           ///< `Error_code::OK`, or why nothing was computed.
  std::string message;            ///< Details of a failure.
  Eigen::MatrixXcd period_matrix; ///< g x g period matrix on the canonical cycles.
  Form_residuals residuals;       ///< Consistency checks of the forms.
  Map_distortion distortion;      ///< Distortion of the UV map (`global_conformal_map()` only).
};

/// \cond SKIP_IN_MANUAL
namespace internal {
template <class TriangleMesh, class NamedParameters>
Holomorphic_one_forms<TriangleMesh, typename Solver_from_parameters<NamedParameters>::type>
make_forms(const TriangleMesh& tm, const NamedParameters& np)
{
  return Holomorphic_one_forms<TriangleMesh, typename Solver_from_parameters<NamedParameters>::type>(
    tm, holomorphic_options(np), Solver_from_parameters<NamedParameters>::get(np), np);
}

template <class Forms>
Global_conformal_map_result result_of(const Forms& forms)
{
  Global_conformal_map_result result;
  result.code = forms.error_code();
  result.message = forms.error_message();
  if(forms.is_valid())
  {
    result.period_matrix = forms.period_matrix();
    result.residuals = forms.residuals();
  }
  return result;
}
} // namespace internal
/// \endcond

/// \ingroup PkgGlobalConformalParameterizationForms
/// Computes the period matrix of a closed mesh of genus g >= 1, or of the
/// double cover of a bordered mesh other than a disk (see `Holomorphic_one_forms`).
/// \param tm the mesh.
/// \param np optional named parameters (see `parameters`): `vertex_point_map`, `geom_traits`,
///        `sparse_linear_solver` (a model of `SparseLinearAlgebraWithFactorTraits_d`,
///        default `Default_solver_traits`), and the options of the `Holomorphic_one_forms`
///        constructor (`laplacian`, `exact_complex_structure`, `tree_cotree_strategy`, `base_vertex`...).
/// \return the period matrix and residuals, or an error code.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Global_conformal_map_result compute_period_matrix(const TriangleMesh& tm,
                                                  const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::result_of(internal::make_forms(tm, np));
}

/// \ingroup PkgGlobalConformalParameterizationForms
/// Computes a global conformal map of a mesh that has holomorphic forms (a
/// closed mesh of genus g >= 1, or a bordered mesh other than a disk): the
/// integral of the first basis form over the fundamental domain (the first
/// normalized form \f$\Phi_1\f$ when closed, the first symmetric form of the
/// double cover when bordered, see `Holomorphic_one_forms::number_of_forms()`),
/// one UV point per face halfedge (the corner at `target(h)` in `face(h)`).
/// \param tm the mesh.
/// \param uv_map a writable property map from halfedges to a 2D point type.
/// \param np optional named parameters, as for `compute_period_matrix()`.
/// \return the period matrix, residuals and distortion, or an error code.
template <class TriangleMesh, class HalfedgeUVMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Global_conformal_map_result global_conformal_map(const TriangleMesh& tm, HalfedgeUVMap uv_map,
                                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  const auto forms = internal::make_forms(tm, np);
  Global_conformal_map_result result = internal::result_of(forms);
  if(forms.is_valid())
  {
    // The first basis form: Phi_1 on a closed mesh, the first symmetric form on a bordered one.
    Eigen::VectorXcd first = Eigen::VectorXcd::Zero(Eigen::Index(forms.number_of_forms()));
    first[0] = 1.;
    result.code = forms.integrate(first, uv_map, result.distortion);
    if(result.code != Error_code::OK)
      result.message = get_error_message(result.code);
  }
  return result;
}

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_GLOBAL_CONFORMAL_MAP_H
