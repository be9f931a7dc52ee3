// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_HOLOMORPHIC_BASIS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_HOLOMORPHIC_BASIS_H

#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/quality_measures.h>
#include <CGAL/Global_conformal_parameterization/sparse_solvers.h>
#include <CGAL/Global_conformal_parameterization/internal/Topology_data.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>
#include <CGAL/Global_conformal_parameterization/internal/second_thread.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <exception>
#include <future>
#include <utility>
#include <string>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// The harmonic and holomorphic forms of a closed mesh of genus g >= 1.
struct Holomorphic_basis
{
  std::vector<double> star;        // *1 per edge: the cotangent star, unless set before compute_holomorphic_basis()
  // omega_k = zeta_k - d0 f_k, omega_k(gamma_j) = delta_kj: column k holds the
  // potential f_k at every vertex but `pinned`, where it is 0. The E x 2g
  // forms are not stored: they are evaluated from the cocycles and these.
  int pinned = 0;
  Eigen::MatrixXd potentials;      // (V - 1) x 2g
  Eigen::MatrixXd gram;            // G_kl = <omega_k, omega_l>_*1
  Eigen::MatrixXd wedge;           // W_ij = ∫ omega_i ∧ omega_j
  Eigen::MatrixXd conjugate;       // Lambda: *omega_i = sum_j Lambda_ji omega_j, K Lambda = G
  Eigen::MatrixXd symplectic_conjugate; // P^-1 Lambda P, the same in the symplectic basis
  Eigen::MatrixXcd period_matrix;  // g x g
  Eigen::MatrixXcd normalization;  // 2g x g: harmonic * normalization are the forms with a-periods delta_ij
  Form_residuals residuals;
  Stage_timings timings;           // the assembly, factorization, solves and periods stages
};

// Replaces the Galerkin conjugate Lambda by the nearest exact complex
// structure Lambda (-Lambda^2)^(-1/2) (it squares to -I exactly). Lambda is
// skew-adjoint for the inner product G, so the square root is taken in the
// G-orthonormal frame where it becomes a symmetric eigenproblem.
inline Eigen::MatrixXd exact_complex_structure(const Eigen::MatrixXd& lambda, const Eigen::MatrixXd& gram)
{
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> g_eigen(gram);
  const Eigen::MatrixXd root = g_eigen.operatorSqrt(), inverse_root = g_eigen.operatorInverseSqrt();
  Eigen::MatrixXd s = root * lambda * inverse_root;
  s = 0.5 * (s - s.transpose()).eval();   // skew in that frame, up to round-off
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> m_eigen(-(s * s));
  return inverse_root * s * m_eigen.operatorInverseSqrt() * root;
}

// f_k(v), the potential of harmonic form k at vertex v.
inline double potential(const Holomorphic_basis& basis, Eigen::Index k, int v)
{
  return v == basis.pinned ? 0. : basis.potentials(pinned_row(v, basis.pinned), k);
}

// omega_k(e) = zeta_k(e) - (f_k(b) - f_k(a)) for edge e = a -> b.
inline double harmonic_value(const Holomorphic_basis& basis, const Topology_data& topology, Eigen::Index k,
                             std::size_t e)
{
  const std::array<int, 2>& ab = topology.mesh.edge_vertices[e];
  return topology.cocycles[std::size_t(k)][e] - (potential(basis, k, ab[1]) - potential(basis, k, ab[0]));
}

// Forms evaluated together by gram_and_wedge(): a pass over the terms reads
// the potentials of a block of up to `form_block` forms as one contiguous
// row per vertex instead of one value from each of as many columns, and
// looks up a term's edge and vertices once per block instead of once per
// form.
constexpr std::size_t form_block = 8;

