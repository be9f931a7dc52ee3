// Holomorphic one-forms of closed surfaces: known moduli, convergence,
// invariants, solver and data-structure agreement, and the UV map.

#include <CGAL/Global_conformal_parameterization/Holomorphic_one_forms.h>
#include <CGAL/Global_conformal_parameterization/global_conformal_map.h>
#include <CGAL/Global_conformal_parameterization/punch_holes.h>
#include <CGAL/Global_conformal_parameterization/make_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_matrix.h>
#include <CGAL/Eigen_vector.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <Eigen/SparseLU>
#include <boost/property_map/property_map.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdlib>
#include <future>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <thread>

#if defined(__linux__) && defined(__x86_64__)
#include <linux/filter.h>
#include <linux/seccomp.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#include <cstddef>
#endif

namespace GCP = CGAL::Global_conformal_parameterization;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_2 Point_2;
typedef Kernel::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Surface_mesh;
typedef CGAL::Polyhedron_3<Kernel> Polyhedron;
typedef std::complex<double> Complex;
using Catch::Matchers::WithinAbs;

namespace {

Surface_mesh read_data(const std::string& name)
{
  Surface_mesh sm;
  REQUIRE(CGAL::IO::read_polygon_mesh(std::string(GCP_DATA_DIR) + "/" + name, sm));
  return sm;
}

// Reduced modulus of a genus-1 mesh.
Complex reduced_tau(const Surface_mesh& sm)
{
  GCP::Holomorphic_one_forms<Surface_mesh> forms(sm);
  REQUIRE(forms.is_valid());
  REQUIRE(forms.genus() == 1);
  return forms.reduced_modulus();
}

// The exact modulus of a torus of revolution, reduced.
Complex torus_modulus(double R, double r)
{
  return GCP::internal::reduce_modulus(Complex(0., std::sqrt(R * R - r * r) / r));
}

double torus_error(double R, double r, std::size_t n_major, const GCP::Grid_triangulation& grid = {})
{
  Surface_mesh sm;
  REQUIRE(GCP::make_torus_of_revolution(R, r, n_major, n_major / 2, sm, grid));
  const Complex exact = torus_modulus(R, r);
  return std::abs(reduced_tau(sm) - exact) / std::abs(exact);
}

} // namespace

// A mask for CGAL's PTQ that puts the new vertices at the midpoints of the
// edges and keeps the old ones: the refined mesh is the same polyhedral
// surface, with the same conformal structure.
struct Midpoint_mask
{
  typedef boost::graph_traits<Surface_mesh>::halfedge_descriptor halfedge_descriptor;
  typedef boost::graph_traits<Surface_mesh>::vertex_descriptor vertex_descriptor;
  const Surface_mesh* mesh;
  void edge_node(halfedge_descriptor h, Point_3& p)
  {
    p = CGAL::midpoint(mesh->point(source(h, *mesh)), mesh->point(target(h, *mesh)));
  }
  void vertex_node(vertex_descriptor v, Point_3& p) { p = mesh->point(v); }
  void border_node(halfedge_descriptor h, Point_3& edge_point, Point_3& vertex_point)
  {
    edge_node(h, edge_point);
    vertex_point = mesh->point(target(h, *mesh));
  }
};

GCP::Holomorphic_options intrinsic_delaunay_options()
{
  GCP::Holomorphic_options options;
  options.laplacian = GCP::Laplacian_discretization::INTRINSIC_DELAUNAY;
  return options;
}

TEST_CASE("Torus of revolution: modulus, convergence order, reduction", "[forms]")
{
  // R = 2, r = 1: tau = i sqrt(3).
  const double e32 = torus_error(2., 1., 32), e64 = torus_error(2., 1., 64), e128 = torus_error(2., 1., 128);
  INFO("errors " << e32 << " " << e64 << " " << e128);
  CHECK(e128 <= 1e-3);
  CHECK(std::log2(e32 / e64) >= 1.8);
  CHECK(std::log2(e64 / e128) >= 1.8);

  // Irregular triangulations of the same torus.
  GCP::Grid_triangulation irregular;
  irregular.jitter = 0.25;
  irregular.random_diagonals = true;
  const double j64 = torus_error(2., 1., 64, irregular), j128 = torus_error(2., 1., 128, irregular);
  INFO("jittered errors " << j64 << " " << j128);
  CHECK(j128 <= 2e-3);
  CHECK(j128 < j64);

  // R / r = 3 (|tau| = 2.83) and R / r = 1.4 (|tau| < 1 before reduction:
  // the reduction must pick -1/tau) and 1.45 (|tau| just above 1).
  for(double R : {3., 1.4, 1.45})
  {
    const double a = torus_error(R, 1., 64), b = torus_error(R, 1., 128);
    INFO("R/r = " << R << " errors " << a << " " << b);
    CHECK(b <= 1e-3);
    CHECK(b < a);
  }
}


TEST_CASE("Intrinsic Delaunay Laplacian: no negative weight, closer to the mesh's own modulus", "[forms]")
{
  // A stretched, jittered torus (2048 faces, cells of aspect about 1:4 to 4:1
  // with random diagonals), many of whose cotangent weights are negative.
  GCP::Grid_triangulation poor;
  poor.jitter = 0.3;
  poor.random_diagonals = true;
  Surface_mesh sm;
  REQUIRE(GCP::make_torus_of_revolution(2., 1., 16, 64, sm, poor));
  GCP::Holomorphic_one_forms<Surface_mesh> cotangent(sm), delaunay(sm, intrinsic_delaunay_options());
  REQUIRE(cotangent.is_valid());
  REQUIRE(delaunay.is_valid());
  CHECK(cotangent.laplacian() == GCP::Laplacian_discretization::COTANGENT);
  CHECK(delaunay.laplacian() == GCP::Laplacian_discretization::INTRINSIC_DELAUNAY);

  // The flipped triangulation has no negative weight; the transported
  // cocycles stay closed and keep their intersection form exactly.
  const GCP::internal::Intrinsic_delaunay_triangulation flipped(cotangent.topology().data().mesh);
  const std::vector<double> star = flipped.cotangent_star();
  const std::vector<double> input_star = GCP::internal::hodge_star_1(cotangent.topology().data().mesh);
  CHECK(flipped.number_of_flips() == delaunay.intrinsic_delaunay_flips());
  CHECK(flipped.number_of_flips() > 100);
  CHECK(flipped.skipped_edges() == 0);
  CHECK(*std::min_element(star.begin(), star.end()) >= -1e-12);
  CHECK(std::count_if(input_star.begin(), input_star.end(), [](double w) { return w < -1e-3; }) > 100);
  const GCP::Form_residuals& r = delaunay.residuals();
  CHECK(r.closedness <= 1e-12);
  CHECK(r.coclosedness <= 1e-9);
  CHECK(r.intersection_form <= 1e-9);

  // The reference: the same polyhedral surface refined twice by midpoints
  // (32768 faces). Measured: the cotangent modulus is 1.2e-2 off, the
  // intrinsic Delaunay one 6.0e-3 (gcp_benchmark --laplacian-accuracy).
  Surface_mesh fine = sm;
  CGAL::Subdivision_method_3::PTQ(fine, Midpoint_mask{&fine}, CGAL::parameters::number_of_iterations(2));
  GCP::Holomorphic_one_forms<Surface_mesh> reference(fine, intrinsic_delaunay_options());
  REQUIRE(reference.is_valid());
  const Complex exact = reference.reduced_modulus();
  const double e_cotangent = std::abs(cotangent.reduced_modulus() - exact) / std::abs(exact);
  const double e_delaunay = std::abs(delaunay.reduced_modulus() - exact) / std::abs(exact);
  INFO("relative errors: cotangent " << e_cotangent << ", intrinsic Delaunay " << e_delaunay);
  CHECK(e_delaunay < 0.6 * e_cotangent);

  // Bordered meshes keep the cotangent Laplacian, and say so.
  const Surface_mesh half = read_data("half-torus.obj");
  GCP::Holomorphic_one_forms<Surface_mesh> bordered(half, intrinsic_delaunay_options());
  REQUIRE(bordered.is_valid());
  CHECK(bordered.laplacian() == GCP::Laplacian_discretization::COTANGENT);
  CHECK(bordered.intrinsic_delaunay_flips() == 0);
}
TEST_CASE("Conjugate defect |Lambda^2 + I| falls at second order", "[forms]")
{
  double previous = 0.;
  for(std::size_t n : {32, 64, 128})
  {
    Surface_mesh sm;
    REQUIRE(GCP::make_torus_of_revolution(2., 1., n, n / 2, sm));
    GCP::Holomorphic_one_forms<Surface_mesh> forms(sm);
    REQUIRE(forms.is_valid());
    const double defect = forms.residuals().conjugate;
    if(previous > 0.)
      CHECK(std::log2(previous / defect) >= 1.8);
    previous = defect;
  }
}

TEST_CASE("Exact complex structure squares to -I and gives a symmetric period matrix", "[forms]")
{
  const Surface_mesh sm = read_data("eight.off");
  GCP::Holomorphic_options options;
  options.exact_complex_structure = true;
  GCP::Holomorphic_one_forms<Surface_mesh> exact(sm, options), galerkin(sm);
  REQUIRE(exact.is_valid());
  CHECK(exact.residuals().conjugate < 1e-10);
  CHECK(exact.residuals().period_symmetry < 1e-10);
  CHECK(galerkin.residuals().conjugate > 1e-4); // the Galerkin defect is real, and reported
  CHECK((exact.period_matrix() - galerkin.period_matrix()).norm() < 0.05 * galerkin.period_matrix().norm());
}

// The harmonic forms as edge values, E x 2g, in the orientation of the
// indexed edges, read through the public interface.
Eigen::MatrixXd harmonic_edge_values(const GCP::Holomorphic_one_forms<Surface_mesh>& forms)
{
  const auto& d = forms.topology().descriptors();
  Eigen::MatrixXd H(Eigen::Index(d.edges.size()), 2 * forms.genus());
  for(Eigen::Index k = 0; k < H.cols(); ++k)
  {
    std::map<Surface_mesh::Edge_index, double> values;
    REQUIRE(forms.harmonic_form(std::size_t(k), boost::make_assoc_property_map(values)) == GCP::Error_code::OK);
    for(std::size_t e = 0; e < d.edges.size(); ++e)
      H(Eigen::Index(e), k) = d.edge_orientation[e] * values[d.edges[e]];
  }
  return H;
}

// The Gram matrix H^T *1 H of edge values H, summed over all the edges.
Eigen::MatrixXd dense_gram(const Eigen::MatrixXd& H, const std::vector<double>& star)
{
  return H.transpose() * Eigen::Map<const Eigen::VectorXd>(star.data(), Eigen::Index(star.size())).asDiagonal() * H;
}

