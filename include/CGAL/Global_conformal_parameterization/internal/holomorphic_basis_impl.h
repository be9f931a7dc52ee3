// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The definitions of the functions declared in holomorphic_basis.h (see
// internal/library_mode.h for the two ways they are compiled).

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_IMPL_HOLOMORPHIC_BASIS_IMPL_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_IMPL_HOLOMORPHIC_BASIS_IMPL_H

#include <CGAL/Global_conformal_parameterization/internal/holomorphic_basis.h>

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

CGAL_GCP_INLINE_FUNCTION
Eigen::MatrixXd harmonic_forms(const Holomorphic_basis& basis, const Topology_data& topology)
{
  Eigen::MatrixXd forms(Eigen::Index(topology.mesh.number_of_edges), basis.potentials.cols());
  for(Eigen::Index k = 0; k < forms.cols(); ++k)
    for(std::size_t e = 0; e < topology.mesh.number_of_edges; ++e)
      forms(Eigen::Index(e), k) = harmonic_value(basis, topology, k, e);
  return forms;
}

CGAL_GCP_INLINE_FUNCTION
Eigen::VectorXcd combine_harmonic_forms(const Holomorphic_basis& basis, const Topology_data& topology,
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

CGAL_GCP_INLINE_FUNCTION
void cocycle_right_hand_sides(const Topology_data& topology, const std::vector<double>& star, int pinned,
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

CGAL_GCP_INLINE_FUNCTION
void potential_rows(const Holomorphic_basis& basis, Eigen::Index first, std::size_t width,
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

CGAL_GCP_INLINE_FUNCTION
void gram_and_wedge(const Topology_data& topology, Holomorphic_basis& basis)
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
  // support, not of the mesh (arrays per edge, zeroed, would be fresh pages
  // on every call: the C library maps each array above 32 MB anew). omega_l(e) is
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

CGAL_GCP_INLINE_FUNCTION
Eigen::MatrixXd exact_complex_structure(const Eigen::MatrixXd& lambda, const Eigen::MatrixXd& gram)
{
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> g_eigen(gram);
  const Eigen::MatrixXd root = g_eigen.operatorSqrt(), inverse_root = g_eigen.operatorInverseSqrt();
  Eigen::MatrixXd s = root * lambda * inverse_root;
  s = 0.5 * (s - s.transpose()).eval();   // skew in that frame, up to round-off
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> m_eigen(-(s * s));
  return inverse_root * s * m_eigen.operatorInverseSqrt() * root;
}

CGAL_GCP_INLINE_FUNCTION
double symmetrize_gram(Eigen::MatrixXd& gram)
{
  const double gram_norm = gram.norm();
  const double asymmetry = gram_norm > 0. ? (gram - gram.transpose()).norm() / gram_norm : 0.;
  gram = (0.5 * (gram + gram.transpose())).eval();
  return asymmetry;
}

CGAL_GCP_INLINE_FUNCTION
void conjugates_and_periods(const Topology_data& topology, bool exact_structure, Holomorphic_basis& basis)
{
  basis.residuals.gram_symmetry = symmetrize_gram(basis.gram);
  const Eigen::MatrixXd K = topology.intersection_form.cast<double>();
  basis.conjugate = K.partialPivLu().solve(basis.gram);
  if(exact_structure)
    basis.conjugate = exact_complex_structure(basis.conjugate, basis.gram);

  const int g = int(topology.cocycles.size()) / 2;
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
}

CGAL_GCP_INLINE_FUNCTION
double closedness_residual(const Indexed_mesh& m, const double* form)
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

CGAL_GCP_INLINE_FUNCTION
double coclosedness_residual(const Indexed_mesh& m, const std::vector<double>& star, const signed char* zeta,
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

CGAL_GCP_INLINE_FUNCTION
void add_form_residuals(const Topology_data& topology, const Holomorphic_basis& basis, Eigen::Index first,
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

CGAL_GCP_INLINE_FUNCTION
void add_all_form_residuals(const Topology_data& topology, const Holomorphic_basis& basis, Form_residuals& r)
{
  const Eigen::Index rank = basis.potentials.cols();
  const Eigen::Index split =
    rank >= 2 && topology.mesh.number_of_edges * std::size_t(rank) >= edge_forms_per_residual_thread ? rank / 2
                                                                                                     : rank;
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
}

CGAL_GCP_INLINE_FUNCTION
void add_dense_residuals(const Topology_data& topology, const Holomorphic_basis& basis, Form_residuals& r)
{
  const Eigen::Index rank = basis.conjugate.rows();
  const Eigen::MatrixXd K = topology.intersection_form.cast<double>();
  r.intersection_form = (basis.wedge - K).cwiseAbs().maxCoeff();
  // Relative to |I|_F = sqrt(2g), so that the figure does not grow with the genus.
  r.conjugate = (basis.conjugate * basis.conjugate + Eigen::MatrixXd::Identity(rank, rank)).norm() /
                std::sqrt(double(rank));
  const Eigen::MatrixXcd& omega = basis.period_matrix;
  r.period_symmetry = (omega - omega.transpose()).norm() / omega.norm();
  const Eigen::MatrixXd im = omega.imag();
  r.im_period_min_eigenvalue =
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (im + im.transpose())).eigenvalues().minCoeff();
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_IMPL_HOLOMORPHIC_BASIS_IMPL_H
