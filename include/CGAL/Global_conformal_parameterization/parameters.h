// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_PARAMETERS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <type_traits>

// The package's options as CGAL named parameters. CGAL 5.5 lists its named
// parameters in one file of its own (parameters_interface.h), which a package
// outside CGAL cannot extend; so the package's parameters are values of
// `CGAL::Named_function_parameters` with tags of their own, built by the
// functions of `CGAL::Global_conformal_parameterization::parameters`, whose
// results chain both the package's parameters and the CGAL ones it reads.
// `CGAL::parameters::get_parameter()` and `choose_parameter()` find them as
// they find CGAL's. Each parameter is listed once, below.

// The package's own parameters: tag, name.
#define CGAL_GCP_OWN_PARAMETERS(X)                                                                                    \
  X(tree_cotree_strategy_t, tree_cotree_strategy)                                                                     \
  X(base_vertex_t, base_vertex)                                                                                       \
  X(laplacian_t, laplacian)                                                                                           \
  X(exact_complex_structure_t, exact_complex_structure)                                                               \
  X(concurrent_topology_t, concurrent_topology)                                                                       \
  X(search_length_t, search_length)                                                                                   \
  X(search_doublings_t, search_doublings)                                                                             \
  X(candidates_per_separator_t, candidates_per_separator)                                                             \
  X(forms_to_try_t, forms_to_try)                                                                                     \
  X(separator_shapes_t, separator_shapes)                                                                             \
  X(angle_optimization_t, angle_optimization)                                                                         \
  X(max_optimization_steps_t, max_optimization_steps)                                                                 \
  X(optimization_tolerance_t, optimization_tolerance)                                                                 \
  X(max_holes_t, max_holes)                                                                                           \
  X(relative_radius_t, relative_radius)                                                                               \
  X(separation_t, separation)                                                                                         \
  X(form_evaluations_t, form_evaluations)                                                                             \
  X(merge_tolerance_t, merge_tolerance)                                                                               \
  X(repair_t, repair)                                                                                                 \
  X(needle_ratio_t, needle_ratio)                                                                                     \
  X(components_t, components)

// The CGAL parameters the package reads: CGAL's tag, name.
#define CGAL_GCP_CGAL_PARAMETERS(X)                                                                                   \
  X(CGAL::internal_np::vertex_point_t, vertex_point_map)                                                              \
  X(CGAL::internal_np::geom_traits_t, geom_traits)                                                                    \
  X(CGAL::internal_np::sparse_linear_solver_t, sparse_linear_solver)                                                  \
  X(CGAL::internal_np::face_patch_t, face_patch_map)

namespace CGAL {
namespace Global_conformal_parameterization {

/// \cond SKIP_IN_MANUAL
namespace internal {
namespace parameter_tags {
#define CGAL_GCP_DECLARE_TAG(TAG, NAME) struct TAG {};
CGAL_GCP_OWN_PARAMETERS(CGAL_GCP_DECLARE_TAG)
#undef CGAL_GCP_DECLARE_TAG
} // namespace parameter_tags
} // namespace internal

// A CGAL list of named parameters that also chains the package's options.
// It adds no data: converted to its CGAL base, it is the same list.
template <class T, class Tag, class Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  typedef CGAL::Named_function_parameters<T, Tag, Base> Cgal_parameters;

  explicit Named_parameters(const T& value) : Cgal_parameters(value) {}
  Named_parameters(const T& value, const Base& rest) : Cgal_parameters(value, rest) {}
  explicit Named_parameters(const Cgal_parameters& parameters) : Cgal_parameters(parameters) {}

#define CGAL_GCP_CHAIN(TAG, NAME)                                                                                     \
  template <class K>                                                                                                  \
  Named_parameters<K, TAG, Cgal_parameters> NAME(const K& value) const                                               \
  {                                                                                                                   \
    return Named_parameters<K, TAG, Cgal_parameters>(value, *this);                                                  \
  }
#define CGAL_GCP_CHAIN_OWN(TAG, NAME) CGAL_GCP_CHAIN(internal::parameter_tags::TAG, NAME)
  CGAL_GCP_OWN_PARAMETERS(CGAL_GCP_CHAIN_OWN)
  CGAL_GCP_CGAL_PARAMETERS(CGAL_GCP_CHAIN)
#undef CGAL_GCP_CHAIN_OWN
#undef CGAL_GCP_CHAIN
};

namespace internal {

// Whether T is a list of CGAL named parameters (for the overloads that take
// them in place of an options structure).
template <class T>
struct Is_named_parameters : std::false_type {};
template <class T, class Tag, class Base>
struct Is_named_parameters<CGAL::Named_function_parameters<T, Tag, Base> > : std::true_type {};
template <class T, class Tag, class Base>
struct Is_named_parameters<Named_parameters<T, Tag, Base> > : std::true_type {};

// Overwrites `field` with the parameter `Tag` of `np` where it is given.
template <class NamedParameters, class Tag, class Field>
void read_parameter(const NamedParameters& np, Tag tag, Field& field)
{
  field = Field(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, tag), field));
}

} // namespace internal
/// \endcond