TEST_CASE("Gram and wedge matrices of 10 forms: a block of eight and a part", "[forms]")
{
  // The Gram and wedge matrices are evaluated eight forms at a time.
  Surface_mesh sm;
  REQUIRE(GCP::make_pretzel(5, 16, 8, sm));
  GCP::Holomorphic_one_forms<Surface_mesh> forms(sm);
  REQUIRE(forms.is_valid());
  REQUIRE(forms.genus() == 5);
  const Eigen::MatrixXd& G = forms.harmonic_gram();
  const std::vector<double> star = GCP::internal::hodge_star_1(forms.topology().data().mesh);
  CHECK((G - dense_gram(harmonic_edge_values(forms), star)).norm() < 1e-10 * G.norm());
  CHECK(forms.residuals().gram_symmetry < 1e-12);
  const Eigen::MatrixXd K = forms.topology().intersection_form().cast<double>();
  CHECK((forms.wedge_matrix() - K).cwiseAbs().maxCoeff() < 1e-8);
  // One of the pretzel's forms nearly vanishes around the pinned vertex (the
  // terms of its divergence there sum to about 1e-7 of their median), whose
  // divergence is minus the sum of all the others': relative to that local
  // sum the co-closedness was 1e-3; relative to the mean sum it is round-off.
  CHECK(forms.residuals().coclosedness < 1e-10);
}

TEST_CASE("Real closed meshes of genus 1 to 12: invariants and residuals", "[forms]")
{
  for(const char* name : {"torus.obj", "kitten.off", "eight.off", "double-torus.obj", "boot.obj"})
  {
    SECTION(name)
    {
      const Surface_mesh sm = read_data(name);
      GCP::Holomorphic_one_forms<Surface_mesh> forms(sm);
      REQUIRE(forms.is_valid());
      const int g = forms.genus();
      const GCP::Form_residuals& r = forms.residuals();
      INFO("genus " << g << " symmetry " << r.period_symmetry << " conjugate " << r.conjugate);
      CHECK(r.closedness < 1e-10);
      CHECK(r.coclosedness < 1e-8);
      CHECK(r.intersection_form < 1e-8);
      CHECK(r.period_symmetry < 0.02);
      CHECK(r.im_period_min_eigenvalue > 0.);
      CHECK(r.conjugate < 0.3);
      // The wedge matrix of the harmonic forms is the exact intersection form.
      const Eigen::MatrixXd K = forms.topology().intersection_form().cast<double>();
      CHECK((forms.wedge_matrix() - K).cwiseAbs().maxCoeff() < 1e-8);
      // G, computed from the sparse cocycles as <zeta_k, omega_l>, is the Gram
      // matrix of the forms, sum_e *1(e) omega_k(e) omega_l(e), and positive definite.
      const Eigen::MatrixXd& G = forms.harmonic_gram();
      CHECK(r.gram_symmetry < 1e-12);
      const std::vector<double> star = GCP::internal::hodge_star_1(forms.topology().data().mesh);
      const Eigen::MatrixXd H = harmonic_edge_values(forms);
      CHECK((G - dense_gram(H, star)).norm() < 1e-10 * G.norm());
      CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(G).eigenvalues().minCoeff() > 0.);
      // The reported residuals are those recomputed here from the public forms:
      // the largest |d omega| per face relative to its largest edge value, and
      // |d0^T *1 omega| per vertex relative to the sum of its terms (or to the
      // mean of these sums where larger).
      const GCP::internal::Indexed_mesh& m = forms.topology().data().mesh;
      double closedness = 0., coclosedness = 0.;
      for(Eigen::Index k = 0; k < 2 * g; ++k)
      {
        std::vector<double> divergence(m.number_of_vertices, 0.), total(m.number_of_vertices, 0.);
        for(std::size_t e = 0; e < m.number_of_edges; ++e)
        {
          const double flux = star[e] * H(Eigen::Index(e), k);
          divergence[std::size_t(m.edge_vertices[e][1])] += flux;
          divergence[std::size_t(m.edge_vertices[e][0])] -= flux;
          total[std::size_t(m.edge_vertices[e][0])] += std::abs(flux);
          total[std::size_t(m.edge_vertices[e][1])] += std::abs(flux);
        }
        double mean = 0.;
        for(double t : total)
          mean += t;
        mean /= double(m.number_of_vertices);
        for(std::size_t v = 0; v < m.number_of_vertices; ++v)
          coclosedness = (std::max)(coclosedness, std::abs(divergence[v]) / (std::max)(total[v], mean));
        for(std::size_t h = 0; h < 3 * m.number_of_faces; h += 3)
        {
          double sum = 0., scale = 1e-300;
          for(std::size_t i = h; i < h + 3; ++i)
          {
            const double value = m.halfedge_sign[i] * H(Eigen::Index(m.halfedge_edge[i]), k);
            sum += value;
            scale = (std::max)(scale, std::abs(value));
          }
          closedness = (std::max)(closedness, std::abs(sum) / scale);
        }
      }
      CHECK(r.closedness == Approx(closedness).epsilon(1e-9));
      CHECK(r.coclosedness == Approx(coclosedness).epsilon(1e-9));
      // Zeros: the vertex indices sum to the Euler characteristic exactly, so
      // every basis form has 2g - 2 zeros counted with multiplicity.
      for(std::size_t k = 0; k < forms.number_of_forms(); ++k)
      {
        Eigen::VectorXcd c = Eigen::VectorXcd::Zero(Eigen::Index(forms.number_of_forms()));
        c[Eigen::Index(k)] = 1.;
        int total = 0, negative = 0;
        std::vector<GCP::Holomorphic_one_forms<Surface_mesh>::Zero_point> zeros;
        REQUIRE(forms.zeros(c, zeros) == GCP::Error_code::OK);
        for(const auto& zero : zeros)
        {
          total += zero.multiplicity;
          negative += zero.multiplicity < 0 ? 1 : 0;
        }
        INFO("form " << k);
        CHECK(total == 2 * g - 2);
        if(g <= 2)
          CHECK(negative == 0); // on the fine genus 1 and 2 meshes, no spurious zero-pole pair
      }
      if(g <= 6)
      {
        const std::vector<double> minima = forms.lattice_minima(8);
        REQUIRE(minima.size() == 8);
        CHECK(minima.front() > 0.);
        CHECK(std::is_sorted(minima.begin(), minima.end()));
      }
    }
  }
}

TEST_CASE("Refinement lowers the conjugate defect on real meshes", "[forms]")
{
  for(const char* name : {"eight.off", "double-torus.obj"})
  {
    SECTION(name)
    {
      Surface_mesh sm = read_data(name);
      GCP::Holomorphic_one_forms<Surface_mesh> coarse(sm);
      REQUIRE(coarse.is_valid());
      const double before = coarse.residuals().conjugate;
      Surface_mesh fine = sm;
      CGAL::Subdivision_method_3::Loop_subdivision(fine, CGAL::parameters::number_of_iterations(1));
      GCP::Holomorphic_one_forms<Surface_mesh> refined(fine);
      REQUIRE(refined.is_valid());
      INFO("defect before " << before << " after " << refined.residuals().conjugate);
      CHECK(refined.residuals().conjugate < 0.5 * before);
    }
  }
}

TEST_CASE("Two triangulations of one surface have the same lattice minima", "[forms]")
{
  // The double torus, and an isotropic remeshing of it with other connectivity and resolution.
  const Surface_mesh original = read_data("double-torus.obj");
  Surface_mesh subdivided = original;
  CGAL::Subdivision_method_3::Loop_subdivision(subdivided, CGAL::parameters::number_of_iterations(1));
  Surface_mesh remeshed = subdivided;
  CGAL::Polygon_mesh_processing::isotropic_remeshing(faces(remeshed), 0.02, remeshed,
                                                     CGAL::parameters::number_of_iterations(3));
  GCP::Holomorphic_one_forms<Surface_mesh> a(subdivided), b(remeshed);
  REQUIRE(a.is_valid());
  REQUIRE(b.is_valid());
  // Counted by iteration: after remeshing, num_faces() also counts removed faces.
  const std::size_t faces_a = faces(subdivided).size(), faces_b = faces(remeshed).size();
  CHECK(faces_a != faces_b);
  const std::vector<double> ma = a.lattice_minima(8), mb = b.lattice_minima(8);
  REQUIRE(ma.size() == 8);
  REQUIRE(mb.size() == 8);
  for(std::size_t i = 0; i < 8; ++i)
  {
    INFO("minimum " << i << ": " << ma[i] << " vs " << mb[i] << " (" << faces_a << " and " << faces_b << " faces)");
    CHECK(std::abs(ma[i] - mb[i]) <= 0.01 * ma[i]);
  }
}

TEST_CASE("Surface_mesh and Polyhedron_3 give identical period matrices", "[forms]")
{
  for(const char* name : {"eight.off", "torus.obj"})
  {
    SECTION(name)
    {
      const Surface_mesh sm = read_data(name);
      Polyhedron poly;
      REQUIRE(CGAL::IO::read_polygon_mesh(std::string(GCP_DATA_DIR) + "/" + name, poly));
      GCP::Holomorphic_one_forms<Surface_mesh> a(sm);
      GCP::Holomorphic_one_forms<Polyhedron> b(poly);
      REQUIRE(a.is_valid());
      REQUIRE(b.is_valid());
      CHECK(a.period_matrix() == b.period_matrix());
      CHECK(a.harmonic_gram() == b.harmonic_gram());
    }
  }
}

TEST_CASE("The homology beside the factorization changes no digit", "[forms]")
{
  for(const char* name : {"eight.off", "torus.obj", "boot.obj"})
  {
    SECTION(name)
    {
      const Surface_mesh sm = read_data(name);
      GCP::Holomorphic_options sequential;
      sequential.concurrent_topology = false;
      GCP::Holomorphic_one_forms<Surface_mesh> a(sm), b(sm, sequential);
      REQUIRE(a.is_valid());
      REQUIRE(b.is_valid());
      CHECK(a.timings().concurrent_topology);
      CHECK(!b.timings().concurrent_topology);
      // With CHOLMOD the assembly runs beside the symbolic analysis of the pattern.
      CHECK(a.timings().concurrent_assembly == GCP::internal::Has_lower_pattern_analysis<GCP::Default_solver_traits>::value);
      CHECK(!b.timings().concurrent_assembly);
      CHECK(a.timings().assembly_ms > 0.);
      CHECK(a.timings().homology_ms > 0.);
      CHECK(a.timings().symbolic_factorization_ms > 0.); // the default solvers analyse apart
      CHECK(a.timings().symbolic_factorization_ms <= a.timings().factorization_ms);
      CHECK(a.timings().homology_wait_ms >= 0.);
      CHECK(b.timings().homology_wait_ms == 0.);
      CHECK(a.timings().dense_ms > 0.); // the dense 2g x 2g part of the periods stage
      CHECK(a.timings().dense_ms <= a.timings().periods_ms);
      CHECK(a.period_matrix() == b.period_matrix());
      CHECK(a.harmonic_gram() == b.harmonic_gram());
      CHECK(a.topology().intersection_form() == b.topology().intersection_form());
    }
  }
}

