// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_SURFACE_TOPOLOGY_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_SURFACE_TOPOLOGY_H

#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/parameters.h>
#include <CGAL/Global_conformal_parameterization/quality_measures.h>
#include <CGAL/Global_conformal_parameterization/validate.h>
#include <CGAL/Global_conformal_parameterization/internal/Topology_data.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/graph_traits.hpp>

#include <chrono>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationTopology
/// How the two spanning trees of the tree-cotree decomposition are chosen.
enum class Tree_cotree_strategy
{
  /// Shortest-path tree of the vertices (Dijkstra on edge lengths), and a
  /// maximum spanning tree of the dual graph weighted by the length of the
  /// loop each edge closes: the greedy system of loops of Erickson and
  /// Whittlesey, the shortest system of loops through the base vertex.
  SHORTEST_LOOPS,
  /// Breadth-first trees of the vertices and of the faces: cheaper to
  /// explain, with far longer loops (kept for comparison).
  BREADTH_FIRST
};

/// \ingroup PkgGlobalConformalParameterizationTopology
/// Options of `Surface_topology`.
struct Topology_options
{
  /// How the trees are chosen.
  Tree_cotree_strategy strategy = Tree_cotree_strategy::SHORTEST_LOOPS;
  /// Position, in the order of `vertices(tm)`, of the root of both trees (the
  /// base point of the greedy system of loops).
  std::size_t base_vertex = 0;
};

/// \cond SKIP_IN_MANUAL
namespace internal {
// The options of `Surface_topology` given as named parameters, over the
// defaults (`base_vertex`, a descriptor, is read by `Surface_topology`).
template <class NamedParameters>
Topology_options topology_options(const NamedParameters& np)
{
  Topology_options options;
  read_parameter(np, parameter_tags::tree_cotree_strategy_t(), options.strategy);
  return options;
}
} // namespace internal
/// \endcond

/// \ingroup PkgGlobalConformalParameterizationTopology
///
/// The exact topology of a triangle mesh: Euler characteristic, boundary
/// loops, genus, a tree-cotree decomposition, homology generators, the dual
/// integer cohomology basis, the intersection form, a symplectic basis and a
/// cut graph that opens the surface into one topological disk.
///
/// Everything here is computed with integers only; no tolerance is involved.
/// The input is validated first (see `validate_triangle_mesh()`); on invalid
/// input `error_code()` says why. Every query may still be called then: the
/// counts are 0 (or, when only the base vertex was out of range, the counts
/// of vertices, edges and faces are right and the others 0), there are no
/// generators, the matrices are empty, `cut_graph()` marks nothing,
/// `cocycle()` returns the error code and writes nothing.
///
/// Homology generators: leftover edge k of the tree-cotree decomposition
/// closes the loop \f$\gamma_k\f$ made of that edge and the primal-tree paths
/// from its two ends to their lowest common ancestor (a simple loop; the
/// trees are rooted at the base vertex). The cocycle
/// \f$\zeta_k\f$ is 1 on that edge, 0 on the primal tree and on the other
/// leftovers, and closed; hence \f$\zeta_k(\gamma_j) = \delta_{kj}\f$. On a
/// closed surface of genus g there are 2g generators; on a bordered one
/// 2g + b - 1, a basis of its first homology.
///
/// Intersection form (closed surfaces): \f$K_{ij} = \int \zeta_i \wedge \zeta_j\f$
/// with the per-face wedge of Gu and Yau (SGP 2003, eq. 10); 6K is an integer
/// sum, K is skew-symmetric and unimodular. A unimodular P with
/// \f$P^T K P = J = \begin{pmatrix} 0 & I \\ -I & 0 \end{pmatrix}\f$ gives the
/// symplectic cohomology basis \f$\zeta P\f$ and the canonical cycles
/// \f$(a_1..a_g, b_1..b_g) = \gamma P^{-T}\f$ (column m of \f$P^{-T}\f$ holds the
/// coefficients of cycle m on the generators), with \f$a_i \cdot b_j = \delta_{ij}\f$.
///
/// One-form convention: a discrete 1-form is one number per edge, its
/// integral along `halfedge(e, tm)`.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`.
template <class TriangleMesh>
class Surface_topology
{
public:
  /// Vertex descriptor of the mesh.
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  /// Halfedge descriptor of the mesh.
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  /// Edge descriptor of the mesh.
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  /// Face descriptor of the mesh.
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  /// Dense integer matrix (Eigen, `long long` entries).
  typedef internal::Integer_matrix_type Integer_matrix;