/// \ingroup PkgGlobalConformalParameterizationRef
///
/// The package's named parameters, in CGAL's manner: each function below
/// starts a list, and each list has a member function of every name below to
/// add one more, in any order, as in
/// `parameters::laplacian(Laplacian_discretization::INTRINSIC_DELAUNAY).vertex_point_map(vpm)`.
/// A parameter left out takes the default of the options structure it
/// stands for. The package's functions and constructors that take named
/// parameters read the ones listed with them and ignore the others.
///
/// | parameter | type | default | read by |
/// |---|---|---|---|
/// | `vertex_point_map` | a readable vertex property map to points | `get(CGAL::vertex_point, tm)` | every function on a mesh |
/// | `geom_traits` | a model of `Kernel` | the kernel of the point type | validation |
/// | `sparse_linear_solver` | a model of `SparseLinearAlgebraWithFactorTraits_d` | `Default_solver_traits` | forms, genus-0 maps, `modify_topology()` |
/// | `face_patch_map` | a writable face property map to integers | none | `branched_map_to_mesh()`, `IO::write_textured_OBJ()` |
/// | `tree_cotree_strategy` | `Tree_cotree_strategy` | `SHORTEST_LOOPS` | `Surface_topology`, `Holomorphic_one_forms` |
/// | `base_vertex` | `vertex_descriptor` of the mesh | the first of `vertices(tm)` | `Surface_topology`, `Holomorphic_one_forms` |
/// | `laplacian` | `Laplacian_discretization` | `COTANGENT` | `Holomorphic_one_forms`, `compute_period_matrix()`, `global_conformal_map()` |
/// | `exact_complex_structure` | `bool` | `false` | the same |
/// | `concurrent_topology` | `bool` | `true` | the same |
/// | `search_length` | `double` | 1 | `Holomorphic_one_forms::conformal_atlas()` |
/// | `search_doublings` | `int` | 3 | the same |
/// | `candidates_per_separator` | `std::size_t` | 400 | the same |
/// | `forms_to_try` | `std::size_t` | 20 | the same |
/// | `separator_shapes` | `Separator_shapes` | `STRAIGHT_THEN_BENT` | the same |
/// | `angle_optimization` | `Angle_optimization` | `WHEN_NEEDED` | `conformal_map_to_sphere()`, `conformal_map_to_disk()` |
/// | `max_optimization_steps` | `int` | 100 | the same |
/// | `optimization_tolerance` | `double` | 1e-7 | the same |
/// | `max_holes` | `int` | 3 | `modify_topology()` |
/// | `relative_radius` | `double` | 0.02 | the same |
/// | `separation` | `double` | 4 | the same |
/// | `form_evaluations` | `int` | 400 | the same |
/// | `merge_tolerance` | `double` | -1 (no merge) | `prepare_polygon_soup()` |
/// | `repair` | `bool` | `false` | the same |
/// | `needle_ratio` | `double` | 1000 | the same |
/// | `components` | `Component_selection` | `ONLY_ONE` | the same |
///
/// Each package parameter is the field of the same name of `Topology_options`
/// (`tree_cotree_strategy` is its `strategy`), `Holomorphic_options`,
/// `Atlas_options`, `Genus_zero_map_options`, `Topology_modification_options`
/// or `Soup_preparation_options`, where it is documented; only `base_vertex`
/// differs: a vertex descriptor, where `Topology_options::base_vertex` is a
/// position in `vertices(tm)`. A list made by `CGAL::parameters` alone (as
/// `CGAL::parameters::vertex_point_map(vpm)`) is accepted too, but cannot be
/// extended by the package's names; start from these functions instead.
namespace parameters {

using CGAL::parameters::choose_parameter;
using CGAL::parameters::default_values;
using CGAL::parameters::Default_named_parameters;
using CGAL::parameters::get_parameter;
using CGAL::parameters::get_parameter_reference;
using CGAL::parameters::is_default_parameter;

/// \cond SKIP_IN_MANUAL
#define CGAL_GCP_START(TAG, NAME)                                                                                     \
  template <class K>                                                                                                  \
  Named_parameters<K, TAG> NAME(const K& value)                                                                       \
  {                                                                                                                   \
    return Named_parameters<K, TAG>(value);                                                                           \
  }
#define CGAL_GCP_START_OWN(TAG, NAME) CGAL_GCP_START(internal::parameter_tags::TAG, NAME)
CGAL_GCP_OWN_PARAMETERS(CGAL_GCP_START_OWN)
CGAL_GCP_CGAL_PARAMETERS(CGAL_GCP_START)
#undef CGAL_GCP_START_OWN
#undef CGAL_GCP_START
/// \endcond

/// A list of CGAL named parameters, made with `CGAL::parameters`, that the
/// package's names can then extend: `parameters::extend(np).laplacian(l)`.
/// \param np the list.
template <class T, class Tag, class Base>
Named_parameters<T, Tag, Base> extend(const CGAL::Named_function_parameters<T, Tag, Base>& np)
{
  return Named_parameters<T, Tag, Base>(np);
}

} // namespace parameters

} // namespace Global_conformal_parameterization
} // namespace CGAL

#undef CGAL_GCP_OWN_PARAMETERS
#undef CGAL_GCP_CGAL_PARAMETERS

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_PARAMETERS_H