// The potentials of forms first .. first + width - 1 (width <= form_block)
// at `vertices`, as rows: those at vertices[i] in rows[i * width ..] (0 at
// the pinned vertex).
inline void potential_rows(const Holomorphic_basis& basis, Eigen::Index first, std::size_t width,
                           const std::vector<int>& vertices, double* rows)
{
  std::array<const double*, form_block> columns;
  for(std::size_t j = 0; j < width; ++j)
    columns[j] = basis.potentials.col(first + Eigen::Index(j)).data();
  for(std::size_t i = 0; i < vertices.size(); ++i)
  {
    const int v = vertices[i];
    const std::size_t row = std::size_t(pinned_row(v, basis.pinned));
    for(std::size_t j = 0; j < width; ++j)
      rows[i * width + j] = v == basis.pinned ? 0. : columns[j][row];
  }
}

// All the harmonic forms, E x 2g.
inline Eigen::MatrixXd harmonic_forms(const Holomorphic_basis& basis, const Topology_data& topology)
{
  Eigen::MatrixXd forms(Eigen::Index(topology.mesh.number_of_edges), basis.potentials.cols());
  for(Eigen::Index k = 0; k < forms.cols(); ++k)
    for(std::size_t e = 0; e < topology.mesh.number_of_edges; ++e)
      forms(Eigen::Index(e), k) = harmonic_value(basis, topology, k, e);
  return forms;
}

// sum_k w_k omega_k = sum_k w_k zeta_k - d0 (sum_k w_k f_k): one product of
// the potentials, the cocycles along their supports, one pass over the edges.
inline Eigen::VectorXcd combine_harmonic_forms(const Holomorphic_basis& basis, const Topology_data& topology,
                                               const Eigen::VectorXcd& weights)
{
  const Indexed_mesh& m = topology.mesh;
  const Eigen::VectorXd re = basis.potentials * weights.real(), im = basis.potentials * weights.imag();
  auto f = [&](int v) {
    if(v == basis.pinned)
      return std::complex<double>(0.);
    const int i = pinned_row(v, basis.pinned);
    return std::complex<double>(re[i], im[i]);
  };
  Eigen::VectorXcd values(Eigen::Index(m.number_of_edges));
  advise_huge_pages(values.data(), std::size_t(values.size()) * sizeof(std::complex<double>));
  for(std::size_t e = 0; e < m.number_of_edges; ++e)
    values[Eigen::Index(e)] = f(m.edge_vertices[e][0]) - f(m.edge_vertices[e][1]);
  for(Eigen::Index k = 0; k < weights.size(); ++k)
    for(int e : topology.cocycle_supports[std::size_t(k)])
      values[e] += weights[k] * double(topology.cocycles[std::size_t(k)][std::size_t(e)]);
  return values;
}