  /// Validates `tm` and computes its topology. `tm` is not modified; it must
  /// outlive this object.
  ///
  /// \param tm the triangle mesh.
  /// \param options the tree strategy and base vertex.
  /// \param np optional named parameters: `vertex_point_map` (default
  ///        `get(CGAL::vertex_point, tm)`) and `geom_traits` (default: the
  ///        kernel of the point type), used by validation, and `base_vertex`, a
  ///        vertex descriptor, which replaces `options.base_vertex`.
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Surface_topology(const TriangleMesh& tm,
                            const Topology_options& options = Topology_options(),
                            const NamedParameters& np = CGAL::parameters::default_values())
    : Surface_topology(tm, options, np, internal::Deferred_homology())
  {
    compute_homology();
  }

  /// Validates `tm` and computes its topology, with CGAL's named parameters
  /// second: `Surface_topology<Mesh> t(tm, parameters::vertex_point_map(vpm).base_vertex(v));`.
  /// \param tm the triangle mesh.
  /// \param np named parameters (see `parameters`): `vertex_point_map`,
  ///        `geom_traits`, `tree_cotree_strategy` and `base_vertex` (a vertex
  ///        descriptor of `tm`, default the first of `vertices(tm)`).
  template <class NamedParameters,
            std::enable_if_t<internal::Is_named_parameters<NamedParameters>::value, int> = 0>
  Surface_topology(const TriangleMesh& tm, const NamedParameters& np)
    : Surface_topology(tm, internal::topology_options(np), np)
  {
  }