#if defined(__linux__) && defined(__x86_64__)
namespace {

// Makes every later clone() and clone3() of this process fail with EAGAIN, as
// when the system refuses a thread; false if the kernel does not allow it.
bool deny_new_threads()
{
  sock_filter filter[] = {
    BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, nr)),
    BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, __NR_clone3, 2, 0),
    BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, __NR_clone, 1, 0),
    BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ALLOW),
    BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ERRNO | (EAGAIN & SECCOMP_RET_DATA)),
  };
  sock_fprog program = { static_cast<unsigned short>(sizeof(filter) / sizeof(filter[0])), filter };
  return prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) == 0 && prctl(PR_SET_SECCOMP, SECCOMP_MODE_FILTER, &program) == 0;
}

} // namespace

TEST_CASE("Where no thread can be started the pipeline runs on one and gives the same digits", "[forms]")
{
  // The boot (genus 12) is large enough for the residuals' second thread too.
  // LDLT: the child must not call OpenBLAS, whose worker threads it lacks.
  typedef GCP::Holomorphic_one_forms<Surface_mesh, GCP::LDLT_solver_traits> Forms;
  const Surface_mesh sm = read_data("boot.obj");
  const Forms threaded(sm);
  REQUIRE(threaded.is_valid());
  REQUIRE(threaded.timings().concurrent_topology);

  enum { SAME = 0, NO_SECCOMP = 10, INVALID, CLAIMS_CONCURRENT, DIFFERENT };
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if(child == 0)
  {
    int outcome = NO_SECCOMP;
    if(deny_new_threads())
    {
      const Forms alone(sm);
      if(!alone.is_valid())
        outcome = INVALID;
      else if(alone.timings().concurrent_topology)
        outcome = CLAIMS_CONCURRENT;
      else if(alone.period_matrix() != threaded.period_matrix() ||
              alone.residuals().closedness != threaded.residuals().closedness ||
              alone.residuals().coclosedness != threaded.residuals().coclosedness)
        outcome = DIFFERENT;
      else
        outcome = SAME;
    }
    _exit(outcome); // no Catch2 teardown in the child
  }
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  REQUIRE(WIFEXITED(status));
  if(WEXITSTATUS(status) == NO_SECCOMP)
    WARN("seccomp filters are not available: threads could not be denied, nothing was checked");
  else
    CHECK(WEXITSTATUS(status) == SAME);
}
#endif

namespace {

// A model of the solver concept without `solver()`: the library then solves
// the 2g right-hand sides one at a time instead of in one block.
class Column_by_column_LDLT
{
public:
  typedef GCP::LDLT_solver_traits::NT NT;
  typedef GCP::LDLT_solver_traits::Vector Vector;
  typedef GCP::LDLT_solver_traits::Matrix Matrix;
  bool factor(const Matrix& A, NT& D) { return inner_.factor(A, D); }
  bool linear_solver(const Vector& B, Vector& X) { return inner_.linear_solver(B, X); }
  bool linear_solver(const Matrix& A, const Vector& B, Vector& X, NT& D) { return inner_.linear_solver(A, B, X, D); }

private:
  GCP::LDLT_solver_traits inner_;
};

} // namespace

TEST_CASE("LDLT, conjugate gradients and CHOLMOD agree", "[forms]")
{
  const Surface_mesh sm = read_data("double-torus.obj");
  GCP::Holomorphic_one_forms<Surface_mesh, GCP::LDLT_solver_traits> ldlt(sm);
  GCP::CG_solver_traits cg_solver;
  cg_solver.solver().setTolerance(1e-13);
  cg_solver.solver().setMaxIterations(100000);
  GCP::Holomorphic_one_forms<Surface_mesh, GCP::CG_solver_traits> cg(sm, GCP::Holomorphic_options(), cg_solver);
  REQUIRE(ldlt.is_valid());
  REQUIRE(cg.is_valid());
  CHECK((ldlt.period_matrix() - cg.period_matrix()).cwiseAbs().maxCoeff() < 1e-8);
  // Blocked and column-by-column back-solves give the same forms.
  STATIC_REQUIRE(GCP::internal::Has_eigen_solver<GCP::LDLT_solver_traits>::value);
  STATIC_REQUIRE(!GCP::internal::Has_eigen_solver<Column_by_column_LDLT>::value);
  // Eigen solvers are analysed beside the homology and factored after it; others in one call.
  STATIC_REQUIRE(GCP::internal::Has_pattern_analysis<GCP::LDLT_solver_traits>::value);
  STATIC_REQUIRE(GCP::internal::Has_pattern_analysis<GCP::CG_solver_traits>::value);
  STATIC_REQUIRE(!GCP::internal::Has_pattern_analysis<Column_by_column_LDLT>::value);
  STATIC_REQUIRE(!GCP::internal::Has_lower_pattern_analysis<GCP::LDLT_solver_traits>::value);
  GCP::Holomorphic_one_forms<Surface_mesh, Column_by_column_LDLT> by_column(sm);
  REQUIRE(by_column.is_valid());
  CHECK((ldlt.period_matrix() - by_column.period_matrix()).cwiseAbs().maxCoeff() < 1e-12);
#if defined(CGAL_GCP_HAS_CHOLMOD)
  GCP::Holomorphic_one_forms<Surface_mesh, GCP::Cholmod_solver_traits> cholmod(sm);
  REQUIRE(cholmod.is_valid());
  CHECK((ldlt.period_matrix() - cholmod.period_matrix()).cwiseAbs().maxCoeff() < 1e-8);
#endif
}

namespace {

// A hand-written model of SparseLinearAlgebraWithFactorTraits_d that provides
// the concept's members and nothing more (no `solver()`, so the library can
// neither split the analysis nor solve in blocks): a sparse Cholesky
// factorization of the full matrix with its own fill-reducing ordering.
// Copies share the factorization (Eigen's solvers cannot be copied).
class Hand_written_llt
{
public:
  typedef double NT;
  typedef CGAL::Eigen_vector<double> Vector;
  typedef CGAL::Eigen_sparse_matrix<double> Matrix;
  bool factor(const Matrix& A, NT& D)
  {
    D = 1.;
    llt_->compute(A.eigen_object());
    return llt_->info() == Eigen::Success;
  }
  bool linear_solver(const Vector& B, Vector& X)
  {
    X = llt_->solve(B);
    return llt_->info() == Eigen::Success;
  }
  bool linear_solver(const Matrix& A, const Vector& B, Vector& X, NT& D)
  {
    return factor(A, D) && linear_solver(B, X);
  }

private:
  typedef Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int> > LLT;
  std::shared_ptr<LLT> llt_ = std::make_shared<LLT>();
};

typedef CGAL::Eigen_solver_traits<Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int> > >
  Sparse_lu_traits;

// The period matrix of `sm` with `Solver`, and how far it is from the default solver's.
template <class Solver>
double period_matrix_difference(const Surface_mesh& sm, const GCP::Holomorphic_one_forms<Surface_mesh>& reference,
                                const Solver& solver = Solver())
{
  GCP::Holomorphic_one_forms<Surface_mesh, Solver> forms(sm, GCP::Holomorphic_options(), solver);
  INFO(forms.error_message());
  REQUIRE(forms.is_valid());
  REQUIRE(forms.period_matrix().rows() == reference.period_matrix().rows());
  return (forms.period_matrix() - reference.period_matrix()).cwiseAbs().maxCoeff();
}

} // namespace

TEST_CASE("Any model of the solver concept gives the default solver's period matrix", "[forms][solvers]")
{
  // SparseLU's info() is unset between analyzePattern() and factorize(): the
  // library must not read it there (it did, and refused the Laplacian).
  STATIC_REQUIRE(GCP::internal::Has_pattern_analysis<Sparse_lu_traits>::value);
  STATIC_REQUIRE(!GCP::internal::Has_pattern_analysis<Hand_written_llt>::value);
  for(const char* name : {"double-torus.obj", "half-torus.obj", "chipped-torus.obj"})
  {
    SECTION(name)
    {
      const Surface_mesh sm = read_data(name);
      GCP::Holomorphic_one_forms<Surface_mesh> reference(sm);
      REQUIRE(reference.is_valid());
      GCP::CG_solver_traits cg;
      cg.solver().setTolerance(1e-13);
      cg.solver().setMaxIterations(100000);
      // Direct solvers agree to round-off; CG to its tolerance.
      CHECK(period_matrix_difference<Sparse_lu_traits>(sm, reference) < 1e-10);
      CHECK(period_matrix_difference<GCP::LDLT_solver_traits>(sm, reference) < 1e-10);
      CHECK(period_matrix_difference<Hand_written_llt>(sm, reference) < 1e-10);
      CHECK(period_matrix_difference(sm, reference, cg) < 1e-8);
    }
  }
  // The one-shot functions take the same solvers as a named parameter.
  const Surface_mesh half = read_data("half-torus.obj");
  const GCP::Global_conformal_map_result lu =
    GCP::compute_period_matrix(half, CGAL::parameters::sparse_linear_solver(Sparse_lu_traits()));
  CHECK(lu.code == GCP::Error_code::OK);
}

namespace {

typedef GCP::Holomorphic_one_forms<Surface_mesh> Forms;

// Calls every query of `forms` that takes coefficients with `c` and checks
// that each refuses it with `expected`, writing nothing.
void check_refused(const Forms& forms, const Surface_mesh& sm, const Eigen::VectorXcd& c, GCP::Error_code expected)
{
  CHECK(forms.check_coefficients(c) == expected);
  const Point_2 untouched(-7., -7.);
  auto uv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), sm);
  for(auto h : halfedges(sm))
    put(uv, h, untouched);
  GCP::Map_distortion distortion;
  distortion.angle_mean_deg = -1.;
  CHECK(forms.integrate(c, uv, distortion) == expected);
  CHECK(distortion.angle_mean_deg == -1.);
  CHECK(forms.integrate(c, uv) == expected);
  std::size_t written = 0;
  for(auto h : halfedges(sm))
    written += get(uv, h) != untouched ? 1 : 0;
  CHECK(written == 0);

  std::map<Surface_mesh::Edge_index, Complex> form;
  CHECK(forms.holomorphic_form(c, boost::make_assoc_property_map(form)) == expected);
  CHECK(form.empty());
  std::vector<Forms::Zero_point> zeros(1, Forms::Zero_point{Forms::vertex_descriptor(), 7});
  CHECK(forms.zeros(c, zeros) == expected);
  CHECK((zeros.size() == 1 && zeros[0].multiplicity == 7));
  double value = -1.;
  CHECK(forms.non_uniformity(c, value) == expected);
  CHECK(value == -1.);
  std::vector<Forms::vertex_descriptor> minima;
  CHECK(forms.stretching_factor_minima(c, minima) == expected);
  CHECK(minima.empty());
  std::vector<GCP::Boundary_image> images;
  CHECK(forms.boundary_images(c, images) == expected);
  CHECK(images.empty());
  const GCP::Branched_map<Surface_mesh> branched = forms.branched_map(c);
  CHECK(branched.code == expected);
  CHECK(!branched.message.empty());
  CHECK(branched.triangles.empty());
  const GCP::Conformal_atlas<Surface_mesh> atlas = forms.conformal_atlas(c);
  CHECK(atlas.code == expected);
  CHECK(!atlas.message.empty());
  CHECK(atlas.charts.empty());
}

} // namespace

