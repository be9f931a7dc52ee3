// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_HOLOMORPHIC_ONE_FORMS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_HOLOMORPHIC_ONE_FORMS_H

#include <CGAL/Global_conformal_parameterization/Branched_map.h>
#include <CGAL/Global_conformal_parameterization/Conformal_atlas.h>
#include <CGAL/Global_conformal_parameterization/Sequential_scope.h>
#include <CGAL/Global_conformal_parameterization/Surface_topology.h>
#include <CGAL/Global_conformal_parameterization/quality_measures.h>
#include <CGAL/Global_conformal_parameterization/sparse_solvers.h>
#include <CGAL/Global_conformal_parameterization/internal/branch_points.h>
#include <CGAL/Global_conformal_parameterization/internal/conformal_atlas.h>
#include <CGAL/Global_conformal_parameterization/internal/double_cover.h>
#include <CGAL/Global_conformal_parameterization/internal/holomorphic_basis.h>
#include <CGAL/Global_conformal_parameterization/internal/intrinsic_delaunay.h>
#include <CGAL/Global_conformal_parameterization/internal/lattice.h>
#include <CGAL/Global_conformal_parameterization/internal/midpoint_refinement.h>
#include <CGAL/Global_conformal_parameterization/internal/second_thread.h>
#include <CGAL/Global_conformal_parameterization/internal/uv_map.h>
#include <CGAL/Global_conformal_parameterization/internal/uniformity.h>
#include <CGAL/Global_conformal_parameterization/internal/zeros.h>

#include <CGAL/Default.h>

#include <boost/property_map/property_map.hpp>

#include <atomic>
#include <cmath>
#include <complex>
#include <cstdint>
#include <functional>
#include <future>
#include <limits>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationForms
/// The discrete Laplacian of the harmonic forms.
enum class Laplacian_discretization
{
  /// The cotangent Laplacian of the mesh (Pinkall and Polthier). Its weights
  /// are negative across edges whose facing angles sum to more than pi,
  /// which obtuse meshes have.
  COTANGENT,
  /// The cotangent Laplacian of the mesh's intrinsic Delaunay triangulation
  /// (Bobenko and Springborn 2007): the same vertices and flat metric,
  /// re-triangulated by edge flips until no weight is negative. Closed
  /// meshes only: a bordered mesh is solved on its double cover, whose
  /// mirror symmetry the flips would break, and uses `COTANGENT`
  /// (`Holomorphic_one_forms::laplacian()` says which one was used).
  INTRINSIC_DELAUNAY
};

/// \ingroup PkgGlobalConformalParameterizationForms
/// Options of `Holomorphic_one_forms`.
struct Holomorphic_options
{
  /// The discrete Laplacian; see `Laplacian_discretization`.
  Laplacian_discretization laplacian = Laplacian_discretization::COTANGENT;
  /// How the homology basis is built.
  Topology_options topology;
  /// Replace the Galerkin conjugate \f$\Lambda\f$ (which squares to \f$-I\f$
  /// only in the limit of refinement) by the exact complex structure
  /// \f$\Lambda(-\Lambda^2)^{-1/2}\f$; the period matrix is then exactly symmetric.
  bool exact_complex_structure = false;
  /// On a closed mesh, compute the homology (tree-cotree, cocycles,
  /// intersection form, cut graph) on a second thread while the Laplacian is
  /// assembled and factored; the back-solves, whose right-hand sides are the
  /// cocycles, wait for it. With a solver that analyses the Laplacian's
  /// pattern alone (`Cholmod_supernodal_llt`), the second thread first
  /// assembles the Laplacian while the calling thread runs the symbolic
  /// analysis (`Stage_timings::concurrent_assembly`). The results are the
  /// same either way. Where the system refuses a thread, the homology runs after the factorization
  /// instead (and `Stage_timings::concurrent_topology` is false); the
  /// library's other second threads (residuals, distortion) fall back the same way.
  bool concurrent_topology = true;
};

/// \cond SKIP_IN_MANUAL
namespace internal {
// The options of `Holomorphic_one_forms` given as named parameters, over the defaults.
template <class NamedParameters>
Holomorphic_options holomorphic_options(const NamedParameters& np)
{
  Holomorphic_options options;
  options.topology = topology_options(np);
  read_parameter(np, parameter_tags::laplacian_t(), options.laplacian);
  read_parameter(np, parameter_tags::exact_complex_structure_t(), options.exact_complex_structure);
  read_parameter(np, parameter_tags::concurrent_topology_t(), options.concurrent_topology);
  return options;
}
} // namespace internal
/// \endcond

