// ThreadSanitizer driver (issue 23, item 4): two Holomorphic_one_forms built
// on two std::threads at once must give the bits of one after the other.
//
//   two_threads DATA_DIR [ROUNDS]
//
// Sequential reference: eight.off then double-torus.obj, each with its period
// matrix, residuals and the UV corners of the first form. Then ROUNDS rounds
// of three cases, each compared bitwise with the reference:
//   A: eight on one thread and double-torus on another, at once;
//   B: eight on two threads at once, both from the same const mesh;
//   C: as A, each thread also integrating its first form on its own mesh copy;
//   D: eight's conformal atlas with a search too short for any form, whose
//      attempts after the given form's near steps run on two threads: the
//      same message and counts as under a Sequential_scope.
// Exit status 0 when every comparison holds, 1 otherwise.
#include <CGAL/Global_conformal_parameterization/Holomorphic_one_forms.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace GCP = CGAL::Global_conformal_parameterization;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_2 Point_2;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
// The default solver: Eigen's LDLT when built without CGAL_GCP_HAS_CHOLMOD, as
// scripts/test.sh does (CHOLMOD and its OpenMP runtime are not instrumented
// for ThreadSanitizer, whose reports inside them are false).
typedef GCP::Holomorphic_one_forms<Mesh> Forms;

struct Result
{
  bool valid = false;
  Eigen::MatrixXcd periods;
  double closedness = 0, conjugate = 0;
  std::vector<Point_2> uv; // the corners of the first form's map
  bool concurrent_topology = false, concurrent_assembly = false; // the pipeline's own second threads
};

Mesh read(const std::string& path)
{
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(path, mesh))
  {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    std::exit(2);
  }
  return mesh;
}

void integrate_into(const Forms& forms, Mesh& mesh, Result& r)
{
  Eigen::VectorXcd first = Eigen::VectorXcd::Zero(Eigen::Index(forms.number_of_forms()));
  first[0] = 1.;
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, Point_2>("h:tsan_uv").first;
  forms.integrate(first, uv);
  r.uv.clear();
  for(Mesh::Halfedge_index h : halfedges(mesh))
    r.uv.push_back(uv[h]);
  mesh.remove_property_map(uv);
}

Result compute(const Mesh& mesh, Mesh* copy_to_integrate)
{
  Forms forms(mesh);
  Result r;
  r.valid = forms.is_valid();
  r.concurrent_topology = forms.timings().concurrent_topology;
  r.concurrent_assembly = forms.timings().concurrent_assembly;
  if(!r.valid)
    return r;
  r.periods = forms.period_matrix();
  r.closedness = forms.residuals().closedness;
  r.conjugate = forms.residuals().conjugate;
  if(copy_to_integrate != nullptr)
    integrate_into(forms, *copy_to_integrate, r);
  return r;
}

bool same(const Result& a, const Result& b, bool with_uv)
{
  if(!a.valid || !b.valid || a.periods.rows() != b.periods.rows() || a.periods.cols() != b.periods.cols())
    return false;
  for(Eigen::Index i = 0; i < a.periods.size(); ++i) // bitwise, not ==: -0 and +0 differ
    if(std::memcmp(&a.periods.data()[i], &b.periods.data()[i], sizeof(std::complex<double>)) != 0)
      return false;
  if(std::memcmp(&a.closedness, &b.closedness, sizeof(double)) != 0 ||
     std::memcmp(&a.conjugate, &b.conjugate, sizeof(double)) != 0)
    return false;
  if(with_uv)
  {
    if(a.uv.size() != b.uv.size())
      return false;
    for(std::size_t i = 0; i < a.uv.size(); ++i)
      if(std::memcmp(&a.uv[i], &b.uv[i], sizeof(Point_2)) != 0)
        return false;
  }
  return true;
}

// Computes `x` and `y` on two threads at once (each also integrating its
// first form into a copy of its mesh when `with_uv`) and compares each with
// its reference, bit for bit.
bool at_once(const Mesh& x, const Result& x_reference, const Mesh& y, const Result& y_reference, bool with_uv)
{
  Result a, b;
  Mesh x_copy = x, y_copy = y;
  std::thread first([&] { a = compute(x, with_uv ? &x_copy : nullptr); });
  std::thread second([&] { b = compute(y, with_uv ? &y_copy : nullptr); });
  first.join();
  second.join();
  return same(a, x_reference, with_uv) && same(b, y_reference, with_uv);
}

// What an atlas search that fails on every form tried reports.
std::string atlas_failure(const Forms& forms)
{
  GCP::Atlas_options short_search;
  short_search.search_length = 1e-6;
  short_search.forms_to_try = 4;
  const auto atlas = forms.conformal_atlas(forms.most_uniform_form(), short_search);
  return atlas.message + " / " + std::to_string(atlas.search.forms_tried) + " forms, " +
         std::to_string(atlas.search.saddle_connections) + " saddle connections, " +
         std::to_string(atlas.search.separator_pairs) + " pairs";
}

int main(int argc, char** argv)
{
  if(argc < 2)
  {
    std::fprintf(stderr, "usage: two_threads DATA_DIR [ROUNDS]\n");
    return 2;
  }
  const std::string dir = argv[1];
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 2;
  const Mesh eight = read(dir + "/eight.off"), dtorus = read(dir + "/double-torus.obj");

  // The reference, one after the other on the main thread.
  Mesh eight_copy = eight, dtorus_copy = dtorus;
  const Result eight_ref = compute(eight, &eight_copy), dtorus_ref = compute(dtorus, &dtorus_copy);
  if(!eight_ref.valid || !dtorus_ref.valid)
  {
    std::fprintf(stderr, "reference invalid\n");
    return 1;
  }
  std::printf("reference: eight %ldx%ld periods, double-torus %ldx%ld periods, %zu and %zu UV corners\n",
              long(eight_ref.periods.rows()), long(eight_ref.periods.cols()), long(dtorus_ref.periods.rows()),
              long(dtorus_ref.periods.cols()), eight_ref.uv.size(), dtorus_ref.uv.size());
  std::printf("pipeline threads: eight topology %d assembly %d, double-torus topology %d assembly %d\n",
              int(eight_ref.concurrent_topology), int(eight_ref.concurrent_assembly),
              int(dtorus_ref.concurrent_topology), int(dtorus_ref.concurrent_assembly));

  int failures = 0;
  auto check = [&](int round, const char* name, bool ok) {
    failures += ok ? 0 : 1;
    std::printf("round %d %s: %s\n", round, name, ok ? "same bits" : "DIFFERENT");
  };
  for(int round = 0; round < rounds; ++round)
  {
    check(round, "A (eight | double-torus)", at_once(eight, eight_ref, dtorus, dtorus_ref, false));
    check(round, "B (eight | eight, same mesh)", at_once(eight, eight_ref, eight, eight_ref, false));
    check(round, "C (with integrate)", at_once(eight, eight_ref, dtorus, dtorus_ref, true));
  }
  {
    const Forms forms(eight);
    std::string alone;
    {
      const GCP::Sequential_scope one_thread;
      alone = atlas_failure(forms);
    }
    std::printf("atlas, one thread: %s\n", alone.c_str());
    for(int round = 0; round < rounds; ++round)
      check(round, "D (the atlas's attempts two at a time)", atlas_failure(forms) == alone);
  }
  std::printf("%d failure(s)\n", failures);
  return failures == 0 ? 0 : 1;
}