TEST_CASE("Misuse: every query refuses wrong coefficients with its own code", "[forms][misuse]")
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for(const char* name : {"eight.off", "half-torus.obj", "chipped-torus.obj"})
  {
    SECTION(name)
    {
      const Surface_mesh sm = read_data(name);
      const Forms forms(sm);
      REQUIRE(forms.is_valid());
      const Eigen::Index n = Eigen::Index(forms.number_of_forms());
      REQUIRE(n >= 1);
      for(const Eigen::Index size : {Eigen::Index(0), Eigen::Index(1), n - 1, n + 1, 2 * n + 1})
        if(size != n)
        {
          INFO(size << " coefficients for " << n << " forms");
          check_refused(forms, sm, Eigen::VectorXcd::Ones(size), GCP::Error_code::ERROR_WRONG_NUMBER_OF_COEFFICIENTS);
        }
      Eigen::VectorXcd c = Eigen::VectorXcd::Ones(n);
      c[n - 1] = Complex(nan, 0.);
      check_refused(forms, sm, c, GCP::Error_code::ERROR_INVALID_COEFFICIENTS);
      c[n - 1] = Complex(1., inf);
      check_refused(forms, sm, c, GCP::Error_code::ERROR_INVALID_COEFFICIENTS);
      check_refused(forms, sm, Eigen::VectorXcd::Zero(n), GCP::Error_code::ERROR_INVALID_COEFFICIENTS);

      // The same coefficients, well formed, are accepted by every query.
      const Eigen::VectorXcd good = Eigen::VectorXcd::Ones(n);
      CHECK(forms.check_coefficients(good) == GCP::Error_code::OK);
      auto uv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), sm);
      GCP::Map_distortion distortion;
      CHECK(forms.integrate(good, uv, distortion) == GCP::Error_code::OK);
      CHECK(std::isfinite(distortion.angle_mean_deg));
      std::vector<Forms::Zero_point> zeros;
      CHECK(forms.zeros(good, zeros) == GCP::Error_code::OK);
      double value = -1.;
      CHECK(forms.non_uniformity(good, value) == GCP::Error_code::OK);
      CHECK(std::isfinite(value));
      std::vector<GCP::Boundary_image> images;
      CHECK(forms.boundary_images(good, images) == GCP::Error_code::OK);
      CHECK(images.size() == forms.topology().number_of_boundary_loops());

      // Other arguments out of range.
      std::map<Surface_mesh::Edge_index, double> real_form;
      const std::size_t harmonic = forms.is_bordered() ? forms.number_of_forms() : std::size_t(2 * forms.genus());
      CHECK(forms.harmonic_form(harmonic, boost::make_assoc_property_map(real_form)) == GCP::Error_code::ERROR_WRONG_PARAMETER);
      CHECK(real_form.empty());
      CHECK(forms.harmonic_form(harmonic - 1, boost::make_assoc_property_map(real_form)) == GCP::Error_code::OK);
      CHECK(forms.most_uniform_form(0).size() == 0);
      CHECK(forms.lattice_minima(0).empty());
      CHECK(forms.topology().generator(forms.topology().number_of_generators()).empty());
      CHECK(std::isnan(forms.topology().generator_length(forms.topology().number_of_generators())));
      std::map<Surface_mesh::Edge_index, int> cocycle;
      CHECK(forms.topology().cocycle(forms.topology().number_of_generators(), boost::make_assoc_property_map(cocycle)) ==
            GCP::Error_code::ERROR_WRONG_PARAMETER);
      CHECK(cocycle.empty());
    }
  }
}

TEST_CASE("Misuse: queries on an invalid object return its error", "[forms][misuse]")
{
  // A sphere (valid mesh, no form), a Moebius strip (invalid mesh), and a
  // torus with a base vertex out of range (invalid option).
  GCP::Holomorphic_options bad_base;
  bad_base.topology.base_vertex = 1000000;
  const Surface_mesh torus = read_data("torus.obj");
  const Surface_mesh sphere = read_data("sphere.obj");
  Surface_mesh moebius;
  CGAL::IO::read_polygon_mesh(std::string(GCP_DATA_DIR) + "/moebius.obj", moebius); // may refuse: then empty
  const std::pair<const Surface_mesh*, GCP::Holomorphic_options> cases[] = {
    {&sphere, GCP::Holomorphic_options()}, {&moebius, GCP::Holomorphic_options()}, {&torus, bad_base}};
  for(const auto& input : cases)
  {
    const Surface_mesh& sm = *input.first;
    const Forms forms(sm, input.second);
    INFO(num_faces(sm) << " faces: " << forms.error_message());
    REQUIRE(!forms.is_valid());
    const GCP::Error_code code = forms.error_code();
    CHECK(!forms.error_message().empty());
    CHECK(forms.number_of_forms() == 0);
    CHECK(forms.period_matrix().size() == 0);
    CHECK(forms.harmonic_gram().size() == 0);
    CHECK(std::isnan(forms.reduced_modulus().real()));
    CHECK(forms.lattice_minima().empty());
    CHECK(forms.most_uniform_form().size() == 0);
    std::map<Surface_mesh::Edge_index, double> real_form;
    CHECK(forms.harmonic_form(0, boost::make_assoc_property_map(real_form)) == code);
    CHECK(real_form.empty());
    for(const Eigen::Index size : {0, 1, 2})
      check_refused(forms, sm, Eigen::VectorXcd::Ones(size), code);
    // The topology's queries are safe too.
    const GCP::Surface_topology<Surface_mesh>& topology = forms.topology();
    CHECK(topology.generator(0).empty());
    auto cut = get(CGAL::dynamic_edge_property_t<bool>(), sm);
    if(!topology.is_valid())
    {
      std::map<Surface_mesh::Edge_index, int> cocycle;
      CHECK(topology.cocycle(0, boost::make_assoc_property_map(cocycle)) == topology.error_code());
      CHECK(topology.cut_graph(cut) == 0);
    }
    // The one-shot functions say the same.
    Surface_mesh copy = sm;
    auto uv = copy.add_property_map<Surface_mesh::Halfedge_index, Point_2>("h:uv").first;
    if(input.second.topology.base_vertex == 0)
      CHECK(GCP::global_conformal_map(copy, uv).code == code);
  }
}

TEST_CASE("global_conformal_map on bordered meshes: the first symmetric form", "[forms][bordered]")
{
  // It built g coefficients where number_of_forms() are needed: the half
  // torus (g = 0) crashed, the chipped torus (g = 1, 2 forms) failed Eigen's assertion.
  for(const char* name : {"half-torus.obj", "chipped-torus.obj", "eight-hole.off"})
  {
    SECTION(name)
    {
      Surface_mesh sm = read_data(name);
      const Forms forms(sm);
      REQUIRE(forms.is_valid());
      REQUIRE(forms.is_bordered());
      auto uv = sm.add_property_map<Surface_mesh::Halfedge_index, Point_2>("h:uv").first;
      const GCP::Global_conformal_map_result map = GCP::global_conformal_map(sm, uv);
      REQUIRE(map.code == GCP::Error_code::OK);
      CHECK((map.period_matrix - forms.period_matrix()).cwiseAbs().maxCoeff() == 0.);
      // The same map as integrate() of the first basis form.
      Eigen::VectorXcd first = Eigen::VectorXcd::Zero(Eigen::Index(forms.number_of_forms()));
      first[0] = 1.;
      auto expected = get(CGAL::dynamic_halfedge_property_t<Point_2>(), sm);
      GCP::Map_distortion distortion;
      REQUIRE(forms.integrate(first, expected, distortion) == GCP::Error_code::OK);
      std::size_t different = 0, not_finite = 0;
      for(auto f : faces(sm))
        for(auto h : CGAL::halfedges_around_face(halfedge(f, sm), sm))
        {
          different += get(uv, h) != get(expected, h) ? 1 : 0;
          not_finite += std::isfinite(get(uv, h).x()) && std::isfinite(get(uv, h).y()) ? 0 : 1;
        }
      CHECK(different == 0);
      CHECK(not_finite == 0);
      CHECK(map.distortion.angle_mean_deg == distortion.angle_mean_deg);
      CHECK(map.distortion.angle_mean_deg < 20.);
    }
  }
}