// The Gram and wedge matrices of the harmonic forms omega_l = zeta_l - d0 f_l,
// from the sparse cocycles zeta_k:
//   G'_kl = <zeta_k, omega_l>_*1   and   W_kl = ∫ zeta_k ∧ omega_l.
// G' is the Gram matrix <omega_k, omega_l> because the difference
// <d0 f_k, omega_l> = -f_k . (d0^T *1 omega_l) vanishes with the co-closedness
// of omega_l (f_k is 0 at the pinned vertex, the one vertex where
// d0^T *1 omega_l is not solved for): its asymmetry measures how far the
// forms are from co-closed. W is the wedge matrix because ∫ d0 f ∧ omega = 0
// for a closed omega on a closed surface (per face: wedge_coefficients()).
// The work is the cocycles' support times 2g, where
// H^T *1 H costs E (2g)^2.
inline void gram_and_wedge(const Topology_data& topology, Holomorphic_basis& basis)
{
  const Indexed_mesh& m = topology.mesh;
  const std::vector<std::vector<signed char> >& cocycles = topology.cocycles;
  const std::vector<std::vector<int> >& supports = topology.cocycle_supports;
  const Eigen::Index rank = basis.potentials.cols();
  basis.gram.setZero(rank, rank);
  basis.wedge.setZero(rank, rank);
  // Row k of G' (and of W) is sum_e c_e omega_l(e) over the few edges e of
  // zeta_k's support and of the faces beside it. Their coefficients are listed
  // as terms, sorted by edge (stably: an edge's terms add up in the order
  // listed) and merged, so that the work and the memory are those of the
  // support, not of the mesh (with an array per edge, zeroed, the periods
  // stage of the eight L5, 2.4M edges, took 190 instead of 93-125 ms: the
  // allocator maps fresh pages for each array above 32 MB). omega_l(e) is
  // evaluated as an O(1) value: merging the terms of the potentials on the
  // vertices instead would subtract potentials that grow with the size of
  // the mesh and lose digits.
  struct Term
  {
    int edge;
    double gram, wedge;
    std::size_t first_entry, last_entry; // the nonzero cocycle values on `edge`, in `entries`
    std::size_t row_a, row_b;            // the rows of the edge's vertices in `rows`
  };
  // The nonzero cocycle values zeta_l(e), sorted by edge, then by form.
  struct Entry { int edge, form; double value; };
  std::vector<Entry> entries;
  for(Eigen::Index l = 0; l < rank; ++l)
    for(int e : supports[std::size_t(l)])
      if(cocycles[std::size_t(l)][std::size_t(e)] != 0)
        entries.push_back(Entry{e, int(l), double(cocycles[std::size_t(l)][std::size_t(e)])});
  std::sort(entries.begin(), entries.end(),
            [](const Entry& x, const Entry& y) { return x.edge != y.edge ? x.edge < y.edge : x.form < y.form; });

  std::vector<Term> terms;
  std::vector<std::size_t> row_begin(1, 0); // the terms of row k are terms[row_begin[k] .. row_begin[k + 1])
  std::vector<Term> row;
  for(Eigen::Index k = 0; k < rank; ++k)
  {
    const std::vector<signed char>& zeta = cocycles[std::size_t(k)];
    row.clear();
    for(int e : supports[std::size_t(k)])
      if(zeta[std::size_t(e)] != 0)
        row.push_back(Term{e, basis.star[std::size_t(e)] * zeta[std::size_t(e)], 0., 0, 0, 0, 0});
    for(int f : faces_of_edges(m, supports[std::size_t(k)]))
    {
      const std::size_t h = 3 * std::size_t(f);
      std::array<int, 3> a;
      for(std::size_t i = 0; i < 3; ++i)
        a[i] = m.halfedge_sign[h + i] * zeta[std::size_t(m.halfedge_edge[h + i])];
      const std::array<int, 3> c = wedge_coefficients(a);
      for(std::size_t i = 0; i < 3; ++i)
        if(c[i] != 0)
          row.push_back(Term{m.halfedge_edge[h + i], 0., m.halfedge_sign[h + i] * c[i] / 6., 0, 0, 0, 0});
    }
    std::stable_sort(row.begin(), row.end(), [](const Term& x, const Term& y) { return x.edge < y.edge; });
    std::size_t entry = 0;
    for(const Term& t : row)
    {
      if(terms.size() > row_begin.back() && terms.back().edge == t.edge)
      {
        terms.back().gram += t.gram;
        terms.back().wedge += t.wedge;
        continue;
      }
      while(entry < entries.size() && entries[entry].edge < t.edge)
        ++entry;
      terms.push_back(t);
      terms.back().first_entry = entry;
      while(entry < entries.size() && entries[entry].edge == t.edge)
        ++entry;
      terms.back().last_entry = entry;
    }
    row_begin.push_back(terms.size());
  }

  // The potentials are copied as rows for the vertices of the terms only
  // (few on a large mesh of low genus).
  std::vector<int> vertices, row_of(m.number_of_vertices, -1);
  auto row_of_vertex = [&](int v) {
    if(row_of[std::size_t(v)] < 0)
    {
      row_of[std::size_t(v)] = int(vertices.size());
      vertices.push_back(v);
    }
    return std::size_t(row_of[std::size_t(v)]);
  };
  for(Term& t : terms)
  {
    t.row_a = row_of_vertex(m.edge_vertices[std::size_t(t.edge)][0]);
    t.row_b = row_of_vertex(m.edge_vertices[std::size_t(t.edge)][1]);
  }

  // omega_l(e) = zeta_l(e) - (f_l(b) - f_l(a)) for the forms l of a block,
  // summed over the terms in their order: the same values and sums as form
  // by form.
  const Eigen::Index block_width = Eigen::Index(form_block);
  std::vector<double> rows = large_vector<double>(vertices.size() * std::size_t(std::min(block_width, rank)));
  for(Eigen::Index first = 0; first < rank; first += block_width)
  {
    const Eigen::Index width = std::min(block_width, rank - first);
    const std::size_t w = std::size_t(width);
    potential_rows(basis, first, w, vertices, rows.data());
    for(Eigen::Index k = 0; k < rank; ++k)
    {
      std::array<double, form_block> g{}, wedge{}, omega;
      for(std::size_t i = row_begin[std::size_t(k)]; i < row_begin[std::size_t(k) + 1]; ++i)
      {
        const Term& t = terms[i];
        const double* fa = rows.data() + w * t.row_a;
        const double* fb = rows.data() + w * t.row_b;
        for(std::size_t j = 0; j < w; ++j)
          omega[j] = 0. - (fb[j] - fa[j]);
        for(std::size_t n = t.first_entry; n < t.last_entry; ++n)
        {
          const std::size_t j = std::size_t(entries[n].form - first);
          if(j < w)
            omega[j] = entries[n].value - (fb[j] - fa[j]);
        }
        for(std::size_t j = 0; j < w; ++j)
        {
          g[j] += t.gram * omega[j];
          wedge[j] += t.wedge * omega[j];
        }
      }
      for(std::size_t j = 0; j < w; ++j)
      {
        basis.gram(k, first + Eigen::Index(j)) = g[j];
        basis.wedge(k, first + Eigen::Index(j)) = wedge[j];
      }
    }
  }
}