/// \ingroup PkgGlobalConformalParameterizationForms
///
/// The holomorphic one-forms of a triangle mesh (Gu and Yau, SGP 2003): the
/// harmonic basis, its conjugates, the period matrix, conformal maps obtained by
/// integrating a holomorphic form over the fundamental domain, their zeros, and
/// the most uniform form. A closed mesh needs genus g >= 1. A bordered mesh is
/// handled through its double cover (genus 2g + b - 1, which must be >= 1, so
/// not a disk): the forms kept are those whose real part is mirror-symmetric,
/// restricted to the mesh; they map every boundary edge to a horizontal segment.
/// Spheres and disks have no such form: see `conformal_map_to_sphere()` and
/// `conformal_map_to_disk()`; they get `Error_code::ERROR_NO_HOLOMORPHIC_FORMS`.
///
/// The constructor validates the mesh, computes its exact topology, factors
/// the cotangent Laplacian once, and solves 2g times:
/// \f$\omega_k = \zeta_k - d_0 f_k\f$ with \f$L f_k = d_0^T \star_1 \zeta_k\f$,
/// so that \f$\omega_k(\gamma_j) = \delta_{kj}\f$ exactly. The conjugates are
/// \f$\star\omega_i = \sum_j \Lambda_{ji}\omega_j\f$ with \f$K\Lambda = G\f$,
/// \f$G_{ij} = \omega_i^T \star_1 \omega_j\f$. The normalized holomorphic forms
/// \f$\Phi_1..\Phi_g\f$ have \f$\int_{a_i}\Phi_j = \delta_{ij}\f$ on the canonical
/// cycles of `Surface_topology`, and \f$\Omega_{ij} = \int_{b_i}\Phi_j\f$.
///
/// One-form convention: a form is one value per edge, its integral along
/// `halfedge(e, tm)`. UV convention: one point per halfedge, the corner at
/// `target(h)` inside `face(h)`; border halfedges are not written.
///
/// <b>Errors and invalid objects.</b> Every query that takes coefficients
/// checks them first (`check_coefficients()`) and returns an `Error_code`,
/// writing nothing on failure: `Error_code::ERROR_WRONG_NUMBER_OF_COEFFICIENTS` unless
/// there are `number_of_forms()` of them, `Error_code::ERROR_INVALID_COEFFICIENTS` when
/// they are all zero, one is not finite, or the form overflows. When the
/// constructor failed (`!is_valid()`: a sphere, a disk, an invalid mesh, a
/// failed factorization), the status calls (`error_code()`,
/// `error_message()`, `is_valid()`, `timings()`, `topology()`, `genus()`,
/// `is_bordered()`, `period_genus()`, `number_of_forms()`, which is then 0)
/// keep their meaning where the step that computes them ran (the genus is
/// 0 when validation failed); the matrix getters return empty matrices,
/// `residuals()` zeros, `lattice_minima()` an empty vector and
/// `reduced_modulus()` NaN; every other query returns `error_code()` (or a
/// result holding it, for `branched_map()` and `conformal_atlas()`).
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`.
/// \tparam SolverTraits a model of `SparseLinearAlgebraWithFactorTraits_d`;
///         default `Default_solver_traits` (CHOLMOD when available, else Eigen's LDLT).
///         Once the forms are solved, the solver's factorization is released
///         where the traits can (CHOLMOD's factor, `Hypre_amg_solver_traits`'s
///         hierarchy), so that its memory is free before any map is made; the
///         copies of a traits object share it, the caller's object included,
///         whose `statistics()` stay.
template <class TriangleMesh, class SolverTraits = CGAL::Default>
class Holomorphic_one_forms
{
public:
  /// The solver type.
  typedef typename CGAL::Default::Get<SolverTraits, Default_solver_traits>::type Solver_traits;
  /// Halfedge descriptor of the mesh.
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  /// Vertex descriptor of the mesh.
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;

  /// A zero of a holomorphic form, at a vertex.
  struct Zero_point
  {
    vertex_descriptor vertex; ///< Where the form vanishes.
    int multiplicity;         ///< Order of the zero (1 for a simple zero).
  };

  /// Computes everything listed above; `tm` must outlive this object and is not modified.
  /// \param tm the mesh.
  /// \param options topology and conjugate options.
  /// \param solver the sparse solver (copied; pass one with its tolerance set for CG).
  /// \param np named parameters `vertex_point_map` and `geom_traits`, as in `Surface_topology`.
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Holomorphic_one_forms(const TriangleMesh& tm,
                                 const Holomorphic_options& options = Holomorphic_options(),
                                 const Solver_traits& solver = Solver_traits(),
                                 const NamedParameters& np = CGAL::parameters::default_values())
    : tm_(tm), topology_(tm, options.topology, np, internal::Deferred_homology()), solver_(solver),
      exact_complex_structure_(options.exact_complex_structure)
  {
    if(topology_.is_closed() && topology_.genus() > 0 &&
       options.laplacian == Laplacian_discretization::INTRINSIC_DELAUNAY)
    {
      solve_on_intrinsic_delaunay_triangulation(options);
      return;
    }
    if(topology_.is_closed() && topology_.genus() > 0)
    {
      // The homology is needed only from the back-solves on.
      code_ = internal::compute_holomorphic_basis(
        topology_.data(), solver_, 0, options.exact_complex_structure,
        [this]() {
          topology_.compute_homology();
          return topology_.is_valid();
        },
        options.concurrent_topology, basis_, message_);
      internal::release_factorization(solver_);
      if(!topology_.is_valid())
      {
        code_ = topology_.error_code();
        message_ = topology_.error_message();
      }
      return;
    }
    topology_.compute_homology();
    if(!topology_.is_valid())
    {
      code_ = topology_.error_code();
      message_ = topology_.error_message();
      return;
    }
    if(topology_.is_closed())
    {
      code_ = Error_code::ERROR_NO_HOLOMORPHIC_FORMS;
      message_ = "the mesh is a closed surface of genus 0, which has no holomorphic one-form; "
                 "map it to the sphere instead";
      return;
    }

    // Bordered: the symmetric forms of the double cover (Gu & Yau, section 4).
    const auto start = std::chrono::steady_clock::now();
    cover_ = internal::build_double_cover(topology_.data().mesh);
    cover_topology_.mesh = cover_.mesh;
    internal::compute_topology(cover_topology_, 0,
                               options.topology.strategy == Tree_cotree_strategy::SHORTEST_LOOPS);
    cover_topology_ms_ = internal::elapsed_ms(start);
    if(!cover_topology_.failure.empty())
    {
      code_ = Error_code::ERROR_TOPOLOGY_CHECK_FAILED;
      message_ = "exact check failed on the double cover: " + cover_topology_.failure;
      return;
    }
    if(cover_topology_.genus == 0)
    {
      code_ = Error_code::ERROR_NO_HOLOMORPHIC_FORMS;
      message_ = "the mesh is a topological disk, whose double cover is a sphere: it has no holomorphic "
                 "one-form with horizontal boundary; map it to the unit disk instead";
      return;
    }
    code_ = internal::compute_holomorphic_basis(cover_topology_, solver_, 0, options.exact_complex_structure,
                                                [] { return true; }, false, basis_, message_);
    internal::release_factorization(solver_);
    if(code_ != Error_code::OK)
      return;
    const internal::Symmetric_forms symmetric =
      internal::symmetric_forms(cover_, cover_topology_, internal::harmonic_forms(basis_, cover_topology_),
                                basis_.conjugate,
                                topology_.data().generators, topology_.number_of_edges());
    forms_ = symmetric.forms;
    basis_.residuals.mirror_symmetry = std::max(symmetric.symmetry, symmetric.mirror_integrality);
  }

  /// Computes everything listed above, with CGAL's named parameters second:
  /// `Holomorphic_one_forms<Mesh> forms(tm, parameters::vertex_point_map(vpm).laplacian(l));`.
  /// \param tm the mesh, which must outlive this object and is not modified.
  /// \param np named parameters (see `parameters`): `vertex_point_map`,
  ///        `geom_traits`, `tree_cotree_strategy` and `base_vertex` (as in
  ///        `Surface_topology`); `laplacian`, `exact_complex_structure` and
  ///        `concurrent_topology` (the fields of `Holomorphic_options`); and
  ///        `sparse_linear_solver`, an object of type `Solver_traits`, copied
  ///        (default `Solver_traits()`).
  template <class NamedParameters,
            std::enable_if_t<internal::Is_named_parameters<NamedParameters>::value, int> = 0>
  Holomorphic_one_forms(const TriangleMesh& tm, const NamedParameters& np)
    : Holomorphic_one_forms(tm, internal::holomorphic_options(np),
                            parameters::choose_parameter(parameters::get_parameter(np, internal_np::sparse_linear_solver),
                                                         Solver_traits()),
                            np)
  {
  }

  /// \name Status
  /// @{

  /// `Error_code::OK`, or why nothing was computed.
  Error_code error_code() const { return code_; }
  /// Empty on success; otherwise what went wrong.
  const std::string& error_message() const { return message_; }
  /// `true` on success.
  bool is_valid() const { return code_ == Error_code::OK; }
  /// Time spent in each stage.
  Stage_timings timings() const
  {
    Stage_timings t = basis_.timings;
    t.validation_ms = topology_.timings().validation_ms;
    t.topology_ms = topology_.timings().topology_ms + cover_topology_ms_;
    t.homology_ms = topology_.timings().homology_ms;
    return t;
  }
  /// The exact topology (valid whenever the input mesh was valid).
  const Surface_topology<TriangleMesh>& topology() const { return topology_; }
  /// The Laplacian the harmonic forms were solved with (`COTANGENT` on a
  /// bordered mesh whatever the options asked, see `Laplacian_discretization`).
  Laplacian_discretization laplacian() const { return laplacian_; }
  /// The edge flips that made the intrinsic Delaunay triangulation (0 with
  /// the cotangent Laplacian); their time is part of `Stage_timings::assembly_ms`.
  std::size_t intrinsic_delaunay_flips() const { return intrinsic_flips_; }
  /// Genus g.
  int genus() const { return topology_.genus(); }
  /// `true` if the mesh has boundary loops (the forms then come from its double cover).
  bool is_bordered() const { return !topology_.is_closed(); }
  /// Genus of the closed surface whose period matrix is computed: g when closed,
  /// 2g + b - 1 (the double cover) when bordered.
  int period_genus() const { return is_bordered() ? cover_topology_.genus : topology_.genus(); }
  /// Number of basis forms that `integrate()` combines: g when closed (the
  /// normalized forms \f$\Phi_j\f$), 2g + b - 1 when bordered (the symmetric forms).
  std::size_t number_of_forms() const
  {
    return std::size_t(is_bordered() ? forms_.cols() : basis_.normalization.cols());
  }

  /// Checks coefficients before any query that takes them (each query does).
  /// \param coefficients the coefficients \f$c_j\f$ of a form \f$\sum_j c_j \Phi_j\f$.
  /// \return `Error_code::OK`; `error_code()` when `!is_valid()`; `Error_code::ERROR_WRONG_NUMBER_OF_COEFFICIENTS`
  ///         unless there are `number_of_forms()` coefficients; `Error_code::ERROR_INVALID_COEFFICIENTS`
  ///         when they are all zero or one is NaN or infinite.
  Error_code check_coefficients(const Eigen::VectorXcd& coefficients) const
  {
    if(!is_valid())
      return code_;
    if(std::size_t(coefficients.size()) != number_of_forms())
      return Error_code::ERROR_WRONG_NUMBER_OF_COEFFICIENTS;
    if(!coefficients.allFinite() || coefficients.cwiseAbs().maxCoeff() == 0.) // not empty: number_of_forms() >= 1
      return Error_code::ERROR_INVALID_COEFFICIENTS;
    return Error_code::OK;
  }
  /// @}

  /// \name Forms and periods
  /// @{

  /// Writes a real harmonic form into an edge map of `double`. Closed mesh: the
  /// harmonic form \f$\omega_k\f$ dual to generator k (k < 2g). Bordered mesh:
  /// the real part of symmetric form k (k < 2g + b - 1), the Neumann harmonic
  /// field whose periods on the generators of the mesh are \f$\delta_{jk}\f$.
  /// \param k the form index.
  /// \param form_map a writable property map from edges to `double`.
  /// \return `Error_code::OK`, `error_code()` when `!is_valid()`, or `Error_code::ERROR_WRONG_PARAMETER`
  ///         when k is out of range (nothing is written then).
  template <class EdgeDoubleMap>
  Error_code harmonic_form(std::size_t k, EdgeDoubleMap form_map) const
  {
    if(!is_valid())
      return code_;
    if(k >= (is_bordered() ? number_of_forms() : std::size_t(basis_.gram.rows())))
      return Error_code::ERROR_WRONG_PARAMETER;
    const auto& d = topology_.descriptors();
    for(std::size_t e = 0; e < d.edges.size(); ++e)
    {
      const double value = is_bordered() ? forms_(Eigen::Index(e), Eigen::Index(k)).real()
                                         : internal::harmonic_value(basis_, topology_.data(), Eigen::Index(k), e);
      put(form_map, d.edges[e], d.edge_orientation[e] * value);
    }
    return Error_code::OK;
  }

  /// Writes the holomorphic form \f$\sum_j c_j \Phi_j\f$ into an edge map of `std::complex<double>`.
  /// \param coefficients `number_of_forms()` complex coefficients.
  /// \param form_map a writable property map from edges to `std::complex<double>`.
  /// \return `Error_code::OK`, or the error of `check_coefficients()`, or `Error_code::ERROR_INVALID_COEFFICIENTS` when the form overflows (nothing is written then).
  template <class EdgeComplexMap>
  Error_code holomorphic_form(const Eigen::VectorXcd& coefficients, EdgeComplexMap form_map) const
  {
    Eigen::VectorXcd form;
    const Error_code code = checked_combination(coefficients, form);
    if(code != Error_code::OK)
      return code;
    const auto& d = topology_.descriptors();
    for(std::size_t e = 0; e < d.edges.size(); ++e)
      put(form_map, d.edges[e], double(d.edge_orientation[e]) * form[Eigen::Index(e)]);
    return Error_code::OK;
  }

  /// Gram matrix \f$G_{ij} = \omega_i^T \star_1 \omega_j\f$ of the harmonic basis (2g x 2g).
  const Eigen::MatrixXd& harmonic_gram() const { return basis_.gram; }
  /// Wedge matrix \f$W_{ij} = \int \omega_i \wedge \omega_j\f$ (equals K up to round-off).
  const Eigen::MatrixXd& wedge_matrix() const { return basis_.wedge; }
  /// Conjugate coefficients \f$\Lambda\f$: \f$\star\omega_i = \sum_j \Lambda_{ji}\omega_j\f$.
  const Eigen::MatrixXd& conjugate() const { return basis_.conjugate; }
  /// Period matrix \f$\Omega\f$ on the canonical cycles: g x g when closed; for a
  /// bordered mesh, that of its double cover (a conformal invariant of the mesh).
  const Eigen::MatrixXcd& period_matrix() const { return basis_.period_matrix; }

  /// When `period_genus()` is 1 (a torus, or an annulus through its double
  /// cover): the modulus \f$\tau = \Omega_{11}\f$ reduced to the fundamental
  /// domain of SL(2,Z) (\f$|\mathrm{Re}\,\tau| \le 1/2\f$, \f$|\tau| \ge 1\f$).
  /// NaN when `!is_valid()` or `period_genus()` is not 1.
  std::complex<double> reduced_modulus() const
  {
    if(!is_valid() || period_genus() != 1)
      return std::complex<double>(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN());
    return internal::reduce_modulus(basis_.period_matrix(0, 0));
  }

  /// The `count` smallest Dirichlet energies \f$n^T G n\f$ of harmonic forms with
  /// integer periods (n non-zero, n and -n once), in increasing order: a conformal
  /// invariant that does not depend on the homology basis. For `period_genus()` <= 6.
  /// Empty when `!is_valid()` or `count` is 0.
  std::vector<double> lattice_minima(std::size_t count = 8) const
  {
    if(!is_valid() || count == 0)
      return std::vector<double>();
    return internal::lattice_minima(basis_.gram, count);
  }

  /// Residuals and consistency checks.
  const Form_residuals& residuals() const { return basis_.residuals; }
  /// @}

  /// \name Conformal maps
  /// @{

  /// Integrates \f$\sum_j c_j \Phi_j\f$ over the fundamental domain (the mesh cut
  /// along `Surface_topology::cut_graph()`) and writes one UV point per face
  /// halfedge: the image of the corner at `target(h)` in `face(h)`. Across a cut
  /// edge the two sides differ by a period of the form.
  /// \tparam HalfedgeUVMap a writable property map from halfedges to a 2D point type.
  /// \param coefficients `number_of_forms()` complex coefficients.
  /// \param uv_map the output map.
  /// \param distortion the distortion of the map (unchanged on failure).
  /// \return `Error_code::OK`, or the error of `check_coefficients()`, or `Error_code::ERROR_INVALID_COEFFICIENTS` when the form overflows (nothing is written then).
  template <class HalfedgeUVMap>
  Error_code integrate(const Eigen::VectorXcd& coefficients, HalfedgeUVMap uv_map, Map_distortion& distortion) const
  {
    Eigen::VectorXcd form;
    const Error_code code = checked_combination(coefficients, form);
    if(code != Error_code::OK)
      return code;
    distortion = internal::integrate_and_measure(
      topology_.data().mesh, topology_.data().cut, form,
      [&](const std::vector<std::complex<double> >& uv) { write_corners(uv, uv_map); });
    return Error_code::OK;
  }

  /// `integrate()` without the distortion.
  template <class HalfedgeUVMap>
  Error_code integrate(const Eigen::VectorXcd& coefficients, HalfedgeUVMap uv_map) const
  {
    Eigen::VectorXcd form;
    const Error_code code = checked_combination(coefficients, form);
    if(code == Error_code::OK)
      write_corners(internal::integrate_over_fundamental_domain(topology_.data().mesh, topology_.data().cut, form),
                    uv_map);
    return code;
  }

  /// The map of \f$\sum_j c_j \Phi_j\f$ branched at its zeros (see
  /// `Branched_map`): the map of `integrate()`, in which every fold (a face
  /// mapped with reversed or zero orientation: where a zero of the form lies
  /// inside a face, or where the discrete form is poor) is cut out with a disk
  /// of faces around it and mapped again, the zero made a vertex, so that
  /// every triangle is positive and the map turns twice around a simple zero.
  /// Outside those disks the map is that of `integrate()`. On a closed mesh,
  /// where a fold cannot be mapped again within a few rings of faces, the
  /// form (the same coefficients and Laplacian, with a default-constructed
  /// `Solver_traits`) is solved again on the mesh with every face split into
  /// four at the midpoints of its edges, twice at most and to at most 4
  /// million faces, and the map of that finer form is returned
  /// (`Branched_map::refinements`). The object keeps the last map solved
  /// again so (the memory of one map on the input's faces), so that
  /// `conformal_atlas()` of the same coefficients does not solve it again. On
  /// a bordered mesh the folds must be away from the border.
  /// \param coefficients `number_of_forms()` complex coefficients.
  /// \return the map, or an error code (`Error_code::ERROR_FOLDED_MAP` when a fold cannot
  ///         be mapped again, on a refinement either) and a message.
  Branched_map<TriangleMesh> branched_map(const Eigen::VectorXcd& coefficients) const
  {
    Branched_map<TriangleMesh> result;
    Eigen::VectorXcd form;
    result.code = checked_combination(coefficients, form);
    if(result.code != Error_code::OK)
    {
      result.message = coefficient_message(result.code, coefficients);
      return result;
    }
    Refined_bases bases;
    internal::Refined_map map = unfolded_map(coefficients, result.folded_faces, result.refinements, result.message, bases);
    if(!result.message.empty())
    {
      result.code = Error_code::ERROR_FOLDED_MAP;
      return result;
    }
    fill_branched_map(map, map.uvs(), nullptr, result);
    return result;
  }

  /// The conformal atlas of the map of \f$\sum_j c_j \Phi_j\f$ on a closed mesh
  /// (Gu & Yau, sections 5.2 and 5.3), on its map branched at its zeros
  /// (`branched_map()`). Genus 1: one chart, the whole surface in the period
  /// parallelogram. Genus g >= 2: the zeros must be simple; g - 1 disjoint
  /// handle separators are found, each a pair of saddle connections (straight
  /// segments of the flat metric \f$|\phi|^2\f$ between two zeros) with the
  /// same image whose union is null-homologous, and the map is cut exactly
  /// along them. The saddle connections are listed on the flat metric
  /// triangulated again with the zeros as its only vertices, by unfolding
  /// wedges of directions from each zero; the null-homologous pairs are traced
  /// on the mesh and tried in a depth-first search with backtracking, the zero
  /// with the fewest candidates left first, a pair being refused where it
  /// meets an accepted one. Where these give no atlas, pairs of bent arcs
  /// with the same polygonal image are added (`Atlas_options::separator_shapes`):
  /// they are found over the cells of pairs of points moving in parallel on
  /// that triangulation, and their bends become vertices of the map before
  /// the cut. Each of the g parts is then developed, its period
  /// lattice read off its loops with exact intersection numbers (rank 2 and
  /// intersection \f$\pm 1\f$, or the atlas fails), and every triangle is
  /// translated by a period of its chart into the chart's parallelogram,
  /// centred on a slit. When the form has no atlas within the budget of
  /// `options`, forms near it are tried (up to `Atlas_options::forms_to_try`
  /// in all, in a fixed order), each with the search to twice
  /// `search_length` (the bent pairs included); the straight pairs farther
  /// than that, the costliest steps, are searched for the given form only,
  /// after the first form near it. Once the given form's near steps have
  /// failed, the attempts run two at a time, one on a second thread (not
  /// under a `Sequential_scope`), and the atlas is that of the first in
  /// order that has one: the same as one attempt at a time. Every decision
  /// is an exact predicate or an integer, so the same mesh gives the same
  /// atlas, whatever its data structure.
  /// \param coefficients `number_of_forms()` complex coefficients.
  /// \param options search parameters and budget.
  /// \return the charts, the separators, the triangles and their chart
  ///         coordinates, and the consistency checks; on a bordered mesh, or
  ///         when no atlas is found, an error code and a message saying what
  ///         was tried.
  Conformal_atlas<TriangleMesh> conformal_atlas(const Eigen::VectorXcd& coefficients,
                                                const Atlas_options& options = Atlas_options()) const
  {
    Conformal_atlas<TriangleMesh> result;
    const bool good_options = options.search_doublings >= 0 && options.search_doublings <= 10 &&
                              options.search_length > 0. && std::isfinite(options.search_length) &&
                              options.candidates_per_separator >= 1 && options.forms_to_try >= 1 &&
                              (options.separator_shapes == Separator_shapes::STRAIGHT_THEN_BENT ||
                               options.separator_shapes == Separator_shapes::STRAIGHT_ONLY ||
                               options.separator_shapes == Separator_shapes::BENT_ONLY);
    Eigen::VectorXcd form;
    result.code = checked_combination(coefficients, form);
    if(result.code != Error_code::OK)
    {
      result.message = coefficient_message(result.code, coefficients);
      return result;
    }
    if(is_bordered() || !good_options)
    {
      result.code = Error_code::ERROR_WRONG_PARAMETER;
      result.message = is_bordered() ? "the conformal atlas is defined for closed meshes"
                                     : "Atlas_options out of range (search length > 0, search doublings 0 to 10, "
                                       "candidates >= 1, forms >= 1, a Separator_shapes value)";
      return result;
    }
    const std::size_t forms = genus() == 1 ? 1 : options.forms_to_try;
    // The near steps of the given form, then those of the nearest form, then
    // the far steps of the given form (on its map and bent pairs, kept), then
    // the near steps of the other forms. The far steps cost the most and,
    // on every mesh measured, gave an atlas only on the given form; the
    // forms near it get none, so the budget goes to more forms.
    typedef internal::Search_steps Steps;
    const bool far_steps = internal::has_far_steps(options);
    std::vector<std::pair<std::size_t, Steps> > attempts;
    for(std::size_t t = 0; t < forms; ++t)
    {
      attempts.emplace_back(t, far_steps ? Steps::NEAR : Steps::ALL);
      if(far_steps && t + 1 == std::min(forms, std::size_t(2)))
        attempts.emplace_back(0, Steps::FAR);
    }
    // The given form's map, its fold counts and its bent pairs, kept from
    // its near steps for its far ones.
    bool given_mapped = false;
    internal::Refined_map given_map;
    std::size_t given_folded = 0, given_refinements = 0;
    std::shared_ptr<internal::Bent_pairs> given_bent_pairs;
    Refined_bases bases; // solved once for all the forms mapped on a refinement
    std::mutex mapping;  // unfolded_map() and `bases`: one form at a time
    // What each attempt gave; the atlas is that of the first attempt, in the
    // order above, that has one, whatever the order they finished in.
    struct Outcome
    {
      bool ran = false;
      std::size_t folded = 0, refinements = 0;
      internal::Refined_map map; // kept where the attempt has an atlas
      internal::Atlas_data atlas;
      std::string failure;
    };
    std::vector<Outcome> outcomes(attempts.size());
    std::atomic<std::size_t> first_atlas(attempts.size()); // the least attempt with an atlas so far
    auto run = [&](std::size_t i) {
      const std::size_t t = attempts[i].first;
      const bool far = attempts[i].second == Steps::FAR; // of the given form
      if(far && !given_mapped)
        return;
      Outcome& out = outcomes[i];
      out.ran = true;
      internal::Refined_map map;
      std::shared_ptr<internal::Bent_pairs> bent_pairs;
      if(far)
      {
        map = std::move(given_map);
        out.folded = given_folded;
        out.refinements = given_refinements;
        bent_pairs = std::move(given_bent_pairs);
      }
      else
      {
        const std::lock_guard<std::mutex> lock(mapping);
        map = unfolded_map(nearby_form(coefficients, t), out.folded, out.refinements, out.failure, bases);
      }
      if(!out.failure.empty())
        return;
      const std::function<bool()> needless = [&first_atlas, i] { return first_atlas.load() < i; };
      out.atlas = internal::build_conformal_atlas(topology_.data(), map, options, attempts[i].second, bent_pairs,
                                                  needless);
      out.failure = out.atlas.failure;
      if(out.failure.empty())
      {
        out.map = std::move(map);
        for(std::size_t least = first_atlas.load(); i < least && !first_atlas.compare_exchange_weak(least, i);)
        {
        }
      }
      // A failed search leaves the map uncut (unless it found separators it
      // could not cut); past its listing's budget, the far steps would only
      // list more.
      else if(far_steps && i == 0 && !out.atlas.map_changed && !out.atlas.report.listing_over_budget)
      {
        given_mapped = true;
        given_map = std::move(map);
        given_folded = out.folded;
        given_refinements = out.refinements;
        given_bent_pairs = std::move(bent_pairs);
      }
    };
    // The given form's near steps alone (most meshes have their atlas
    // there); then the other attempts on two threads, each taking the next
    // one in order, while no attempt before it has an atlas. An attempt
    // after one that has is left at its next step. Each thread runs its
    // attempts alone (a Sequential_scope of its own, made after the second
    // thread is started), so that the search has one thread beside the
    // calling one, as elsewhere. Under the user's Sequential_scope the second
    // thread's share runs after the first's, which has taken every attempt by
    // then: the order above, one at a time.
    run(0);
    if(first_atlas.load() != 0 && attempts.size() > 1)
    {
      std::atomic<std::size_t> next(1);
      auto take_attempts = [&] {
        const Sequential_scope alone;
        for(std::size_t i = next++; i < attempts.size() && i < first_atlas.load(); i = next++)
          run(i);
      };
      std::future<void> beside = internal::start_beside(take_attempts);
      take_attempts();
      beside.get();
    }
    std::string tried;
    for(std::size_t i = 0; i < attempts.size() && i <= first_atlas.load(); ++i)
    {
      Outcome& out = outcomes[i];
      if(!out.ran)
        continue;
      const std::size_t t = attempts[i].first;
      const internal::Atlas_data& atlas = out.atlas;
      result.search.forms_tried = std::max(result.search.forms_tried, t + 1);
      result.search.flat_triangles = atlas.report.flat_triangles;
      result.search.flat_vertices_left = atlas.report.flat_vertices_left;
      result.search.saddle_connections = atlas.report.saddle_connections;
      result.search.separator_pairs = atlas.report.pairs;
      result.search.bent_pairs = atlas.report.bent_pairs;
      result.search.pairs_tried = atlas.report.tried;
      result.search.search_length = atlas.report.search_length;
      if(!out.failure.empty())
      {
        tried += (t == 0 ? std::string(attempts[i].second == Steps::FAR ? "; the given form farther: " : "the given form: ")
                         : "; form " + std::to_string(t + 1) + ": ") +
                 out.failure;
        continue;
      }
      result.coefficients = nearby_form(coefficients, t);
      result.map.folded_faces = out.folded;
      result.map.refinements = out.refinements;
      fill_branched_map(out.map, atlas.corner_uv, &atlas.face_chart, result.map);
      result.charts = atlas.charts;
      for(const internal::Separator_data& s : atlas.separators)
      {
        Handle_separator separator;
        separator.first_zero = std::size_t(s.from);
        separator.second_zero = std::size_t(s.to);
        for(int v : s.vertices)
          separator.vertices.push_back(std::size_t(v));
        separator.segment = s.holonomy;
        separator.legs = s.legs;
        result.separators.push_back(separator);
      }
      result.transition_residual = atlas.transition_residual;
      return result;
    }
    result.code = Error_code::ERROR_ATLAS_FAILED;
    result.message = "no conformal atlas for " +
                     (forms == 1 ? std::string("this form") : "this form nor the " + std::to_string(forms - 1) +
                                                                 " forms tried near it") + " (" + tried + ")";
    return result;
  }

  /// `conformal_atlas()` with its options as named parameters (see
  /// `parameters`): `search_length`, `search_doublings`,
  /// `candidates_per_separator` and `forms_to_try`, the fields of `Atlas_options`.
  /// \param coefficients `number_of_forms()` complex coefficients.
  /// \param np the named parameters.
  template <class NamedParameters,
            std::enable_if_t<internal::Is_named_parameters<NamedParameters>::value, int> = 0>
  Conformal_atlas<TriangleMesh> conformal_atlas(const Eigen::VectorXcd& coefficients, const NamedParameters& np) const
  {
    return conformal_atlas(coefficients, internal::atlas_options(np));
  }

  /// \name Choosing a form
  /// @{

  /// Non-uniformity of the conformal factor of the map of \f$\sum_j c_j \Phi_j\f$:
  /// the area-weighted standard deviation of the log of the conformal factor
  /// \f$(|\nabla \mathrm{Re}\,\phi|^2 + |\nabla \mathrm{Im}\,\phi|^2)/2\f$ over the faces
  /// (0 for a map that scales all faces alike; invariant under \f$\phi \to \lambda\phi\f$). The log measures ratios,
  /// so a region shrunk ten times weighs as much as one enlarged ten times.
  /// \param coefficients `number_of_forms()` complex coefficients.
  /// \param value the non-uniformity (unchanged on failure).
  /// \return `Error_code::OK`, or the error of `check_coefficients()`, or `Error_code::ERROR_INVALID_COEFFICIENTS` when the form overflows.
  Error_code non_uniformity(const Eigen::VectorXcd& coefficients, double& value) const
  {
    Eigen::VectorXcd form;
    const Error_code code = checked_combination(coefficients, form);
    if(code == Error_code::OK)
      value = uniformity().operator()(coefficients);
    return code;
  }

  /// The coefficients of the most uniform form (Gu and Yau section 3.3; Jin
  /// et al. 2004): the minimum of `non_uniformity()` over all combinations, by
  /// a quasi-Newton descent (BFGS with a backtracking line search and the
  /// analytic gradient) over their 2n real coordinates from the best basis form
  /// and from the sum of the basis forms (at most `evaluations` evaluations
  /// each). Never worse than the best basis form. Unit norm. On a bordered
  /// mesh the coefficients are real: only real combinations of its forms map
  /// the border to horizontal segments, which `branched_map()` needs where a
  /// fold meets the border (the measure does not change when a form is
  /// multiplied by a complex number, so only forms whose border is not straight
  /// are left out).
  /// \param evaluations evaluation budget per start, at least 1.
  /// \return `number_of_forms()` coefficients; an empty vector when `!is_valid()` or
  ///         `evaluations` < 1 (which the queries taking coefficients refuse with
  ///         `Error_code::ERROR_WRONG_NUMBER_OF_COEFFICIENTS`, or `error_code()`).
  Eigen::VectorXcd most_uniform_form(int evaluations = 400) const
  {
    if(!is_valid() || evaluations < 1)
      return Eigen::VectorXcd();
    return internal::most_uniform_combination(uniformity(), int(number_of_forms()), evaluations, is_bordered());
  }
  /// @}

  /// \name Zero points
  /// @{

  /// The zeros of \f$\sum_j c_j \Phi_j\f$ at interior vertices, with their
  /// multiplicity: minus the discrete Poincare-Hopf index of the gradient of its
  /// real part (Levi-Civita connection of the mesh). The indices are integers and
  /// sum exactly to the Euler characteristic on a closed mesh, so the
  /// multiplicities of a closed mesh of genus g sum to 2g - 2. A vertex of
  /// positive index (a pole, which a holomorphic form does not have) is
  /// reported with a negative multiplicity.
  /// \param coefficients `number_of_forms()` complex coefficients.
  /// \param zero_points the zeros (replaced on success, unchanged on failure).
  /// \return `Error_code::OK`, or the error of `check_coefficients()`, or `Error_code::ERROR_INVALID_COEFFICIENTS` when the form overflows.
  Error_code zeros(const Eigen::VectorXcd& coefficients, std::vector<Zero_point>& zero_points) const
  {
    Eigen::VectorXcd form;
    const Error_code code = checked_combination(coefficients, form);
    if(code != Error_code::OK)
      return code;
    const std::vector<int> index = internal::vertex_indices(topology_.data().mesh, form);
    zero_points.clear();
    for(std::size_t v = 0; v < index.size(); ++v)
      if(index[v] != 0)
        zero_points.push_back(Zero_point{topology_.descriptors().vertices[v], -index[v]});
    return Error_code::OK;
  }

  /// The vertices where the stretching factor of Gu and Yau (eq. 24),
  /// \f$s(u) = \frac{1}{\mathrm{valence}(u)}\sum_{uv} |\phi(uv)|^2 / |uv|^2\f$,
  /// is a strict local minimum: the paper's approximation of the zeros, to
  /// compare with `zeros()`.
  /// \param coefficients `number_of_forms()` complex coefficients.
  /// \param minima the vertices (replaced on success, unchanged on failure).
  /// \return `Error_code::OK`, or the error of `check_coefficients()`, or `Error_code::ERROR_INVALID_COEFFICIENTS` when the form overflows.
  Error_code stretching_factor_minima(const Eigen::VectorXcd& coefficients, std::vector<vertex_descriptor>& minima) const
  {
    Eigen::VectorXcd form;
    const Error_code code = checked_combination(coefficients, form);
    if(code != Error_code::OK)
      return code;
    const internal::Indexed_mesh& m = topology_.data().mesh;
    minima.clear();
    for(int v : internal::strict_local_minima(m, internal::stretching_factor(m, form)))
      minima.push_back(topology_.descriptors().vertices[v]);
    return Error_code::OK;
  }
  /// @}

  /// The image of each boundary loop under the map of `integrate()` (empty on a
  /// closed mesh). With real coefficients on a bordered mesh every boundary
  /// edge maps to a horizontal segment: `vertical_deviation` is then round-off.
  /// \param coefficients `number_of_forms()` complex coefficients.
  /// \param images one per boundary loop (replaced on success, unchanged on failure).
  /// \return `Error_code::OK`, or the error of `check_coefficients()`, or `Error_code::ERROR_INVALID_COEFFICIENTS` when the form overflows.
  Error_code boundary_images(const Eigen::VectorXcd& coefficients, std::vector<Boundary_image>& images) const
  {
    Eigen::VectorXcd form;
    const Error_code code = checked_combination(coefficients, form);
    if(code == Error_code::OK)
      images = internal::boundary_images(topology_.data().mesh, internal::integrate_over_fundamental_domain(
                                                                  topology_.data().mesh, topology_.data().cut, form));
    return code;
  }
  /// @}

private:
  // A midpoint refinement of the mesh and the basis of forms solved on it.
  struct Refined_basis
  {
    internal::Midpoint_refinement refinement;
    internal::Holomorphic_basis basis;
  };
  // The refinements solved so far, level 1 first; no_more once one could not be.
  struct Refined_bases
  {
    std::vector<Refined_basis> levels;
    bool no_more = false;
  };

  // The harmonic basis with the Laplacian of the intrinsic Delaunay
  // triangulation of a closed mesh. The homology comes first (no second
  // thread): its cocycles are carried onto the flipped edges. The potentials
  // live on the vertices, which the flips keep, so the forms on the input's
  // edges are the input's cocycles minus their differences, as with the
  // cotangent Laplacian; the Gram matrix and the residuals are those of the
  // flipped triangulation, where the forms are harmonic.
  void solve_on_intrinsic_delaunay_triangulation(const Holomorphic_options& options)
  {
    topology_.compute_homology();
    if(!topology_.is_valid())
    {
      code_ = topology_.error_code();
      message_ = topology_.error_message();
      return;
    }
    const auto start = std::chrono::steady_clock::now();
    internal::Topology_data flipped;
    if(!internal::intrinsic_delaunay_homology(topology_.data(), flipped, basis_.star, intrinsic_flips_))
    {
      code_ = Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
      message_ = "an edge of the intrinsic Delaunay triangulation crosses a homology cut more than 127 times; "
                 "use the cotangent Laplacian";
      return;
    }
    const double flips_ms = internal::elapsed_ms(start);
    code_ = internal::compute_holomorphic_basis(flipped, solver_, 0, options.exact_complex_structure,
                                                [] { return true; }, false, basis_, message_);
    internal::release_factorization(solver_);
    basis_.timings.assembly_ms += flips_ms;
    laplacian_ = Laplacian_discretization::INTRINSIC_DELAUNAY;
  }

  // The edge values of sum_j c_j Phi_j after check_coefficients(), and
  // Error_code::ERROR_INVALID_COEFFICIENTS when they overflow; `form` is unchanged on failure.
  Error_code checked_combination(const Eigen::VectorXcd& coefficients, Eigen::VectorXcd& form) const
  {
    const Error_code code = check_coefficients(coefficients);
    if(code != Error_code::OK)
      return code;
    Eigen::VectorXcd values = combination(coefficients);
    if(!values.allFinite())
      return Error_code::ERROR_INVALID_COEFFICIENTS;
    form.swap(values);
    return Error_code::OK;
  }

  // The message of a failed check of coefficients, naming the numbers.
  std::string coefficient_message(Error_code code, const Eigen::VectorXcd& coefficients) const
  {
    if(code == Error_code::ERROR_WRONG_NUMBER_OF_COEFFICIENTS)
      return std::to_string(coefficients.size()) + " coefficients given, " + std::to_string(number_of_forms()) +
             " expected (number_of_forms())";
    if(code == Error_code::ERROR_INVALID_COEFFICIENTS)
      return "the coefficients must be finite, not all zero, and give a finite form";
    return message_;
  }

  // The t-th form tried for an atlas: the given one (t = 0), then the given
  // one plus a perturbation of norm 0.2 t in a direction drawn from a
  // generator with a fixed seed (std::minstd_rand, whose sequence the
  // standard specifies), so that the forms tried are the same everywhere.
  static Eigen::VectorXcd nearby_form(const Eigen::VectorXcd& c, std::size_t t)
  {
    const Eigen::VectorXcd unit = c / c.norm();
    if(t == 0)
      return c;
    std::minstd_rand random{std::uint_fast32_t(t)};
    Eigen::VectorXcd d(c.size());
    for(Eigen::Index k = 0; k < d.size(); ++k)
    {
      const double x = double(random()) / double(std::minstd_rand::max()) - 0.5;
      const double y = double(random()) / double(std::minstd_rand::max()) - 0.5;
      d[k] = std::complex<double>(x, y);
    }
    const Eigen::VectorXcd perturbed = unit + (0.2 * double(t) / d.norm()) * d;
    return perturbed / perturbed.norm();
  }

  // The map of the form with its folds mapped again (see branched_map()),
  // on the input mesh or, where a fold cannot be mapped again there, on its
  // midpoint refinements (`refinements` of them). The last map that needed
  // a refinement is kept (refined_map_): branched_map() and then
  // conformal_atlas() of the same form, as gcparam calls them, solve once;
  // the forms of `bases`, those of one call of conformal_atlas(), are solved
  // once on each refinement.
  internal::Refined_map unfolded_map(const Eigen::VectorXcd& coefficients, std::size_t& folded, std::size_t& refinements,
                                     std::string& failure, Refined_bases& bases) const
  {
    const std::shared_ptr<const Mapped_form> kept = refined_map_;
    if(kept && kept->coefficients.size() == coefficients.size() && kept->coefficients == coefficients)
    {
      folded = kept->folded;
      refinements = kept->refinements;
      failure.clear();
      return kept->map;
    }
    const internal::Indexed_mesh& m = topology_.data().mesh;
    internal::Refined_map map(m, corner_coordinates(coefficients));
    const internal::Fold_repair_result repair = internal::repair_folds(map);
    folded = repair.folded_faces;
    failure = repair.failure;
    refinements = 0;
    if(!failure.empty() && !is_bordered())
      map_on_refinements(coefficients, map, refinements, failure, bases);
    if(refinements > 0 && failure.empty())
      refined_map_ = std::make_shared<const Mapped_form>(Mapped_form{coefficients, map, folded, refinements});
    return map;
  }

  // The last resort of unfolded_map() on a closed mesh: the form solved
  // again, with the same Laplacian, complex structure and solver type, on the
  // mesh with every face split into four (the same surface; its homology,
  // hence the coefficients, carried over exactly, see midpoint_refinement.h),
  // up to `max_refinements` times, until its folds can all be mapped again.
  // The form's digits then differ from the input's by the discretization
  // error; Branched_map::refinements says so. The basis of each refinement
  // is solved once and kept in `bases`.
  void map_on_refinements(const Eigen::VectorXcd& coefficients, internal::Refined_map& map, std::size_t& refinements,
                          std::string& failure, Refined_bases& bases) const
  {
    const std::string on_input = failure;
    for(std::size_t level = 1; level <= max_refinements; ++level)
    {
      if(bases.levels.size() < level && !solve_next_refinement(bases))
        return;
      const Refined_basis& r = bases.levels[level - 1];
      const Eigen::VectorXcd values =
        internal::combine_harmonic_forms(r.basis, r.refinement.topology, r.basis.normalization * coefficients);
      internal::Refined_map fine(r.refinement.topology.mesh, internal::integrate_over_fundamental_domain(
                                                               r.refinement.topology.mesh, r.refinement.topology.cut, values));
      const internal::Fold_repair_result repair = internal::repair_folds(fine, &r.refinement.input_face);
      if(repair.failure.empty())
      {
        map = internal::map_on_input(topology_.data().mesh, r.refinement, fine);
        refinements = level;
        failure.clear();
        return;
      }
      failure = on_input + "; nor on the mesh with each face split into " + std::to_string(std::size_t(1) << (2 * level)) +
                " (" + repair.failure + ")";
    }
  }

  // Refines the last level of `bases` (or the input mesh) and solves the
  // basis of forms there; false, and no more levels, where the refinement
  // would have more than max_refined_faces faces or cannot be solved.
  bool solve_next_refinement(Refined_bases& bases) const
  {
    const std::size_t level = bases.levels.size() + 1;
    // The memory of a whole pipeline on that many faces is not the caller's to spend unasked.
    if(bases.no_more || (std::size_t(1) << (2 * level)) * topology_.number_of_faces() > max_refined_faces)
      return false;
    bases.no_more = true;
    Refined_basis r;
    const internal::Midpoint_refinement input; // level 0: no input faces or corners to carry
    const internal::Midpoint_refinement& coarse = level == 1 ? input : bases.levels.back().refinement;
    if(!internal::refine_at_midpoints(level == 1 ? topology_.data() : coarse.topology, coarse.input_face, coarse.corners,
                                      r.refinement))
      return false;
    internal::Topology_data flipped;
    const internal::Topology_data* solved = &r.refinement.topology;
    std::size_t flips = 0;
    if(laplacian_ == Laplacian_discretization::INTRINSIC_DELAUNAY)
    {
      if(!internal::intrinsic_delaunay_homology(r.refinement.topology, flipped, r.basis.star, flips))
        return false;
      solved = &flipped;
    }
    // A solver of its own: a copy of solver_ would share its factorization
    // with the caller's traits and with other threads calling this.
    Solver_traits solver;
    std::string message;
    if(internal::compute_holomorphic_basis(*solved, solver, 0, exact_complex_structure_, [] { return true; }, false,
                                           r.basis, message) != Error_code::OK)
      return false;
    bases.levels.push_back(std::move(r));
    bases.no_more = false;
    return true;
  }

  // Fills `out` from a refined map with corner coordinates `uv` (and charts).
  void fill_branched_map(const internal::Refined_map& map, const std::vector<std::complex<double> >& uv,
                         const std::vector<int>* charts, Branched_map<TriangleMesh>& out) const
  {
    const auto& d = topology_.descriptors();
    const std::size_t nv = map.number_of_vertices(), nf = map.number_of_faces(), input = map.number_of_input_vertices();
    out.input_vertices = d.vertices;
    out.points.resize(nv);
    for(std::size_t v = 0; v < nv; ++v)
    {
      out.points[v] = map.point(int(v));
      if(v < input)
        continue;
      // Barycentric coordinates from the indexed corner order to CGAL's, which starts at halfedge(f).
      const internal::Face_point p = map.location(int(v));
      int first = 0;
      while(first < 2 && d.halfedges[std::size_t(3 * p.face + first)] != halfedge(d.faces[std::size_t(p.face)], tm_))
        ++first;
      std::array<double, 3> w;
      for(int k = 0; k < 3; ++k)
        w[std::size_t(k)] = p.weights[std::size_t((first + k) % 3)];
      out.new_vertices.emplace_back(d.faces[std::size_t(p.face)], w);
    }
    out.triangles.resize(nf);
    out.triangle_faces.resize(nf);
    out.corner_uv.resize(nf);
    std::vector<int> pieces(topology_.number_of_faces(), 0);
    for(std::size_t f = 0; f < nf; ++f)
    {
      for(int k = 0; k < 3; ++k)
      {
        out.triangles[f][std::size_t(k)] = std::size_t(map.source(int(3 * f) + k));
        out.corner_uv[f][std::size_t(k)] = uv[3 * f + std::size_t(k)];
      }
      out.triangle_faces[f] = d.faces[std::size_t(map.parent(int(f)))];
      ++pieces[std::size_t(map.parent(int(f)))];
    }
    out.split_faces = std::size_t(std::count_if(pieces.begin(), pieces.end(), [](int n) { return n > 1; }));
    if(charts)
      out.triangle_charts = *charts;
    // Branch points: the angle turned around each vertex (pi per turn on the border).
    std::vector<double> angle(nv, 0.);
    for(std::size_t h = 0; h < 3 * nf; ++h)
      angle[std::size_t(map.source(int(h)))] += std::arg((map.uv(internal::Indexed_mesh::prev(int(h))) - map.uv(int(h))) /
                                                         (map.uv(internal::Indexed_mesh::next(int(h))) - map.uv(int(h))));
    std::vector<char> border(nv, 0);
    for(std::size_t h = 0; h < 3 * nf; ++h)
      if(map.twin(int(h)) == internal::no_index)
        border[std::size_t(map.source(int(h)))] = border[std::size_t(map.target(int(h)))] = 1;
    const double pi = 3.14159265358979323846;
    for(std::size_t v = 0; v < nv; ++v)
    {
      const long turns = std::lround(angle[v] / ((border[v] ? 1. : 2.) * pi));
      if(turns > 1)
        out.branch_points.push_back(typename Branched_map<TriangleMesh>::Branch_point{v, int(turns - 1)});
    }
    // The distortion reads the points and the corners only: no edges, no
    // twins (on large meshes a whole indexed copy would be the peak of the map).
    internal::Indexed_mesh triangles;
    triangles.number_of_vertices = nv;
    triangles.number_of_faces = nf;
    triangles.face_vertex = map.face_vertices();
    triangles.points = std::move(out.points);
    out.distortion = internal::measure_distortion(triangles, uv);
    out.points = std::move(triangles.points);
  }

  const internal::Uniformity_measure& uniformity() const
  {
    if(!uniformity_)
      uniformity_ = std::make_shared<internal::Uniformity_measure>(
        topology_.data().mesh, is_bordered() ? forms_ : normalized_forms());
    return *uniformity_;
  }

  std::vector<std::complex<double> > corner_coordinates(const Eigen::VectorXcd& coefficients) const
  {
    return internal::integrate_over_fundamental_domain(topology_.data().mesh, topology_.data().cut,
                                                       combination(coefficients));
  }

  // Writes corner coordinates (corner h = source of indexed halfedge h) into
  // the user's map, which holds the corner at target(h) of each halfedge h.
  template <class HalfedgeUVMap>
  void write_corners(const std::vector<std::complex<double> >& uv, HalfedgeUVMap uv_map) const
  {
    typedef typename boost::property_traits<HalfedgeUVMap>::value_type Point_2;
    const auto& d = topology_.descriptors();
    for(std::size_t h = 0; h < uv.size(); ++h)
    {
      const std::complex<double>& z = uv[internal::Indexed_mesh::next(int(h))];
      put(uv_map, d.halfedges[h], Point_2(z.real(), z.imag()));
    }
  }

  // The edge values of sum_j c_j Phi_j. Closed meshes keep only the
  // potentials of the harmonic basis and the 2g x g normalization, not the
  // E x g normalized forms.
  Eigen::VectorXcd combination(const Eigen::VectorXcd& coefficients) const
  {
    if(is_bordered())
    {
      Eigen::VectorXcd values(forms_.rows());
      internal::advise_huge_pages(values.data(), std::size_t(values.size()) * sizeof(std::complex<double>));
      values.noalias() = forms_ * coefficients;
      return values;
    }
    return internal::combine_harmonic_forms(basis_, topology_.data(), basis_.normalization * coefficients);
  }

  // Closed mesh: the E x g normalized forms Phi_j, column by column.
  Eigen::MatrixXcd normalized_forms() const
  {
    Eigen::MatrixXcd forms(Eigen::Index(topology_.number_of_edges()), basis_.normalization.cols());
    for(Eigen::Index j = 0; j < forms.cols(); ++j)
      forms.col(j) = internal::combine_harmonic_forms(basis_, topology_.data(), basis_.normalization.col(j));
    return forms;
  }

  const TriangleMesh& tm_;
  Surface_topology<TriangleMesh> topology_;
  Solver_traits solver_;
  Error_code code_ = Error_code::OK;
  std::string message_;
  internal::Holomorphic_basis basis_;   // of the mesh, or of its double cover
  Eigen::MatrixXcd forms_;              // bordered: E x number_of_forms(), the symmetric forms
  internal::Double_cover cover_;
  internal::Topology_data cover_topology_;
  double cover_topology_ms_ = 0.;
  Laplacian_discretization laplacian_ = Laplacian_discretization::COTANGENT;
  bool exact_complex_structure_ = false;
  // Midpoint refinements a branched map may solve on (each four times the
  // faces), and the most faces a refinement may have (about 2 GB).
  static constexpr std::size_t max_refinements = 2;
  static constexpr std::size_t max_refined_faces = 4000000;
  std::size_t intrinsic_flips_ = 0;
  mutable std::shared_ptr<internal::Uniformity_measure> uniformity_; // built on first use
  // A form whose map was solved again on a refinement, and that map (see unfolded_map()).
  struct Mapped_form
  {
    Eigen::VectorXcd coefficients;
    internal::Refined_map map;
    std::size_t folded, refinements;
  };
  mutable std::shared_ptr<const Mapped_form> refined_map_;
};

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_HOLOMORPHIC_ONE_FORMS_H