  /// \cond SKIP_IN_MANUAL
  // Validation, indexing and the counts (boundary loops, Euler characteristic,
  // genus) only; `compute_homology()` completes the object. This lets
  // `Holomorphic_one_forms` compute the homology beside the factorization.
  template <class NamedParameters>
  Surface_topology(const TriangleMesh& tm, const Topology_options& options, const NamedParameters& np,
                   internal::Deferred_homology)
    : tm_(tm), options_(options)
  {
    auto clock = std::chrono::steady_clock::now();
    const Validation_report report = validate_triangle_mesh(tm, np);
    timings_.validation_ms = internal::elapsed_ms(clock);
    clock = std::chrono::steady_clock::now();
    if(!report.is_valid())
    {
      code_ = report.code;
      message_ = report.message;
      return;
    }
    auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::vertex_point),
                                                  get_const_property_map(CGAL::vertex_point, tm));
    internal::build_indexed_mesh(tm, vpm, data_.mesh, descriptors_);
    if(!read_base_vertex(np))
    {
      code_ = Error_code::ERROR_WRONG_PARAMETER;
      message_ = "the base vertex given as a named parameter is not a vertex of the mesh";
      return;
    }
    if(options_.base_vertex >= data_.mesh.number_of_vertices)
    {
      code_ = Error_code::ERROR_WRONG_PARAMETER;
      message_ = "base vertex " + std::to_string(options_.base_vertex) + " is out of range (the mesh has " +
                 std::to_string(data_.mesh.number_of_vertices) + " vertices)";
      return;
    }
    internal::count_topology(data_);
    timings_.topology_ms = internal::elapsed_ms(clock);
  }

  // Tree-cotree, generators, cocycles, intersection form, symplectic basis
  // and cut graph, after the deferred constructor. Reads the indexed mesh
  // only, and writes nothing that another reader of it uses.
  void compute_homology()
  {
    if(!is_valid())
      return;
    const auto clock = std::chrono::steady_clock::now();
    internal::compute_homology(data_, int(options_.base_vertex),
                               options_.strategy == Tree_cotree_strategy::SHORTEST_LOOPS);
    timings_.homology_ms = internal::elapsed_ms(clock);
    timings_.topology_ms += timings_.homology_ms;
    if(!data_.failure.empty())
    {
      code_ = Error_code::ERROR_TOPOLOGY_CHECK_FAILED;
      message_ = "exact check failed: " + data_.failure;
    }
  }
  /// \endcond

  /// \name Status
  /// @{

  /// `Error_code::OK`, or why the input was rejected.
  Error_code error_code() const { return code_; }
  /// Empty on success; otherwise a message naming the offending element.
  const std::string& error_message() const { return message_; }
  /// `true` if the input was valid and everything was computed.
  bool is_valid() const { return code_ == Error_code::OK; }
  /// Time spent in validation and in the topology (the other stages are 0).
  const Stage_timings& timings() const { return timings_; }
  /// @}

  /// \name Invariants
  /// @{

  /// Number of vertices.
  std::size_t number_of_vertices() const { return data_.mesh.number_of_vertices; }
  /// Number of edges.
  std::size_t number_of_edges() const { return data_.mesh.number_of_edges; }
  /// Number of faces.
  std::size_t number_of_faces() const { return data_.mesh.number_of_faces; }
  /// Number of boundary loops b.
  std::size_t number_of_boundary_loops() const { return data_.boundary_loops; }
  /// `true` if the mesh has no boundary.
  bool is_closed() const { return data_.boundary_loops == 0; }
  /// Euler characteristic V - E + F = 2 - 2g - b.
  long long euler_characteristic() const { return data_.euler_characteristic; }
  /// Genus g.
  int genus() const { return data_.genus; }
  /// @}

  /// \name Homology and cohomology
  /// @{

  /// Number of generators: 2g on a closed mesh, 2g + b - 1 on a bordered one.
  std::size_t number_of_generators() const { return data_.generators.size(); }

  /// Generator loop \f$\gamma_k\f$: a simple closed sequence of halfedges
  /// (`target` of each is the `source` of the next), starting with leftover
  /// edge k. On a bordered mesh a halfedge may be a border halfedge.
  /// Empty when k >= `number_of_generators()`.
  std::vector<halfedge_descriptor> generator(std::size_t k) const
  {
    std::vector<halfedge_descriptor> loop;
    if(k >= number_of_generators())
      return loop;
    loop.reserve(data_.generators[k].size());
    for(int de : data_.generators[k])
    {
      const int e = internal::edge_of(de);
      const int h = data_.mesh.edge_halfedge[e];
      const halfedge_descriptor hd = descriptors_.halfedges[h];
      loop.push_back(data_.mesh.halfedge_sign[h] == internal::direction_sign(de) ? hd : opposite(hd, tm_));
    }
    return loop;
  }

  /// Euclidean length of generator loop k; NaN when k >= `number_of_generators()`.
  double generator_length(std::size_t k) const
  {
    return k < data_.generator_lengths.size() ? data_.generator_lengths[k] : std::numeric_limits<double>::quiet_NaN();
  }

  /// Writes the integer cocycle \f$\zeta_k\f$ into `cocycle_map`: for each
  /// edge e, its integral along `halfedge(e, tm)`, in {-1, 0, 1}.
  /// \tparam EdgeIntMap a writable property map from `edge_descriptor` to an integer type.
  /// \param k the generator index.
  /// \param cocycle_map the output map.
  /// \return `Error_code::OK`; `error_code()` when `!is_valid()`; `Error_code::ERROR_WRONG_PARAMETER` when
  ///         k >= `number_of_generators()` (nothing is written then).
  template <class EdgeIntMap>
  Error_code cocycle(std::size_t k, EdgeIntMap cocycle_map) const
  {
    if(!is_valid())
      return code_;
    if(k >= data_.cocycles.size())
      return Error_code::ERROR_WRONG_PARAMETER;
    for(std::size_t e = 0; e < data_.mesh.number_of_edges; ++e)
      put(cocycle_map, descriptors_.edges[e], descriptors_.edge_orientation[e] * data_.cocycles[k][e]);
    return Error_code::OK;
  }

  /// Exact intersection form \f$K_{ij} = \int \zeta_i \wedge \zeta_j\f$ of the
  /// cocycles (closed meshes; empty on a bordered mesh, whose form comes from
  /// its double cover).
  const Integer_matrix& intersection_form() const { return data_.intersection_form; }

  /// `true` if a symplectic basis was found (closed meshes).
  bool has_symplectic_basis() const { return data_.symplectic.success; }

  /// Unimodular P with \f$P^T K P = J\f$: column m holds the coefficients of
  /// the symplectic cocycle m on the \f$\zeta_k\f$.
  const Integer_matrix& symplectic_basis() const { return data_.symplectic.P; }

  /// \f$P^{-T}\f$: column m holds the coefficients of canonical cycle m
  /// (\f$a_1..a_g\f$, then \f$b_1..b_g\f$) on the generators \f$\gamma_k\f$.
  Integer_matrix canonical_cycles() const { return data_.symplectic.P_inverse.transpose(); }
  /// @}

  /// \name Cut graph
  /// @{

  /// Marks in `seam_map` the edges of the cut graph: cut along them (for
  /// instance with `CGAL::Seam_mesh`), the surface becomes one topological
  /// disk, the fundamental domain. On a closed mesh of genus g > 0 it is the
  /// primal tree plus the 2g leftover edges, pruned of dangling branches; on a
  /// bordered mesh it joins the boundary loops; on a sphere it is one edge;
  /// on a disk it is empty. Border edges are never marked.
  /// \tparam EdgeBoolMap a writable property map from `edge_descriptor` to `bool`.
  /// \param seam_map the output map; every edge is written (none when `!is_valid()`).
  /// \return the number of edges marked (0 when `!is_valid()`). To give the
  ///         cut to `CGAL::Seam_mesh`, use `add_cut_graph_seams()`: the seam
  ///         mesh needs more than this map.
  template <class EdgeBoolMap>
  std::size_t cut_graph(EdgeBoolMap seam_map) const
  {
    std::size_t marked = 0;
    if(!is_valid())
      return marked;
    for(std::size_t e = 0; e < data_.mesh.number_of_edges; ++e)
    {
      put(seam_map, descriptors_.edges[e], bool(data_.cut[e]));
      marked += data_.cut[e] ? 1 : 0;
    }
    return marked;
  }

  /// The mesh given to the constructor.
  const TriangleMesh& mesh() const { return tm_; }

  /// Number of edges in the primal tree (V - 1).
  std::size_t number_of_primal_tree_edges() const { return count(data_.tree_cotree.in_primal_tree); }
  /// Number of edges in the dual tree (F - 1 on a closed mesh, F on a bordered one,
  /// whose dual graph has one extra node for the outside).
  std::size_t number_of_dual_tree_edges() const { return count(data_.tree_cotree.in_dual_tree); }
  /// @}

  /// \cond SKIP_IN_MANUAL
  const internal::Topology_data& data() const { return data_; }
  const internal::Mesh_descriptors<TriangleMesh>& descriptors() const { return descriptors_; }
  /// \endcond

private:
  // Replaces `options_.base_vertex` by the position of the named parameter
  // `base_vertex`, where it is given; false if it is not a vertex of the mesh.
  template <class NamedParameters>
  bool read_base_vertex(const NamedParameters& np)
  {
    typedef internal::parameter_tags::base_vertex_t Tag;
    if constexpr(CGAL::parameters::is_default_parameter<NamedParameters, Tag>::value)
      return true;
    else
    {
      const vertex_descriptor base = CGAL::parameters::get_parameter(np, Tag());
      for(std::size_t v = 0; v < descriptors_.vertices.size(); ++v)
        if(descriptors_.vertices[v] == base)
        {
          options_.base_vertex = v;
          return true;
        }
      return false;
    }
  }

  static std::size_t count(const std::vector<char>& flags)
  {
    std::size_t n = 0;
    for(char f : flags) n += f ? 1 : 0;
    return n;
  }

  const TriangleMesh& tm_;
  Topology_options options_;
  Error_code code_ = Error_code::OK;
  std::string message_;
  Stage_timings timings_;
  internal::Topology_data data_;
  internal::Mesh_descriptors<TriangleMesh> descriptors_;
};

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_SURFACE_TOPOLOGY_H