// The right-hand sides d0^T *1 zeta_k of the harmonic projections of the
// cocycles zeta_k, k = first .. first + count - 1, one column each, without
// the row of the pinned vertex.
inline void cocycle_right_hand_sides(const Topology_data& topology, const std::vector<double>& star, int pinned,
                                     std::size_t first, std::size_t count, Eigen::MatrixXd& rhs)
{
  const Indexed_mesh& m = topology.mesh;
  auto reduced = [pinned](int v) { return pinned_row(v, pinned); };
  rhs.resize(Eigen::Index(m.number_of_vertices) - 1, Eigen::Index(count));
  advise_huge_pages(rhs.data(), std::size_t(rhs.size()) * sizeof(double));
  rhs.setZero();
  for(std::size_t k = 0; k < count; ++k)
  {
    const std::vector<signed char>& zeta = topology.cocycles[first + k];
    double* column = rhs.col(Eigen::Index(k)).data();
    for(int e : topology.cocycle_supports[first + k])
    {
      if(zeta[std::size_t(e)] == 0)
        continue;
      const double flux = star[e] * zeta[e];
      const int a = m.edge_vertices[e][0], b = m.edge_vertices[e][1];
      if(b != pinned) column[reduced(b)] += flux;
      if(a != pinned) column[reduced(a)] -= flux;
    }
  }
}

// The larger of two values. Unlike nested std::max, which returns references,
// GCC at -O2 keeps it in registers without branches.
inline double larger(double x, double y) { return x > y ? x : y; }

// Largest |d omega| over faces, relative to the largest |omega| on an edge of
// the face; `form` holds one value per edge.
inline double closedness_residual(const Indexed_mesh& m, const double* form)
{
  double worst = 0.;
  for(std::size_t h = 0; h < 3 * m.number_of_faces; h += 3)
  {
    const double a = m.halfedge_sign[h] * form[m.halfedge_edge[h]];
    const double b = m.halfedge_sign[h + 1] * form[m.halfedge_edge[h + 1]];
    const double c = m.halfedge_sign[h + 2] * form[m.halfedge_edge[h + 2]];
    const double scale = larger(larger(std::abs(a), std::abs(b)), larger(std::abs(c), 1e-300));
    if(std::abs(a + b + c) > worst * scale) // divides only when the worst grows
      worst = std::abs(a + b + c) / scale;
  }
  return worst;
}