#if defined(CGAL_GCP_HAS_CHOLMOD)
// A 5-point Laplacian on a grid of `rows` x `columns` vertices (vertex
// i * columns + j at row i, column j), shifted by `diagonal` - 4 to be definite.
Eigen::SparseMatrix<double> shifted_grid_laplacian(int rows, int columns, double diagonal = 4.01)
{
  const int n = rows * columns;
  std::vector<Eigen::Triplet<double> > entries;
  for(int v = 0; v < n; ++v)
  {
    entries.emplace_back(v, v, diagonal);
    if(v % columns + 1 < columns) { entries.emplace_back(v, v + 1, -1.); entries.emplace_back(v + 1, v, -1.); }
    if(v + columns < n) { entries.emplace_back(v, v + columns, -1.); entries.emplace_back(v + columns, v, -1.); }
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(entries.begin(), entries.end());
  return A;
}

// n x columns right-hand sides of no particular structure.
Eigen::MatrixXd wavy_right_hand_sides(Eigen::Index n, Eigen::Index columns)
{
  return Eigen::MatrixXd::NullaryExpr(n, columns, [](Eigen::Index i, Eigen::Index j) {
    return std::sin(double(i + 7 * j));
  });
}

// Factors `A` with two solvers that differ in one setting.
void factor_both(const Eigen::SparseMatrix<double>& A, GCP::Cholmod_supernodal_llt& first,
                 GCP::Cholmod_supernodal_llt& second)
{
  first.compute(A);
  second.compute(A);
  REQUIRE(first.info() == Eigen::Success);
  REQUIRE(second.info() == Eigen::Success);
}

TEST_CASE("CHOLMOD solves in place, in blocks of any width", "[forms]")
{
  // A shifted 5-point Laplacian on a 20 x 25 grid: symmetric positive definite.
  const Eigen::SparseMatrix<double> A = shifted_grid_laplacian(20, 25, 4.5);
  const int n = int(A.rows());
  std::mt19937 random(3);
  std::uniform_real_distribution<double> uniform(-1., 1.);
  const Eigen::MatrixXd B = Eigen::MatrixXd::NullaryExpr(n, 40, [&]() { return uniform(random); });
  const Eigen::MatrixXd expected = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> >(A).solve(B);

  // A solver changes SuiteSparse's allocator only when allowed to.
  const bool advised_before = GCP::internal::suitesparse_allocations_advised();
  {
    GCP::Cholmod_supernodal_llt guest;
    CHECK(!guest.process_wide_settings().suitesparse_allocator);
    CHECK(!guest.process_wide_settings().openblas_threads);
    guest.compute(A);
    REQUIRE(guest.info() == Eigen::Success);
    CHECK(GCP::internal::suitesparse_allocations_advised() == advised_before);
  }
  GCP::Cholmod_supernodal_llt solver;
  GCP::Process_wide_settings allocator_only;
  allocator_only.suitesparse_allocator = true;
  solver.set_process_wide_settings(allocator_only);
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(n, 40);
  CHECK(!solver.solve_in_place(B, X)); // nothing factored yet
  // Allowed, the solver advised SuiteSparse's allocations (nobody else set them here).
  CHECK(GCP::internal::suitesparse_allocations_advised());
  // Large blocks on whole huge pages (Linux), zeroed by calloc; all of them freed by free().
  for(const std::size_t bytes : {std::size_t(100), std::size_t(3) << 20, (std::size_t(5) << 20) + 8})
  {
    unsigned char* block = static_cast<unsigned char*>(GCP::internal::advised_calloc(bytes, 1));
    REQUIRE(block != nullptr);
    CHECK(std::all_of(block, block + bytes, [](unsigned char c) { return c == 0; }));
#if defined(__linux__)
    if(bytes >= GCP::internal::huge_aligned_bytes)
      CHECK(reinterpret_cast<std::uintptr_t>(block) % GCP::internal::huge_page_bytes == 0);
#endif
    std::free(block);
    void* plain = GCP::internal::advised_malloc(bytes);
    REQUIRE(plain != nullptr);
    std::free(plain);
  }
  volatile std::size_t too_many = std::size_t(-1) / 2; // not a constant: no compile-time overflow warning
  CHECK(GCP::internal::advised_calloc(too_many, 4) == nullptr); // count * size overflows
  solver.compute(A);
  REQUIRE(solver.info() == Eigen::Success);
  // Blocks of 16, 16 and 8 columns, then 16 again: the workspace is reshaped
  // for the narrower block and back.
  const int starts[] = {0, 16, 32, 8}, widths[] = {16, 16, 8, 16};
  for(int b = 0; b < 4; ++b)
  {
    X.middleCols(starts[b], widths[b]).setZero();
    REQUIRE(solver.solve_in_place(B.middleCols(starts[b], widths[b]), X.middleCols(starts[b], widths[b])));
    CHECK((X.middleCols(starts[b], widths[b]) - expected.middleCols(starts[b], widths[b])).cwiseAbs().maxCoeff() < 1e-12);
  }
  // Blocks that are not contiguous (rows of a taller matrix) are solved too.
  Eigen::MatrixXd taller = Eigen::MatrixXd::Zero(n + 3, 5);
  Eigen::MatrixXd taller_b = Eigen::MatrixXd::Zero(n + 3, 5);
  taller_b.topRows(n) = B.leftCols(5);
  REQUIRE(solver.solve_in_place(taller_b.topRows(n), taller.topRows(n)));
  CHECK((taller.topRows(n) - expected.leftCols(5)).cwiseAbs().maxCoeff() < 1e-12);
  // The in-place solve is the one the package uses for CHOLMOD.
  STATIC_REQUIRE(GCP::internal::Has_in_place_solve<GCP::Cholmod_solver_traits>::value);
  STATIC_REQUIRE(GCP::internal::Has_pattern_analysis<GCP::Cholmod_solver_traits>::value);
  STATIC_REQUIRE(!GCP::internal::Has_in_place_solve<GCP::LDLT_solver_traits>::value);
}

TEST_CASE("The lower pattern of the pinned Laplacian alone gives CHOLMOD's analysis", "[forms]")
{
  // Edges (smaller, larger) of 6 vertices, 1-3 twice as two edges of a valid
  // mesh may be; the pattern needs nothing else of the mesh.
  GCP::internal::Indexed_mesh m;
  m.number_of_vertices = 6;
  m.edge_vertices = {{{0, 1}}, {{1, 3}}, {{0, 2}}, {{2, 5}}, {{1, 3}}, {{2, 4}}, {{3, 4}}, {{1, 2}}, {{4, 5}}, {{0, 5}}};
  m.number_of_edges = m.edge_vertices.size();
  std::vector<double> star(m.number_of_edges);
  for(std::size_t e = 0; e < star.size(); ++e)
    star[e] = 0.5 + 0.1 * double(e);
  for(const int pinned : {0, 3, 5})
  {
    Eigen::SparseMatrix<double> laplacian;
    GCP::internal::build_pinned_laplacian(m, star, pinned, laplacian);
    const Eigen::SparseMatrix<double> lower = laplacian.triangularView<Eigen::Lower>();
    const GCP::internal::Lower_pattern pattern = GCP::internal::pinned_laplacian_lower_pattern(m, pinned);
    REQUIRE(pattern.column_starts.size() == std::size_t(lower.cols()) + 1);
    CHECK(std::equal(pattern.column_starts.begin(), pattern.column_starts.end(), lower.outerIndexPtr()));
    REQUIRE(pattern.rows.size() == std::size_t(lower.nonZeros()));
    CHECK(std::equal(pattern.rows.begin(), pattern.rows.end(), lower.innerIndexPtr()));
  }

  // The analysis of the pattern alone is the analysis of the matrix: the same
  // factor to the last bit.
  const Eigen::SparseMatrix<double> A = shifted_grid_laplacian(30, 40);
  const Eigen::SparseMatrix<double> lower = A.triangularView<Eigen::Lower>();
  const std::vector<int> column_starts(lower.outerIndexPtr(), lower.outerIndexPtr() + lower.cols() + 1);
  const std::vector<int> rows(lower.innerIndexPtr(), lower.innerIndexPtr() + lower.nonZeros());
  GCP::Cholmod_supernodal_llt from_matrix, from_pattern;
  from_matrix.compute(A);
  REQUIRE(from_matrix.info() == Eigen::Success);
  from_pattern.analyze_lower_pattern(A.rows(), column_starts.data(), rows.data());
  REQUIRE(from_pattern.info() == Eigen::Success);
  from_pattern.factorize(A);
  REQUIRE(from_pattern.info() == Eigen::Success);
  const Eigen::MatrixXd B = wavy_right_hand_sides(A.rows(), 3);
  CHECK(from_pattern.solve(B) == from_matrix.solve(B));
  CHECK(from_pattern.analysis_flops() == from_matrix.analysis_flops());
  // A second analysis replaces the first factor.
  from_pattern.analyze_lower_pattern(A.rows(), column_starts.data(), rows.data());
  from_pattern.factorize(A);
  CHECK(from_pattern.solve(B) == from_matrix.solve(B));
  STATIC_REQUIRE(GCP::internal::Has_lower_pattern_analysis<GCP::Cholmod_solver_traits>::value);
}

TEST_CASE("CHOLMOD's OpenMP loops run serially and give the same factor", "[forms]")
{
  // On a 70 x 70 grid the top supernodes are large enough for CHOLMOD's OpenMP loops.
  const Eigen::SparseMatrix<double> A = shifted_grid_laplacian(70, 70);
  const Eigen::MatrixXd B = wavy_right_hand_sides(A.rows(), 3);
#if defined(CGAL_GCP_HAS_OPENMP_RUNTIME)
  const int levels = omp_get_max_active_levels();
  {
    GCP::internal::Serial_openmp_scope outer;
    CHECK(omp_get_max_active_levels() == 0);
    {
      GCP::internal::Serial_openmp_scope inner;
      CHECK(omp_get_max_active_levels() == 0);
    }
    CHECK(omp_get_max_active_levels() == 0); // the outer scope still holds
  }
  CHECK(omp_get_max_active_levels() == levels);
#endif
  GCP::Cholmod_supernodal_llt serial, teams;
  CHECK(serial.serial_openmp_loops());
  teams.set_serial_openmp_loops(false);
  factor_both(A, serial, teams);
#if defined(CGAL_GCP_HAS_OPENMP_RUNTIME)
  CHECK(omp_get_max_active_levels() == levels); // restored after the factorization
#endif
  const Eigen::MatrixXd x_serial = serial.solve(B), x_teams = teams.solve(B);
  CHECK((A * x_serial - B).norm() < 1e-12 * B.norm());
  // The loops only clear, copy and add disjoint entries: the same bits.
  CHECK(x_serial == x_teams);
  // factorize() after analyzePattern(), the package's path, gives the same bits too.
  serial.analyzePattern(A);
  serial.factorize(A);
  REQUIRE(serial.info() == Eigen::Success);
  CHECK(Eigen::MatrixXd(serial.solve(B)) == x_teams);
}

TEST_CASE("CHOLMOD's BLAS runs on one thread below the bound and gives the same solution", "[forms]")
{
  typedef GCP::internal::Openblas_threads Threads;
  // A 160 x 160 grid (25,600 rows, far below the default bound): its top
  // separators give dense blocks large enough for OpenBLAS to thread.
  const Eigen::SparseMatrix<double> A = shifted_grid_laplacian(160, 160);
  const Eigen::MatrixXd B = wavy_right_hand_sides(A.rows(), 5);
  const int threads = Threads::available() ? Threads::get() : 0;
  if(Threads::available())
  {
    GCP::internal::Single_blas_thread_scope outer;
    CHECK(Threads::get() == 1);
    {
      GCP::internal::Single_blas_thread_scope inner;
      CHECK(Threads::get() == 1);
    }
    CHECK(Threads::get() == 1); // the outer scope still holds
  }
  if(Threads::available())
  {
    CHECK(Threads::get() == threads); // restored
    GCP::internal::Single_blas_thread_scope disengaged(false);
    CHECK(Threads::get() == threads);
  }
  // Only a solver allowed to change OpenBLAS's thread count does so.
  GCP::Cholmod_supernodal_llt single, threaded;
  GCP::Process_wide_settings blas_only;
  blas_only.openblas_threads = true;
  single.set_process_wide_settings(blas_only);
  CHECK(single.single_blas_thread_below_flops() == 5e9);
  CHECK(single.analysis_flops() == 0.);
  CHECK(threaded.single_blas_thread_below_flops() == 5e9); // but not allowed
  factor_both(A, single, threaded);
  CHECK(single.analysis_flops() > 0.);
  CHECK(single.analysis_flops() < single.single_blas_thread_below_flops()); // below the bound
  CHECK(threaded.analysis_flops() == single.analysis_flops());
  if(Threads::available())
    CHECK(Threads::get() == threads); // restored after the factorization
  Eigen::MatrixXd x_single(B.rows(), B.cols()), x_threaded(B.rows(), B.cols());
  REQUIRE(single.solve_in_place(B, x_single));
  REQUIRE(threaded.solve_in_place(B, x_threaded));
  if(Threads::available())
    CHECK(Threads::get() == threads); // and after the solve
  CHECK((A * x_single - B).norm() < 1e-12 * B.norm());
  // OpenBLAS's threaded kernels sum in another order: the same solution to
  // round-off, not bitwise.
  CHECK((x_single - x_threaded).norm() < 1e-14 * x_threaded.norm());
}

TEST_CASE("CHOLMOD solves the two halves of many right-hand sides on two threads", "[forms]")
{
  const Eigen::SparseMatrix<double> A = shifted_grid_laplacian(70, 70);
  const Eigen::MatrixXd B = wavy_right_hand_sides(A.rows(), 21); // halves of 10 and 11 columns
  GCP::Cholmod_supernodal_llt two, one;
  GCP::Process_wide_settings blas_only; // with OpenBLAS, two halves need its count at 1
  blas_only.openblas_threads = true;
  two.set_process_wide_settings(blas_only);
  CHECK(two.two_thread_solve_columns() == 16);
  one.set_two_thread_solve_columns(0);
  factor_both(A, two, one);
  Eigen::MatrixXd x_two(B.rows(), B.cols()), x_one(B.rows(), B.cols());
  // Twice each: the second call reuses the workspaces of both halves.
  for(int call = 0; call < 2; ++call)
  {
    x_two.setZero();
    REQUIRE(two.solve_in_place(B, x_two));
    REQUIRE(one.solve_in_place(B, x_one));
    CHECK((A * x_two - B).norm() < 1e-12 * B.norm());
    CHECK((x_two - x_one).norm() < 1e-14 * x_one.norm());
  }
  {
    // Under a Sequential_scope the halves are solved one after the other,
    // with the bits of the two threads. One block of 18 columns differs from
    // two of 9 in the last digits here (OpenBLAS's kernels): solved so, a
    // genus-9 mesh had a zero of its most uniform form at another vertex.
    const Eigen::MatrixXd B18 = B.leftCols(18);
    Eigen::MatrixXd x_threads(B.rows(), 18), x_alone(B.rows(), 18);
    REQUIRE(two.solve_in_place(B18, x_threads));
    const GCP::Sequential_scope alone;
    REQUIRE(two.solve_in_place(B18, x_alone));
    CHECK(x_alone == x_threads);
  }
  // Narrower blocks than the workspaces were made for: 16 columns (halves of
  // 8), then 15 (below the bound, on one thread).
  for(Eigen::Index columns : {16, 15})
  {
    Eigen::MatrixXd x(B.rows(), columns);
    REQUIRE(two.solve_in_place(B.leftCols(columns), x));
    CHECK((x - x_one.leftCols(columns)).norm() < 1e-14 * x_one.norm());
  }
  // A block of a wider matrix (the pipeline writes its solutions in place into
  // middle columns of all the potentials).
  Eigen::MatrixXd wide = Eigen::MatrixXd::Zero(B.rows(), 25);
  REQUIRE(two.solve_in_place(B, wide.middleCols(2, 21)));
  CHECK((wide.middleCols(2, 21) - x_one).norm() < 1e-14 * x_one.norm());
  CHECK(wide.leftCols(2).isZero(0.));
  CHECK(wide.rightCols(2).isZero(0.));
}
#endif

namespace {

// Whether two results have the same bits: period matrix, residuals and the
// corners of the first form's map.
bool same_bits(const GCP::Holomorphic_one_forms<Surface_mesh>& a, const GCP::Holomorphic_one_forms<Surface_mesh>& b,
               Surface_mesh& mesh)
{
  if(!a.is_valid() || !b.is_valid() || a.period_matrix() != b.period_matrix() ||
     a.residuals().closedness != b.residuals().closedness || a.residuals().conjugate != b.residuals().conjugate)
    return false;
  Eigen::VectorXcd first = Eigen::VectorXcd::Zero(Eigen::Index(a.number_of_forms()));
  first[0] = 1.;
  auto uv_a = mesh.add_property_map<Surface_mesh::Halfedge_index, Point_2>("h:same_bits_a").first;
  auto uv_b = mesh.add_property_map<Surface_mesh::Halfedge_index, Point_2>("h:same_bits_b").first;
  a.integrate(first, uv_a);
  b.integrate(first, uv_b);
  bool same = true;
  for(Surface_mesh::Halfedge_index h : halfedges(mesh))
    same = same && uv_a[h] == uv_b[h];
  mesh.remove_property_map(uv_a);
  mesh.remove_property_map(uv_b);
  return same;
}

} // namespace

TEST_CASE("Two Holomorphic_one_forms on two threads give the bits of one after the other", "[forms][threads]")
{
  typedef GCP::Holomorphic_one_forms<Surface_mesh> Forms; // the default solver: CHOLMOD when present
  Surface_mesh eight = read_data("eight.off"), torus = read_data("torus.obj");
  const Forms eight_alone(eight), torus_alone(torus);
  REQUIRE(eight_alone.is_valid());
  REQUIRE(torus_alone.is_valid());
#if defined(CGAL_GCP_HAS_OPENMP_RUNTIME)
  const int levels = omp_get_max_active_levels();
#endif
  for(int round = 0; round < 4; ++round)
  {
    std::unique_ptr<Forms> eight_beside, torus_beside;
#if defined(CGAL_GCP_HAS_OPENMP_RUNTIME)
    int levels_after_eight = -1, levels_after_torus = -1;
#endif
    std::thread first([&]() {
      eight_beside = std::make_unique<Forms>(eight);
#if defined(CGAL_GCP_HAS_OPENMP_RUNTIME)
      levels_after_eight = omp_get_max_active_levels();
#endif
    });
    std::thread second([&]() {
      torus_beside = std::make_unique<Forms>(torus);
#if defined(CGAL_GCP_HAS_OPENMP_RUNTIME)
      levels_after_torus = omp_get_max_active_levels();
#endif
    });
    first.join();
    second.join();
    CHECK(same_bits(*eight_beside, eight_alone, eight));
    CHECK(same_bits(*torus_beside, torus_alone, torus));
#if defined(CGAL_GCP_HAS_OPENMP_RUNTIME)
    // Each thread's OpenMP setting is its own again, and this one's untouched.
    const int fresh = std::async(std::launch::async, [] { return omp_get_max_active_levels(); }).get();
    CHECK(levels_after_eight == fresh);
    CHECK(levels_after_torus == fresh);
    CHECK(omp_get_max_active_levels() == levels);
#endif
  }
}

TEST_CASE("Under a Sequential_scope everything runs on the calling thread, with the same bits", "[forms][threads]")
{
  // The boot (genus 12) is large enough for every second thread of the pipeline.
  typedef GCP::Holomorphic_one_forms<Surface_mesh> Forms;
  Surface_mesh boot = read_data("boot.obj");
  const Forms threaded(boot);
  REQUIRE(threaded.is_valid());
  CHECK(threaded.timings().concurrent_topology);
  CHECK(!GCP::Sequential_scope::is_active());
  {
    const GCP::Sequential_scope sequential;
    CHECK(GCP::Sequential_scope::is_active());
    // Another thread is not affected.
    CHECK(!std::async(std::launch::async, [] { return GCP::Sequential_scope::is_active(); }).get());
    const Forms alone(boot);
    CHECK(!alone.timings().concurrent_topology);
    CHECK(same_bits(alone, threaded, boot));
    const std::thread::id caller = std::this_thread::get_id();
    std::future<std::thread::id> task = GCP::internal::start_beside([] { return std::this_thread::get_id(); });
    CHECK(GCP::internal::is_deferred(task));
    CHECK(task.get() == caller);
  }
  CHECK(!GCP::Sequential_scope::is_active());
}

TEST_CASE("Per-face wedge and star-wedge match the smooth formulas", "[forms]")
{
  // Random triangles in space and constant forms omega(d) = <a, d>, tau(d) = <b, d>
  // with a, b in the plane of the triangle.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1., 1.);
  for(int trial = 0; trial < 200; ++trial)
  {
    GCP::internal::Indexed_mesh m;
    m.number_of_vertices = 3;
    m.number_of_faces = 1;
    m.number_of_edges = 3;
    for(int i = 0; i < 3; ++i)
      m.points.push_back({{uniform(random), uniform(random), uniform(random)}});
    m.face_vertex = {0, 1, 2};
    m.halfedge_edge = {0, 1, 2};
    m.halfedge_sign = {1, 1, -1};
    m.edge_vertices = {{{0, 1}}, {{1, 2}}, {{0, 2}}};
    const std::array<double, 3> e1 = GCP::internal::difference(m.points[1], m.points[0]);
    const std::array<double, 3> e2 = GCP::internal::difference(m.points[2], m.points[0]);
    std::array<double, 3> n = GCP::internal::cross(e1, e2);
    const double twice_area = std::sqrt(GCP::internal::dot(n, n));
    for(double& c : n) c /= twice_area;
    auto in_plane = [&]() {
      std::array<double, 3> v{{uniform(random), uniform(random), uniform(random)}};
      const double along = GCP::internal::dot(v, n);
      for(int i = 0; i < 3; ++i) v[i] -= along * n[i];
      return v;
    };
    const std::array<double, 3> a = in_plane(), b = in_plane();
    auto values = [&](const std::array<double, 3>& field) {
      std::array<double, 3> edge_values;
      for(int i = 0; i < 3; ++i)
        edge_values[i] = GCP::internal::dot(field, GCP::internal::difference(m.points[m.edge_vertices[i][1]],
                                                                             m.points[m.edge_vertices[i][0]]));
      return edge_values;
    };
    const std::array<double, 3> wa = values(a), wb = values(b);
    const double area = 0.5 * twice_area;
    const std::array<double, 3> axb = GCP::internal::cross(a, b);
    // The library's per-face wedge and Hodge star on this triangle:
    // ∫_T omega ∧ tau = area <n, a x b> (the per-face wedge of Gu & Yau, eq. 10),
    // ∫_T omega ∧ *tau = area <a, b> = 1/2 sum_i cot(theta_i) omega(d_i) tau(d_i).
    std::array<double, 3> along_a, along_b; // the values along the face's halfedges
    for(int i = 0; i < 3; ++i)
    {
      along_a[i] = m.halfedge_sign[i] * wa[m.halfedge_edge[i]];
      along_b[i] = m.halfedge_sign[i] * wb[m.halfedge_edge[i]];
    }
    const std::array<double, 3> c = GCP::internal::wedge_coefficients(along_a);
    const std::array<double, 3> c_swapped = GCP::internal::wedge_coefficients(along_b);
    const double wedge = (c[0] * along_b[0] + c[1] * along_b[1] + c[2] * along_b[2]) / 6.;
    const double swapped = (c_swapped[0] * along_a[0] + c_swapped[1] * along_a[1] + c_swapped[2] * along_a[2]) / 6.;
    CHECK_THAT(wedge, WithinAbs(area * GCP::internal::dot(n, axb), 1e-12));
    CHECK_THAT(swapped, WithinAbs(-area * GCP::internal::dot(n, axb), 1e-12));
    const std::vector<double> star = GCP::internal::hodge_star_1(m);
    double star_wedge = 0.;
    for(int e = 0; e < 3; ++e) star_wedge += star[e] * wa[e] * wb[e];
    CHECK_THAT(star_wedge, WithinAbs(area * GCP::internal::dot(a, b), 1e-9 * (1. + std::abs(area))));
  }
}

TEST_CASE("Mirror image sends tau to -conj(tau)", "[forms]")
{
  Surface_mesh sm;
  REQUIRE(GCP::make_twisted_elliptic_torus(3., 1.2, 0.6, 1, 96, 48, sm));
  // With the exact complex structure the period matrix does not depend on the
  // homology basis, so the mirror must give -conj(tau) to round-off; with the
  // Galerkin conjugate only up to its O(h^2) defect.
  GCP::Holomorphic_options exact;
  exact.exact_complex_structure = true;
  GCP::Holomorphic_one_forms<Surface_mesh> forms(sm, exact), galerkin(sm);
  REQUIRE(forms.is_valid());
  const Complex tau = forms.reduced_modulus();
  INFO("tau " << tau);
  REQUIRE(std::abs(tau.real()) > 0.05); // a real part the mirror can flip

  Surface_mesh mirror = sm;
  for(auto v : vertices(mirror))
  {
    const Point_3& p = mirror.point(v);
    mirror.point(v) = Point_3(-p.x(), p.y(), p.z());
  }
  CGAL::Polygon_mesh_processing::reverse_face_orientations(mirror);
  GCP::Holomorphic_one_forms<Surface_mesh> mirror_forms(mirror, exact), mirror_galerkin(mirror);
  REQUIRE(mirror_forms.is_valid());
  const Complex mirrored = mirror_forms.reduced_modulus();
  const Complex expected = GCP::internal::reduce_modulus(-std::conj(tau));
  INFO("mirrored " << mirrored << " expected " << expected);
  CHECK(std::abs(mirrored - expected) < 1e-8);
  const Complex galerkin_expected = GCP::internal::reduce_modulus(-std::conj(galerkin.reduced_modulus()));
  CHECK(std::abs(mirror_galerkin.reduced_modulus() - galerkin_expected) < 1e-2 * std::abs(tau));
}

TEST_CASE("Conformal map of the torus: angle error and seams", "[forms]")
{
  for(std::size_t n : {128, 256})
  {
    Surface_mesh sm;
    REQUIRE(GCP::make_torus_of_revolution(2., 1., n, n / 2, sm));
    GCP::Holomorphic_one_forms<Surface_mesh> forms(sm);
    REQUIRE(forms.is_valid());
    auto uv = sm.add_property_map<Surface_mesh::Halfedge_index, Point_2>("h:uv").first;
    GCP::Map_distortion d;
    REQUIRE(forms.integrate(Eigen::VectorXcd::Ones(1), uv, d) == GCP::Error_code::OK);
    INFO(num_faces(sm) << " faces: mean angle error " << d.angle_mean_deg << " deg");
    CHECK(d.angle_mean_deg <= (n == 128 ? 0.7 : 0.35));
    CHECK(d.flipped_faces == 0);
    CHECK(d.qc_mean < 1.05);
    // From 20,000 faces (here n = 256) two threads measure the distortion in
    // parts as the walk places the faces: whichever measured which part, the
    // sums are merged in the same order.
    GCP::Map_distortion again;
    REQUIRE(forms.integrate(Eigen::VectorXcd::Ones(1), uv, again) == GCP::Error_code::OK);
    CHECK(again.angle_mean_deg == d.angle_mean_deg);
    CHECK(again.angle_max_deg == d.angle_max_deg);
    CHECK(again.qc_mean == d.qc_mean);
    CHECK(again.log_area_scale_std == d.log_area_scale_std);

    // Genus 1: the map covers its period parallelogram (spanned by 1 and tau)
    // exactly once: no flipped face, and the signed areas of the images add up
    // to the parallelogram's area.
    double image_area = 0.;
    for(auto f : faces(sm))
    {
      const auto h = halfedge(f, sm);
      const Complex a(uv[h].x(), uv[h].y()), b(uv[next(h, sm)].x(), uv[next(h, sm)].y()),
                    c(uv[prev(h, sm)].x(), uv[prev(h, sm)].y());
      image_area += 0.5 * std::imag(std::conj(b - a) * (c - a));
    }
    CHECK_THAT(image_area, WithinAbs(forms.period_matrix()(0, 0).imag(), 1e-9));

    // Across a cut edge the two sides differ by a translation n + m tau
    // (periods of Phi_1: 1 on a, tau on b) with integers n, m; elsewhere they agree.
    auto cut = get(CGAL::dynamic_edge_property_t<bool>(), sm);
    forms.topology().cut_graph(cut);
    const Complex tau = forms.period_matrix()(0, 0);
    std::size_t seams = 0;
    for(auto e : edges(sm))
    {
      const auto h = halfedge(e, sm), o = opposite(h, sm);
      auto z = [&](Surface_mesh::Halfedge_index x) { return Complex(uv[x].x(), uv[x].y()); };
      const Complex t1 = z(h) - z(prev(o, sm)), t2 = z(prev(h, sm)) - z(o);
      CHECK(std::abs(t1 - t2) < 1e-9);
      const double m = t1.imag() / tau.imag();
      const double k = t1.real() - m * tau.real();
      CHECK(std::abs(m - std::round(m)) < 1e-8);
      CHECK(std::abs(k - std::round(k)) < 1e-8);
      if(!get(cut, e))
        CHECK(std::abs(t1) < 1e-9);
      else if(std::abs(t1) > 0.5)
        ++seams;
    }
    CHECK(seams > 0);
  }
}

TEST_CASE("Spheres and disks have no holomorphic form: a clear code", "[forms]")
{
  const Surface_mesh sphere = read_data("sphere.obj");
  GCP::Holomorphic_one_forms<Surface_mesh> none(sphere);
  CHECK(none.error_code() == GCP::Error_code::ERROR_NO_HOLOMORPHIC_FORMS);
  CHECK(!none.error_message().empty());
  CHECK(none.topology().is_valid());

  Surface_mesh disk;
  REQUIRE(GCP::make_planar_disk(1., 8, disk));
  GCP::Holomorphic_one_forms<Surface_mesh> disk_forms(disk);
  CHECK(disk_forms.error_code() == GCP::Error_code::ERROR_NO_HOLOMORPHIC_FORMS);
}

namespace {

// Relative error of the reduced modulus of a bordered mesh's double cover.
double bordered_modulus_error(const Surface_mesh& sm, double exact_modulus)
{
  GCP::Holomorphic_one_forms<Surface_mesh> forms(sm);
  REQUIRE(forms.is_valid());
  REQUIRE(forms.is_bordered());
  REQUIRE(forms.period_genus() == 1);
  const Complex exact = GCP::internal::reduce_modulus(Complex(0., exact_modulus));
  return std::abs(forms.reduced_modulus() - exact) / std::abs(exact);
}

// Every boundary edge of a bordered mesh maps to a horizontal segment under
// each symmetric basis form, and the forms are mirror-symmetric.
void check_horizontal_boundaries(const Surface_mesh& sm, std::size_t expected_loops)
{
  GCP::Holomorphic_one_forms<Surface_mesh> forms(sm);
  REQUIRE(forms.is_valid());
  const int g = forms.genus();
  const std::size_t b = forms.topology().number_of_boundary_loops();
  CHECK(b == expected_loops);
  CHECK(forms.period_genus() == 2 * g + int(b) - 1);
  REQUIRE(forms.number_of_forms() == std::size_t(2 * g + int(b) - 1));
  const GCP::Form_residuals& r = forms.residuals();
  CHECK(r.mirror_symmetry < 1e-10);
  CHECK(r.im_period_min_eigenvalue > 0.);
  CHECK(r.period_symmetry < 0.02);
  for(std::size_t k = 0; k < forms.number_of_forms(); ++k)
  {
    Eigen::VectorXcd c = Eigen::VectorXcd::Zero(Eigen::Index(forms.number_of_forms()));
    c[Eigen::Index(k)] = 1.;
    std::vector<GCP::Boundary_image> images;
    REQUIRE(forms.boundary_images(c, images) == GCP::Error_code::OK);
    REQUIRE(images.size() == b);
    for(const GCP::Boundary_image& image : images)
    {
      INFO("form " << k << ": vertical deviation " << image.vertical_deviation);
      CHECK(image.vertical_deviation < 1e-8);
      CHECK(image.image_length > 0.);
    }
  }
}

} // namespace

TEST_CASE("Planar annulus and open cylinder: modulus through the double cover", "[forms][bordered]")
{
  // Annulus 1 < |z| < 2: the double cover is a torus with tau = i log(2) / pi.
  const double s = std::log(2.) / 3.14159265358979323846;
  Surface_mesh coarse, fine;
  REQUIRE(GCP::make_planar_annulus(1., 2., 18, 72, coarse));
  REQUIRE(GCP::make_planar_annulus(1., 2., 36, 144, fine));
  const double e_coarse = bordered_modulus_error(coarse, s), e_fine = bordered_modulus_error(fine, s);
  INFO("annulus errors " << e_coarse << " (" << faces(coarse).size() << " faces), " << e_fine << " ("
                         << faces(fine).size() << " faces)");
  CHECK(e_fine <= 1e-3);
  CHECK(e_fine < e_coarse);

  // Open cylinder of radius 1 and height 2: modulus h / (2 pi rho), double cover tau = i h / (pi rho).
  const double t = 2. / 3.14159265358979323846;
  REQUIRE(GCP::make_open_cylinder(1., 2., 72, 24, coarse));
  REQUIRE(GCP::make_open_cylinder(1., 2., 144, 48, fine));
  const double c_coarse = bordered_modulus_error(coarse, t), c_fine = bordered_modulus_error(fine, t);
  INFO("cylinder errors " << c_coarse << ", " << c_fine);
  CHECK(c_fine <= 1e-3);
  CHECK(c_fine < c_coarse);
}

TEST_CASE("Double cover of the cases a naive gluing breaks on", "[forms][bordered]")
{
  // One ring of cells: every face has its three vertices on the boundary, and
  // every diagonal joins two boundary vertices through the interior. With
  // three cells around, both boundary loops have three edges.
  for(std::size_t around : {3, 24})
  {
    Surface_mesh sm;
    REQUIRE(GCP::make_planar_annulus(1., 2., 1, around, sm));
    GCP::Holomorphic_one_forms<Surface_mesh> forms(sm);
    REQUIRE(forms.is_valid());
    CHECK(forms.period_genus() == 1);
    CHECK(forms.residuals().im_period_min_eigenvalue > 0.);
    CHECK(forms.residuals().mirror_symmetry < 1e-10);
    std::vector<GCP::Boundary_image> images;
    REQUIRE(forms.boundary_images(Eigen::VectorXcd::Ones(1), images) == GCP::Error_code::OK);
    REQUIRE(images.size() == 2);
    CHECK(images[0].edges == around);
    for(const GCP::Boundary_image& image : images)
      CHECK(image.vertical_deviation < 1e-8);
  }
}

TEST_CASE("Bordered meshes: boundaries map to horizontal segments", "[forms][bordered]")
{
  SECTION("annulus") { Surface_mesh sm; REQUIRE(GCP::make_planar_annulus(1., 2., 8, 48, sm)); check_horizontal_boundaries(sm, 2); }
  SECTION("half-torus.obj") { check_horizontal_boundaries(read_data("half-torus.obj"), 2); }
  SECTION("chipped-torus.obj") { check_horizontal_boundaries(read_data("chipped-torus.obj"), 1); }
  SECTION("eight-hole.off") { check_horizontal_boundaries(read_data("eight-hole.off"), 1); }
  SECTION("generated torus with two punched holes")
  {
    Surface_mesh torus, punched;
    REQUIRE(GCP::make_torus_of_revolution(2., 1., 48, 24, torus));
    // Two seeds on opposite sides of the torus.
    const std::vector<Surface_mesh::Vertex_index> seeds{Surface_mesh::Vertex_index(0),
                                                        Surface_mesh::Vertex_index(24 * 24 + 12)};
    REQUIRE(GCP::punch_holes(torus, seeds, 0.2, punched).code == GCP::Error_code::OK);
    check_horizontal_boundaries(punched, 2);
  }
  SECTION("disk with two holes: a parallel slit domain")
  {
    Surface_mesh sm;
    REQUIRE(GCP::make_planar_disk(1., 24, sm));
    std::vector<Surface_mesh::Face_index> doomed;
    for(auto f : faces(sm))
    {
      Kernel::Vector_3 c(0., 0., 0.);
      for(auto v : vertices_around_face(halfedge(f, sm), sm))
        c = c + (sm.point(v) - CGAL::ORIGIN) / 3.;
      if(CGAL::square(c.x() - 0.45) + CGAL::square(c.y()) < 0.02 ||
         CGAL::square(c.x() + 0.4) + CGAL::square(c.y() - 0.2) < 0.015)
        doomed.push_back(f);
    }
    for(auto f : doomed)
      CGAL::Euler::remove_face(halfedge(f, sm), sm);
    sm.collect_garbage();
    check_horizontal_boundaries(sm, 3);
  }
}

TEST_CASE("Bordered mesh: Surface_mesh and Polyhedron_3 agree", "[forms][bordered]")
{
  const Surface_mesh sm = read_data("chipped-torus.obj");
  Polyhedron poly;
  REQUIRE(CGAL::IO::read_polygon_mesh(std::string(GCP_DATA_DIR) + "/chipped-torus.obj", poly));
  GCP::Holomorphic_one_forms<Surface_mesh> a(sm);
  GCP::Holomorphic_one_forms<Polyhedron> b(poly);
  REQUIRE(a.is_valid());
  REQUIRE(b.is_valid());
  CHECK(a.period_matrix() == b.period_matrix());
}

TEST_CASE("One-shot functions match the stateful class", "[forms]")
{
  const Surface_mesh sm = read_data("eight.off");
  GCP::Holomorphic_one_forms<Surface_mesh, GCP::LDLT_solver_traits> forms(sm);
  REQUIRE(forms.is_valid());
  const GCP::Global_conformal_map_result periods =
    GCP::compute_period_matrix(sm, CGAL::parameters::sparse_linear_solver(GCP::LDLT_solver_traits()));
  REQUIRE(periods.code == GCP::Error_code::OK);
  CHECK(periods.period_matrix == forms.period_matrix());

  Surface_mesh copy = sm;
  auto uv = copy.add_property_map<Surface_mesh::Halfedge_index, Point_2>("h:uv").first;
  const GCP::Global_conformal_map_result map = GCP::global_conformal_map(copy, uv);
  REQUIRE(map.code == GCP::Error_code::OK);
  CHECK((map.period_matrix - forms.period_matrix()).cwiseAbs().maxCoeff() < 1e-8);
  CHECK(map.distortion.angle_mean_deg > 0.);
  CHECK(map.distortion.angle_mean_deg < 20.);

  const GCP::Global_conformal_map_result refused = GCP::compute_period_matrix(read_data("sphere.obj"));
  CHECK(refused.code == GCP::Error_code::ERROR_NO_HOLOMORPHIC_FORMS);
}

// CGAL's convention: the mesh, then named parameters, the solver among them.
TEST_CASE("Named parameters second: the same topology and periods as the positional constructors", "[forms]")
{
  const Surface_mesh sm = read_data("eight.off");
  const auto points = get(CGAL::vertex_point, sm);
  const GCP::Surface_topology<Surface_mesh> topology(sm, CGAL::parameters::vertex_point_map(points));
  REQUIRE(topology.is_valid());
  CHECK(topology.genus() == 2);
  GCP::Holomorphic_one_forms<Surface_mesh, GCP::LDLT_solver_traits> positional(sm);
  GCP::Holomorphic_one_forms<Surface_mesh, GCP::LDLT_solver_traits> named(
    sm, CGAL::parameters::vertex_point_map(points).sparse_linear_solver(GCP::LDLT_solver_traits()));
  REQUIRE(positional.is_valid());
  REQUIRE(named.is_valid());
  CHECK(named.period_matrix() == positional.period_matrix());
}

TEST_CASE("Every option as a named parameter: the result of its options structure", "[forms][parameters]")
{
  const Surface_mesh sm = read_data("eight.off");
  const auto points = get(CGAL::vertex_point, sm);
  // The topology: a strategy and a base vertex given as a descriptor.
  const Surface_mesh::Vertex_index base = *std::next(vertices(sm).begin(), 100);
  GCP::Topology_options topology_options;
  topology_options.strategy = GCP::Tree_cotree_strategy::BREADTH_FIRST;
  topology_options.base_vertex = 100;
  const GCP::Surface_topology<Surface_mesh> by_struct(sm, topology_options);
  const GCP::Surface_topology<Surface_mesh> by_name(
    sm, GCP::parameters::tree_cotree_strategy(GCP::Tree_cotree_strategy::BREADTH_FIRST).base_vertex(base));
  const GCP::Surface_topology<Surface_mesh> by_default(sm);
  REQUIRE(by_struct.is_valid());
  REQUIRE(by_name.is_valid());
  REQUIRE(by_name.number_of_generators() == by_struct.number_of_generators());
  for(std::size_t k = 0; k < by_name.number_of_generators(); ++k)
    CHECK(by_name.generator(k) == by_struct.generator(k));
  CHECK(by_name.generator(0) != by_default.generator(0));
  const GCP::Surface_topology<Surface_mesh> foreign(
    sm, GCP::parameters::base_vertex(Surface_mesh::Vertex_index(num_vertices(sm) + 2)));
  CHECK(foreign.error_code() == GCP::Error_code::ERROR_WRONG_PARAMETER);
  CHECK(foreign.error_message().find("base vertex") != std::string::npos);

  // The forms: every option of Holomorphic_options, the solver, and CGAL's
  // own parameters, in either order, and a list started by CGAL::parameters.
  GCP::Holomorphic_options options;
  options.laplacian = GCP::Laplacian_discretization::INTRINSIC_DELAUNAY;
  options.exact_complex_structure = true;
  options.concurrent_topology = false;
  options.topology = topology_options;
  typedef GCP::Holomorphic_one_forms<Surface_mesh, GCP::LDLT_solver_traits> Forms;
  const Forms positional(sm, options);
  const Forms named(sm, GCP::parameters::laplacian(GCP::Laplacian_discretization::INTRINSIC_DELAUNAY)
                          .vertex_point_map(points)
                          .exact_complex_structure(true)
                          .concurrent_topology(false)
                          .sparse_linear_solver(GCP::LDLT_solver_traits())
                          .tree_cotree_strategy(GCP::Tree_cotree_strategy::BREADTH_FIRST)
                          .base_vertex(base));
  const Forms extended(sm, GCP::parameters::extend(CGAL::parameters::vertex_point_map(points))
                             .laplacian(GCP::Laplacian_discretization::INTRINSIC_DELAUNAY)
                             .exact_complex_structure(true)
                             .base_vertex(base)
                             .tree_cotree_strategy(GCP::Tree_cotree_strategy::BREADTH_FIRST));
  const Forms cotangent(sm);
  REQUIRE(positional.is_valid());
  REQUIRE(named.is_valid());
  REQUIRE(extended.is_valid());
  CHECK(named.laplacian() == GCP::Laplacian_discretization::INTRINSIC_DELAUNAY);
  CHECK(named.period_matrix() == positional.period_matrix());
  CHECK(extended.period_matrix() == positional.period_matrix());
  CHECK(cotangent.timings().concurrent_topology);
  CHECK_FALSE(Forms(sm, GCP::parameters::concurrent_topology(false)).timings().concurrent_topology);
  CHECK(cotangent.period_matrix() != positional.period_matrix());
  const GCP::Global_conformal_map_result one_shot = GCP::compute_period_matrix(
    sm, GCP::parameters::laplacian(GCP::Laplacian_discretization::INTRINSIC_DELAUNAY)
          .exact_complex_structure(true)
          .tree_cotree_strategy(GCP::Tree_cotree_strategy::BREADTH_FIRST)
          .base_vertex(base)
          .sparse_linear_solver(GCP::LDLT_solver_traits()));
  REQUIRE(one_shot.code == GCP::Error_code::OK);
  CHECK(one_shot.period_matrix == positional.period_matrix());

  // The atlas: its options by name, refused out of range as in the structure.
  const Eigen::VectorXcd first = Eigen::VectorXcd::Unit(2, 0);
  GCP::Atlas_options atlas_options;
  atlas_options.search_length = 0.5;
  atlas_options.search_doublings = 2;
  atlas_options.candidates_per_separator = 50;
  atlas_options.forms_to_try = 2;
  const auto atlas = cotangent.conformal_atlas(first, atlas_options);
  const auto named_atlas = cotangent.conformal_atlas(
    first, GCP::parameters::search_length(0.5).search_doublings(2).candidates_per_separator(50).forms_to_try(2));
  REQUIRE(atlas.code == GCP::Error_code::OK);
  REQUIRE(named_atlas.code == GCP::Error_code::OK);
  CHECK(named_atlas.search.forms_tried == atlas.search.forms_tried);
  CHECK(named_atlas.search.pairs_tried == atlas.search.pairs_tried);
  CHECK(named_atlas.map.points == atlas.map.points);
  CHECK(cotangent.conformal_atlas(first, GCP::parameters::search_doublings(11)).code ==
        GCP::Error_code::ERROR_WRONG_PARAMETER);
  CHECK(cotangent.conformal_atlas(first, GCP::parameters::forms_to_try(std::size_t(0))).code ==
        GCP::Error_code::ERROR_WRONG_PARAMETER);
}

TEST_CASE("The most uniform form is no worse than every basis form", "[forms][uniformity]")
{
  for(const char* name : {"eight.off", "double-torus.obj", "chipped-torus.obj"})
  {
    SECTION(name)
    {
      const Surface_mesh sm = read_data(name);
      GCP::Holomorphic_one_forms<Surface_mesh> forms(sm);
      REQUIRE(forms.is_valid());
      const Eigen::Index n = Eigen::Index(forms.number_of_forms());
      const auto non_uniformity = [&](const Eigen::VectorXcd& c) {
        double value = std::numeric_limits<double>::quiet_NaN();
        REQUIRE(forms.non_uniformity(c, value) == GCP::Error_code::OK);
        return value;
      };
      double best_basis = std::numeric_limits<double>::infinity();
      for(Eigen::Index k = 0; k < n; ++k)
      {
        Eigen::VectorXcd e = Eigen::VectorXcd::Zero(n);
        e[k] = 1.;
        best_basis = std::min(best_basis, non_uniformity(e));
        // Invariant under phi -> lambda phi.
        CHECK_THAT(non_uniformity(Complex(0.3, -2.) * e), WithinAbs(non_uniformity(e), 1e-9));
      }
      const Eigen::VectorXcd optimal = forms.most_uniform_form();
      CHECK_THAT(optimal.norm(), WithinAbs(1., 1e-12));
      INFO("best basis " << best_basis << ", optimum " << non_uniformity(optimal));
      CHECK(non_uniformity(optimal) <= best_basis);
    }
  }
}