// The two sums of coclosedness_residual() at one vertex, side by side: each
// edge then updates one cache line per endpoint instead of two.
struct Vertex_flux
{
  double divergence; // d0^T *1 omega
  double total;      // the sum of the absolute values of its terms
};

// Largest |d0^T *1 omega| over vertices, relative to the sum of the absolute
// values of its terms, or to the mean of these sums over the vertices where
// it is smaller (so 1e-16 means round-off). The floor keeps a vertex where
// the form is small from turning round-off into a large ratio: at a zero of
// the form, or at the pinned vertex, whose divergence is minus the sum of
// the others'.
// omega = zeta - d0 f is given by the integer cochain `zeta` (per edge) and
// the potential `f` (per vertex, every vertex); its values are written into
// `form` (per edge), for closedness_residual(). `fluxes` is a per-vertex
// buffer, reused from one form to the next. The potential is read at every
// vertex, with no branch for the pinned one.
inline double coclosedness_residual(const Indexed_mesh& m, const std::vector<double>& star, const signed char* zeta,
                                    const double* f, double* form, std::vector<Vertex_flux>& fluxes)
{
  fluxes.assign(m.number_of_vertices, Vertex_flux{0., 0.});
  for(std::size_t e = 0; e < m.number_of_edges; ++e)
  {
    const int a = m.edge_vertices[e][0], b = m.edge_vertices[e][1];
    const double value = double(zeta[e]) - (f[b] - f[a]);
    form[e] = value;
    const double flux = star[e] * value;
    fluxes[std::size_t(b)].divergence += flux;
    fluxes[std::size_t(a)].divergence -= flux;
    fluxes[std::size_t(a)].total += std::abs(flux);
    fluxes[std::size_t(b)].total += std::abs(flux);
  }
  double mean = 0.;
  for(const Vertex_flux& v : fluxes)
    mean += v.total;
  mean /= double(m.number_of_vertices);
  double worst = 0.;
  if(mean > 0.)
    for(const Vertex_flux& v : fluxes)
      worst = larger(worst, std::abs(v.divergence) / larger(v.total, mean));
  return worst;
}

// Edge values (edges x forms) from which the residuals use a second thread
// (about 5 ns per edge and form, measured on the soccer ball: 26 ms for 62
// forms of 86,400 edges; a thread costs about 50 us). In the pipeline the
// second core is often shared with OpenBLAS's worker, which spins on
// sched_yield for about 0.1 s after CHOLMOD's last threaded BLAS call (see
// the manual, Performance).
constexpr std::size_t edge_forms_per_residual_thread = 100000;

// The closedness and co-closedness residuals of the harmonic forms
// first..last - 1, merged into `r` (the largest of each). Each form is
// evaluated into one reused buffer (no E x 2g array) by the pass over the
// edges of the co-closedness, then read by the closedness.
inline void add_form_residuals(const Topology_data& topology, const Holomorphic_basis& basis, Eigen::Index first,
                               Eigen::Index last, Form_residuals& r)
{
  const Indexed_mesh& m = topology.mesh;
  std::vector<double> form = large_vector<double>(m.number_of_edges);
  std::vector<double> f = large_vector<double>(m.number_of_vertices);
  std::vector<Vertex_flux> fluxes = large_vector<Vertex_flux>(m.number_of_vertices);
  const std::size_t pinned = std::size_t(basis.pinned);
  for(Eigen::Index k = first; k < last; ++k)
  {
    // f_k at every vertex, 0 at the pinned one.
    const double* column = basis.potentials.col(k).data();
    std::copy(column, column + pinned, f.begin());
    f[pinned] = 0.;
    std::copy(column + pinned, column + basis.potentials.rows(), f.begin() + std::ptrdiff_t(pinned) + 1);
    r.coclosedness = larger(r.coclosedness, coclosedness_residual(m, basis.star, topology.cocycles[std::size_t(k)].data(),
                                                                  f.data(), form.data(), fluxes));
    r.closedness = larger(r.closedness, closedness_residual(m, form.data()));
  }
}

// Right-hand sides per blocked solve: the factor is read once per chunk (by
// each of the two threads of Cholmod_supernodal_llt's solve of 16 columns or
// more), and the n x chunk buffers (ours and the solver's) are reused from one
// chunk to the next instead of being fresh pages, which on the machines we
// measured cost more than the solve itself. 32 rather than 16: the soccer
// ball's 62 solves took 64 instead of 89 ms on two threads (median of
// alternating runs), as halves of 16 columns read the factor half as often.
constexpr std::size_t solve_chunk = 32;

// Solves for the harmonic basis with one factorization of the Laplacian and
// blocked solves of its 2g right-hand sides, then the conjugates, the
// period matrix and the residuals.
// The Hodge star is `basis.star` if it is given (one value per edge, e.g.
// the intrinsic Delaunay triangulation's), else the cotangent star of the mesh.
// `pinned` is the vertex whose potential is fixed to 0 (removing the
// constant kernel exactly; no regularisation).
// `homology()` completes `topology` (generators, cocycles, intersection form)
// and returns false if it failed (the caller reports why); with `concurrent`
// it runs on a second thread (if the system grants one; else after the
// factorization, and the timings say so) while the Laplacian, which needs only
// `topology.mesh`, is assembled and factored, and is waited for before the
// right-hand sides, which need its cocycles. With a solver that analyses the
// Laplacian's pattern alone (CHOLMOD), the second thread also takes the
// assembly, before the homology, and this one builds the pattern (no Hodge
// star needed) and starts the symbolic analysis at once: botijo at 1.3M faces,
// assembly 145 ms, pattern 16-35 ms, the analysis itself about 1 s.
// Waiting for the homology before the numeric factorization instead (so
// that it never shares a core with CHOLMOD's BLAS) was slower: at 1M faces
// the homology outlasts assembly and symbolic analysis by about 200 ms,
// while the BLAS leaves the second core
// idle through most of the numeric factorization (torus 1M: 2619 vs 2573 ms
// best, 3029 vs 2858 ms mean of 9 alternating runs; 300k and 100k faces
// 2-3% faster too).
template <class SolverTraits, class Homology>
Error_code compute_holomorphic_basis(const Topology_data& topology, SolverTraits& solver, int pinned,
                                     bool exact_structure, Homology homology, bool concurrent,
                                     Holomorphic_basis& basis, std::string& message)
{
  typedef typename SolverTraits::Matrix Matrix;
  typedef typename SolverTraits::NT NT;

  const Indexed_mesh& m = topology.mesh;
  const int n = int(m.number_of_vertices) - 1;

  // Declared before the second thread's future, whose destructor waits for
  // the thread: they outlive every use the thread makes of them.
  Matrix laplacian = empty_laplacian<Matrix>(n);
  auto assemble = [&]() {
    const auto assembly_clock = std::chrono::steady_clock::now();
    if(basis.star.size() != m.number_of_edges)
      basis.star = hodge_star_1(m);
    fill_pinned_laplacian(m, basis.star, pinned, laplacian);
    basis.timings.assembly_ms = elapsed_ms(assembly_clock);
  };
  // The assembly beside the pattern's analysis, as described above.
  constexpr bool pattern_first = Has_lower_pattern_analysis<SolverTraits>::value && Wraps_eigen_matrix<Matrix>::value;
  std::promise<void> assembled;
  std::future<void> assembly_done = assembled.get_future();
  std::future<bool> homology_done;
  if(concurrent)
  {
    std::future<bool> beside;
    if constexpr(pattern_first)
      beside = start_beside([&]() {
        try
        {
          assemble();
        }
        catch(...)
        {
          assembled.set_exception(std::current_exception());
          throw;
        }
        assembled.set_value();
        return homology();
      });
    else
      beside = start_beside(homology);
    // A task the system gave no thread is dropped unrun: all then runs here,
    // the homology after the factorization.
    concurrent = !is_deferred(beside);
    if(concurrent)
      homology_done = std::move(beside);
  }
  basis.timings.concurrent_topology = concurrent;
  basis.timings.concurrent_assembly = concurrent && pattern_first;
  if(!basis.timings.concurrent_assembly)
    assemble();

  auto clock = std::chrono::steady_clock::now();
  NT denominator = 1;
  bool factored = false;
  if constexpr(Has_pattern_analysis<SolverTraits>::value)
  {
    // Only `analyze_lower_pattern()` says through info() whether the analysis
    // succeeded; Eigen's solvers report a failure from factorize(), and
    // SparseLU's info() is not even set before it.
    bool analysed = true;
    if constexpr(pattern_first)
    {
      if(basis.timings.concurrent_assembly)
      {
        const Lower_pattern pattern = pinned_laplacian_lower_pattern(m, pinned);
        solver.solver().analyze_lower_pattern(n, pattern.column_starts.data(), pattern.rows.data());
        analysed = solver.solver().info() == Eigen::Success;
      }
    }
    if(!basis.timings.concurrent_assembly)
      solver.solver().analyzePattern(laplacian.eigen_object());
    basis.timings.symbolic_factorization_ms = elapsed_ms(clock);
    if(basis.timings.concurrent_assembly)
      assembly_done.get();
    if(analysed)
    {
      solver.solver().factorize(laplacian.eigen_object());
      factored = solver.solver().info() == Eigen::Success;
    }
  }
  else
    factored = solver.factor(laplacian, denominator);
  basis.timings.factorization_ms = elapsed_ms(clock);
  clock = std::chrono::steady_clock::now();
  const bool homology_ok = homology_done.valid() ? homology_done.get() : homology();
  if(concurrent)
    basis.timings.homology_wait_ms = elapsed_ms(clock);
  if(!homology_ok)
    return Error_code::ERROR_TOPOLOGY_CHECK_FAILED;
  clock = std::chrono::steady_clock::now();
  if(!factored)
  {
    message = "the factorization of the cotangent Laplacian failed";
    return Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
  }
  const int rank = int(topology.cocycles.size());
  const int g = rank / 2;

  // omega_k = zeta_k - d0 f_k, with f_k = 0 at the pinned vertex.
  basis.pinned = pinned;
  // The solutions are written in place into storage advised beforehand.
  basis.potentials.resize(Eigen::Index(m.number_of_vertices) - 1, rank);
  advise_huge_pages(basis.potentials.data(), std::size_t(basis.potentials.size()) * sizeof(double));
  Eigen::MatrixXd rhs;
  for(std::size_t k0 = 0; k0 < std::size_t(rank); k0 += solve_chunk)
  {
    const std::size_t count = std::min(solve_chunk, std::size_t(rank) - k0);
    cocycle_right_hand_sides(topology, basis.star, pinned, k0, count, rhs);
    if(!solve_columns(solver, denominator, rhs, basis.potentials.middleCols(Eigen::Index(k0), Eigen::Index(count))))
    {
      message = "a back-solve with the cotangent Laplacian failed";
      return Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
    }
  }

  basis.timings.solves_ms = elapsed_ms(clock);
  // A solver may succeed on a Laplacian whose weights overflowed or lost
  // their digits (faces far too small or too thin for double precision):
  // nothing non-finite is reported as a result.
  if(!basis.potentials.allFinite())
  {
    message = "the back-solves with the cotangent Laplacian gave a non-finite potential (faces too small or too "
              "thin for double precision)";
    return Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
  }
  clock = std::chrono::steady_clock::now();

  basis.residuals = Form_residuals();
  gram_and_wedge(topology, basis);
  auto dense_clock = std::chrono::steady_clock::now();
  const double gram_norm = basis.gram.norm();
  basis.residuals.gram_symmetry = gram_norm > 0. ? (basis.gram - basis.gram.transpose()).norm() / gram_norm : 0.;
  basis.gram = (0.5 * (basis.gram + basis.gram.transpose())).eval();
  const Eigen::MatrixXd K = topology.intersection_form.cast<double>();
  basis.conjugate = K.partialPivLu().solve(basis.gram);
  if(exact_structure)
    basis.conjugate = exact_complex_structure(basis.conjugate, basis.gram);

  // Symplectic basis: omega'_m = sum_k P_km omega_k has periods delta on (a, b).
  const Eigen::MatrixXd P = topology.symplectic.P.cast<double>();
  const Eigen::MatrixXd P_inv = topology.symplectic.P_inverse.cast<double>();
  basis.symplectic_conjugate = P_inv * basis.conjugate * P;
  const std::complex<double> I(0., 1.);
  const Eigen::MatrixXd& L = basis.symplectic_conjugate;
  // a- and b-periods of phi'_m = omega'_m + i *omega'_m, m = 1..g.
  const Eigen::MatrixXcd A = Eigen::MatrixXcd::Identity(g, g) + I * L.topLeftCorner(g, g).cast<std::complex<double> >();
  const Eigen::MatrixXcd B = I * L.bottomLeftCorner(g, g).cast<std::complex<double> >();
  const Eigen::MatrixXcd A_inv = A.inverse();
  basis.period_matrix = B * A_inv;

  // Phi = (H P_a + i H P L_a) A^-1 = H C with the small 2g x g matrix C (the
  // normalization): the E x g forms are never stored, a combination of them
  // costs one product H (C c).
  basis.normalization = (P.leftCols(g).cast<std::complex<double> >() +
                         I * (P * L.leftCols(g)).cast<std::complex<double> >()) * A_inv;

  basis.timings.dense_ms = elapsed_ms(dense_clock);
  if(!basis.period_matrix.allFinite() || !basis.normalization.allFinite())
  {
    message = "the period matrix is not finite: the Gram matrix of the harmonic forms is singular in double "
              "precision (faces too small or too thin)";
    return Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
  }

  // Residuals, the forms split between two threads on large enough problems
  // (each form is independent, and the largest of the values is the same
  // whatever the split).
  Form_residuals& r = basis.residuals;
  const Eigen::Index split =
    rank >= 2 && m.number_of_edges * std::size_t(rank) >= edge_forms_per_residual_thread ? rank / 2 : rank;
  Form_residuals second_half;
  std::future<void> other;
  if(split < rank)
    other = start_beside([&]() { add_form_residuals(topology, basis, split, rank, second_half); });
  add_form_residuals(topology, basis, 0, split, r);
  if(other.valid())
  {
    other.get();
    r.closedness = larger(r.closedness, second_half.closedness);
    r.coclosedness = larger(r.coclosedness, second_half.coclosedness);
  }
  dense_clock = std::chrono::steady_clock::now();
  r.intersection_form = (basis.wedge - K).cwiseAbs().maxCoeff();
  // Relative to |I|_F = sqrt(2g), so that the figure does not grow with the genus.
  r.conjugate = (basis.conjugate * basis.conjugate + Eigen::MatrixXd::Identity(rank, rank)).norm() /
                std::sqrt(double(rank));
  const Eigen::MatrixXcd& omega = basis.period_matrix;
  r.period_symmetry = (omega - omega.transpose()).norm() / omega.norm();
  const Eigen::MatrixXd im = omega.imag();
  r.im_period_min_eigenvalue =
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (im + im.transpose())).eigenvalues().minCoeff();
  basis.timings.dense_ms += elapsed_ms(dense_clock);
  basis.timings.periods_ms = elapsed_ms(clock);
  return Error_code::OK;
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_HOLOMORPHIC_BASIS_H
