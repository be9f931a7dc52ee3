// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Python module global_conformal: NumPy arrays in, NumPy arrays and plain
// Python values out. Each function builds a CGAL::Surface_mesh from the
// arrays (or from a file read with the package's reader), runs the C++
// pipeline with the GIL released, and copies the results once into new
// arrays; no CGAL type crosses into Python. One translation unit, so that
// the CGAL and Eigen headers are parsed once.

#include <CGAL/global_conformal_parameterization.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace py = pybind11;
namespace GCP = CGAL::Global_conformal_parameterization;

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef Kernel::Point_2 Point_2;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef std::array<std::size_t, 3> Triangle;

// The exception type and the error-code enumeration, created once at import
// and kept for the life of the process (a module is never unloaded).
PyObject* error_type = nullptr;
PyObject* error_code_enum = nullptr;

// Raises global_conformal.Error for a failed call of the library: its code as
// an ErrorCode (an IntEnum: the number and the name) and the library's message.
[[noreturn]] void raise_error(GCP::Error_code code, const std::string& message)
{
  const std::string text = std::string(GCP::get_error_message(code)) + (message.empty() ? "" : ": " + message);
  py::object error = py::reinterpret_borrow<py::object>(error_type)(text);
  error.attr("code") = py::reinterpret_borrow<py::object>(error_code_enum)(int(code));
  error.attr("message") = message;
  PyErr_SetObject(error_type, error.ptr());
  throw py::error_already_set();
}

// The enumerator's name of an Error_code (nullptr past the last one). A
// switch, so that the compiler warns (-Wswitch) when the enumeration grows.
const char* error_code_name(GCP::Error_code code)
{
#define GCP_ERROR_CODE_NAME(name) case GCP::Error_code::name: return #name;
  switch(code)
  {
    GCP_ERROR_CODE_NAME(OK) GCP_ERROR_CODE_NAME(ERROR_EMPTY_MESH) GCP_ERROR_CODE_NAME(ERROR_NON_TRIANGLE_FACE)
    GCP_ERROR_CODE_NAME(ERROR_INVALID_VERTEX_INDEX) GCP_ERROR_CODE_NAME(ERROR_NON_FINITE_COORDINATE)
    GCP_ERROR_CODE_NAME(ERROR_DEGENERATE_FACE) GCP_ERROR_CODE_NAME(ERROR_NON_MANIFOLD_EDGE)
    GCP_ERROR_CODE_NAME(ERROR_NON_MANIFOLD_VERTEX) GCP_ERROR_CODE_NAME(ERROR_INCONSISTENT_ORIENTATION)
    GCP_ERROR_CODE_NAME(ERROR_NON_ORIENTABLE) GCP_ERROR_CODE_NAME(ERROR_DISCONNECTED)
    GCP_ERROR_CODE_NAME(ERROR_NO_HOLOMORPHIC_FORMS) GCP_ERROR_CODE_NAME(ERROR_CANNOT_SOLVE_LINEAR_SYSTEM)
    GCP_ERROR_CODE_NAME(ERROR_TOPOLOGY_CHECK_FAILED) GCP_ERROR_CODE_NAME(ERROR_WRONG_PARAMETER)
    GCP_ERROR_CODE_NAME(ERROR_ATLAS_FAILED) GCP_ERROR_CODE_NAME(ERROR_FILE_NOT_FOUND)
    GCP_ERROR_CODE_NAME(ERROR_FILE_NOT_READABLE) GCP_ERROR_CODE_NAME(ERROR_UNKNOWN_FILE_FORMAT)
    GCP_ERROR_CODE_NAME(ERROR_EMPTY_FILE) GCP_ERROR_CODE_NAME(ERROR_UNSUPPORTED_FILE_FEATURE)
    GCP_ERROR_CODE_NAME(ERROR_MALFORMED_FILE) GCP_ERROR_CODE_NAME(ERROR_MAP_NOT_BIJECTIVE)
    GCP_ERROR_CODE_NAME(ERROR_COORDINATE_OUT_OF_RANGE) GCP_ERROR_CODE_NAME(ERROR_FOLDED_MAP)
    GCP_ERROR_CODE_NAME(ERROR_WRONG_NUMBER_OF_COEFFICIENTS) GCP_ERROR_CODE_NAME(ERROR_INVALID_COEFFICIENTS)
  }
#undef GCP_ERROR_CODE_NAME
  return nullptr;
}

// Milliseconds since `start`, as the library's Stage_timings count them.
double elapsed_ms(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// An array's shape as Python writes it, "(4, 2)" or "(6,)", for the messages.
std::string shape_of(const py::array& a)
{
  std::ostringstream out;
  out << "(";
  for(py::ssize_t k = 0; k < a.ndim(); ++k)
    out << (k ? ", " : "") << a.shape(k);
  out << (a.ndim() == 1 ? ",)" : ")");
  return out.str();
}

// Checks that `object` is a C-contiguous NumPy array of shape (rows, 3).
py::array checked_array(const py::handle& object, const char* name, const char* dtype)
{
  if(!py::isinstance<py::array>(object))
    throw py::type_error(std::string(name) + " must be a NumPy array of shape (rows, 3) and dtype " + dtype + ", not " +
                         std::string(py::str(py::type::handle_of(object).attr("__name__"))) +
                         " (convert it with numpy.asarray)");
  py::array a = py::reinterpret_borrow<py::array>(object);
  if(a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error(std::string(name) + " must have shape (rows, 3), not " + shape_of(a));
  if(!(a.flags() & py::array::c_style))
    throw py::value_error(std::string(name) + " must be C-contiguous (use numpy.ascontiguousarray(" + name + "))");
  return a;
}

// The triangles of F, an integer array of any width, each index checked against the n rows of V.
template <class Index>
std::vector<Triangle> read_triangles(const py::array& F, std::size_t n)
{
  const Index* data = static_cast<const Index*>(F.data());
  const std::size_t m = std::size_t(F.shape(0));
  std::vector<Triangle> triangles(m);
  for(std::size_t f = 0; f < m; ++f)
    for(std::size_t k = 0; k < 3; ++k)
    {
      const Index i = data[3 * f + k];
      if(i < Index(0) || std::uint64_t(i) >= n)
        throw py::value_error("F[" + std::to_string(f) + ", " + std::to_string(k) + "] = " + std::to_string(i) +
                              " is not a row of V, which has " + std::to_string(n) + " rows");
      triangles[f][k] = std::size_t(i);
    }
  return triangles;
}

// A triangle soup: the input of every function.
struct Soup
{
  std::vector<Point_3> points;
  std::vector<Triangle> triangles;
};

// V and F checked and converted: the errors of the arrays themselves are
// Python's TypeError and ValueError; the library judges the surface.
Soup soup_from_arrays(const py::handle& V, const py::handle& F)
{
  const py::array v = checked_array(V, "V", "float64");
  if(!v.dtype().is(py::dtype::of<double>()))
    throw py::type_error("V must have dtype float64, not " + std::string(py::str(v.dtype())));
  const py::array f = checked_array(F, "F", "int32 or int64");
  Soup soup;
  const std::size_t n = std::size_t(v.shape(0));
  const double* xyz = static_cast<const double*>(v.data());
  soup.points.reserve(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    const double* p = xyz + 3 * i;
    if(!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      std::ostringstream out;
      out << "V[" << i << "] = (" << p[0] << ", " << p[1] << ", " << p[2] << ") is not finite";
      throw py::value_error(out.str());
    }
    soup.points.emplace_back(p[0], p[1], p[2]);
  }
  const char kind = f.dtype().kind();
  const py::ssize_t width = f.dtype().itemsize();
  if(kind == 'i' && width == 4) soup.triangles = read_triangles<std::int32_t>(f, n);
  else if(kind == 'i' && width == 8) soup.triangles = read_triangles<std::int64_t>(f, n);
  else if(kind == 'u' && width == 4) soup.triangles = read_triangles<std::uint32_t>(f, n);
  else if(kind == 'u' && width == 8) soup.triangles = read_triangles<std::uint64_t>(f, n);
  else
    throw py::type_error("F must have an integer dtype of 32 or 64 bits, not " + std::string(py::str(f.dtype())));
  return soup;
}

// The soup of a mesh file: read_polygon_soup_file() and prepare_polygon_soup()
// (polygons triangulated, unused points left out, optionally repaired), as gcparam does.
Soup soup_from_file(const std::string& path, bool repair)
{
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  std::vector<GCP::Prepared_soup<Point_3> > soups;
  GCP::File_read_report read;
  GCP::Soup_preparation_report prepared;
  {
    py::gil_scoped_release release;
    read = GCP::read_polygon_soup_file(path, points, polygons);
    if(read.is_valid())
    {
      GCP::Soup_preparation_options options;
      options.repair = repair;
      if(repair)
        options.components = GCP::Component_selection::LARGEST;
      prepared = GCP::prepare_polygon_soup(points, polygons, soups, options);
    }
  }
  if(!read.is_valid())
    raise_error(read.code, read.message);
  if(!prepared.is_valid())
    raise_error(prepared.code, prepared.message);
  return Soup{std::move(soups.front().points), std::move(soups.front().triangles)};
}

// The soup of the two first arguments of every function: (V, F) arrays, or a
// path (str or os.PathLike) and None. A soup from arrays is validated here;
// one from a file was validated by prepare_polygon_soup().
Soup input_soup(const py::handle& V, const py::handle& F)
{
  if(py::isinstance<py::str>(V) || py::hasattr(V, "__fspath__"))
  {
    if(!F.is_none())
      throw py::type_error("give either a file path alone or the arrays V and F");
    return soup_from_file(py::str(py::module_::import("os").attr("fspath")(V)), false);
  }
  if(F.is_none())
    throw py::type_error("F is missing: give the arrays V and F, or a file path alone");
  Soup soup = soup_from_arrays(V, F);
  GCP::Validation_report report;
  {
    py::gil_scoped_release release;
    report = GCP::validate_polygon_soup(soup.points, soup.triangles);
  }
  if(!report.is_valid())
    raise_error(report.code, report.message);
  return soup;
}

// The Surface_mesh of a valid soup: vertex i is point i, face f triangle f,
// so the library's descriptors are the rows of V and F.
void build_mesh(const Soup& soup, Mesh& mesh)
{
  mesh.reserve(Mesh::size_type(soup.points.size()), Mesh::size_type(3 * soup.triangles.size() / 2 + 3),
               Mesh::size_type(soup.triangles.size()));
  for(const Point_3& p : soup.points)
    mesh.add_vertex(p);
  for(const Triangle& t : soup.triangles)
    mesh.add_face(Mesh::Vertex_index(Mesh::size_type(t[0])), Mesh::Vertex_index(Mesh::size_type(t[1])),
                  Mesh::Vertex_index(Mesh::size_type(t[2])));
}

// The mesh of the two first arguments and the time spent reading, checking and building it.
struct Input
{
  Mesh mesh;
  std::vector<Triangle> triangles; // the rows of F, to order each face's corners as F does
  double input_ms = 0.;
};

std::unique_ptr<Input> load(const py::handle& V, const py::handle& F)
{
  const auto start = std::chrono::steady_clock::now();
  auto input = std::make_unique<Input>();
  Soup soup = input_soup(V, F);
  {
    py::gil_scoped_release release;
    build_mesh(soup, input->mesh);
  }
  input->triangles = std::move(soup.triangles);
  input->input_ms = elapsed_ms(start);
  return input;
}

// New arrays: the one copy of each result.
template <class Matrix>
py::array_t<typename Matrix::Scalar> matrix_array(const Matrix& matrix)
{
  py::array_t<typename Matrix::Scalar> a(std::vector<py::ssize_t>{matrix.rows(), matrix.cols()});
  auto out = a.template mutable_unchecked<2>();
  for(Eigen::Index i = 0; i < matrix.rows(); ++i)
    for(Eigen::Index j = 0; j < matrix.cols(); ++j)
      out(i, j) = matrix(i, j);
  return a;
}

template <class Value>
py::array_t<Value> vector_array(const std::vector<Value>& values)
{
  py::array_t<Value> a(py::ssize_t(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

// A writable property map from the edges to column j of an E x k matrix:
// the library writes its per-edge results straight into it.
template <class Matrix>
auto edge_column_map(Matrix& matrix, Eigen::Index j)
{
  typedef typename Matrix::Scalar Scalar;
  return boost::make_function_property_map<Mesh::Edge_index, Scalar&>(
    [&matrix, j](Mesh::Edge_index e) -> Scalar& { return matrix(Eigen::Index(e), j); });
}

// The vertices of each edge, in the direction of halfedge(e): the direction
// in which the library integrates a one-form along e.
py::array_t<std::int64_t> edge_array(const Mesh& mesh)
{
  py::array_t<std::int64_t> a(std::vector<py::ssize_t>{py::ssize_t(mesh.number_of_edges()), 2});
  auto out = a.mutable_unchecked<2>();
  for(Mesh::Edge_index e : mesh.edges())
  {
    const Mesh::Halfedge_index h = mesh.halfedge(e);
    out(py::ssize_t(e), 0) = std::int64_t(mesh.source(h));
    out(py::ssize_t(e), 1) = std::int64_t(mesh.target(h));
  }
  return a;
}

// The (faces, 3, 2) array of per-corner UVs: [f, k] is the image of the
// corner of face f at vertex triangles[f][k], the target of a halfedge of f.
py::array_t<double> corner_uv_array(const Mesh& mesh, const std::vector<Triangle>& triangles,
                                    const Mesh::Property_map<Mesh::Halfedge_index, Point_2>& uv)
{
  py::array_t<double> a(std::vector<py::ssize_t>{py::ssize_t(triangles.size()), 3, 2});
  auto out = a.mutable_unchecked<3>();
  for(Mesh::Face_index f : mesh.faces())
    for(Mesh::Halfedge_index h : mesh.halfedges_around_face(mesh.halfedge(f)))
    {
      const Triangle& t = triangles[std::size_t(f)];
      const py::ssize_t k = std::size_t(mesh.target(h)) == t[0] ? 0 : std::size_t(mesh.target(h)) == t[1] ? 1 : 2;
      out(py::ssize_t(f), k, 0) = uv[h].x();
      out(py::ssize_t(f), k, 1) = uv[h].y();
    }
  return a;
}

// The structs of the library as dicts, their members' names as keys.
py::dict distortion_dict(const GCP::Map_distortion& d)
{
  py::dict out;
  out["angle_mean_deg"] = d.angle_mean_deg;
  out["angle_max_deg"] = d.angle_max_deg;
  out["qc_mean"] = d.qc_mean;
  out["qc_max"] = d.qc_max;
  out["area_scale_min"] = d.area_scale_min;
  out["area_scale_max"] = d.area_scale_max;
  out["log_area_scale_std"] = d.log_area_scale_std;
  out["flipped_faces"] = d.flipped_faces;
  return out;
}

// The stages' times, with the input's (arrays or file to mesh) and the call's total.
py::dict timings_dict(const GCP::Stage_timings& t, double input_ms, std::chrono::steady_clock::time_point start)
{
  py::dict out;
  out["input_ms"] = input_ms;
  out["validation_ms"] = t.validation_ms;
  out["topology_ms"] = t.topology_ms;
  out["homology_ms"] = t.homology_ms;
  out["assembly_ms"] = t.assembly_ms;
  out["factorization_ms"] = t.factorization_ms;
  out["solves_ms"] = t.solves_ms;
  out["periods_ms"] = t.periods_ms;
  out["concurrent_topology"] = t.concurrent_topology;
  out["total_ms"] = elapsed_ms(start);
  return out;
}

// The solver named by the `solver` argument.
enum class Solver { DEFAULT, LDLT, CHOLMOD };

Solver parse_solver(const std::string& name)
{
  if(name == "default") return Solver::DEFAULT;
  if(name == "ldlt") return Solver::LDLT;
#if defined(CGAL_GCP_HAS_CHOLMOD)
  if(name == "cholmod") return Solver::CHOLMOD;
#else
  if(name == "cholmod")
    throw py::value_error("this build of global_conformal has no CHOLMOD: use solver='default' or 'ldlt'");
#endif
  throw py::value_error("solver must be 'default', 'ldlt' or 'cholmod', not '" + name + "'");
}

// Calls `run` with an object of the solver's traits. With CHOLMOD, 'default'
// and 'cholmod' are the same type, so each pipeline is compiled twice at most.
template <class Run>
auto with_solver(Solver solver, Run&& run)
{
#if defined(CGAL_GCP_HAS_CHOLMOD)
  if(solver == Solver::CHOLMOD) return run(GCP::Cholmod_solver_traits());
#endif
  if(solver == Solver::LDLT) return run(GCP::LDLT_solver_traits());
  return run(GCP::Default_solver_traits());
}

// The coefficients argument: None, or a sequence of number_of_forms() complex numbers.
bool read_coefficients(const py::object& object, Eigen::VectorXcd& coefficients)
{
  if(object.is_none())
    return false;
  const auto a = py::array_t<std::complex<double>, py::array::c_style | py::array::forcecast>::ensure(object);
  if(!a || a.ndim() != 1)
    throw py::type_error("coefficients must be None or a one-dimensional sequence of complex numbers");
  coefficients.resize(Eigen::Index(a.size()));
  for(py::ssize_t j = 0; j < a.size(); ++j)
    coefficients[Eigen::Index(j)] = a.data()[j];
  return true;
}

// ---------------------------------------------------------------- functions
// The module's functions; their documentation is their docstring, below.

void validate(const py::object& V, const py::object& F)
{
  input_soup(V, F);
}

py::tuple read_mesh(const py::object& path, bool repair)
{
  const Soup soup = soup_from_file(py::str(py::module_::import("os").attr("fspath")(path)), repair);
  py::array_t<double> V(std::vector<py::ssize_t>{py::ssize_t(soup.points.size()), 3});
  auto v = V.mutable_unchecked<2>();
  for(std::size_t i = 0; i < soup.points.size(); ++i)
    for(py::ssize_t k = 0; k < 3; ++k)
      v(py::ssize_t(i), k) = soup.points[i][int(k)];
  py::array_t<std::int64_t> F(std::vector<py::ssize_t>{py::ssize_t(soup.triangles.size()), 3});
  auto f = F.mutable_unchecked<2>();
  for(std::size_t t = 0; t < soup.triangles.size(); ++t)
    for(py::ssize_t k = 0; k < 3; ++k)
      f(py::ssize_t(t), k) = std::int64_t(soup.triangles[t][std::size_t(k)]);
  return py::make_tuple(V, F);
}

// A vertex loop as an array: the source of each halfedge.
py::array_t<std::int64_t> vertex_loop(const Mesh& mesh, const std::vector<Mesh::Halfedge_index>& loop)
{
  std::vector<std::int64_t> vertices;
  vertices.reserve(loop.size());
  for(Mesh::Halfedge_index h : loop)
    vertices.push_back(std::int64_t(mesh.source(h)));
  return vector_array(vertices);
}

py::dict topology(const py::object& V, const py::object& F)
{
  const auto start = std::chrono::steady_clock::now();
  const std::unique_ptr<Input> input = load(V, F);
  const Mesh& mesh = input->mesh;
  std::unique_ptr<GCP::Surface_topology<Mesh> > topo;
  Eigen::Matrix<char, Eigen::Dynamic, 1> cut = Eigen::Matrix<char, Eigen::Dynamic, 1>::Zero(mesh.number_of_edges());
  {
    py::gil_scoped_release release;
    topo = std::make_unique<GCP::Surface_topology<Mesh> >(mesh);
    topo->cut_graph(edge_column_map(cut, 0));
  }
  if(!topo->is_valid())
    raise_error(topo->error_code(), topo->error_message());

  py::dict out;
  out["genus"] = topo->genus();
  out["euler_characteristic"] = topo->euler_characteristic();
  out["number_of_vertices"] = topo->number_of_vertices();
  out["number_of_edges"] = topo->number_of_edges();
  out["number_of_faces"] = topo->number_of_faces();
  // Boundary loops, each from a border halfedge not seen yet, along next().
  py::list loops;
  std::vector<char> seen(mesh.number_of_halfedges(), 0);
  for(Mesh::Halfedge_index h : mesh.halfedges())
  {
    if(!mesh.is_border(h) || seen[std::size_t(h)])
      continue;
    std::vector<Mesh::Halfedge_index> loop;
    for(Mesh::Halfedge_index b = h; !seen[std::size_t(b)]; b = mesh.next(b))
    {
      seen[std::size_t(b)] = 1;
      loop.push_back(b);
    }
    loops.append(vertex_loop(mesh, loop));
  }
  out["boundary_loops"] = loops;
  py::list generators;
  std::vector<double> lengths;
  for(std::size_t k = 0; k < topo->number_of_generators(); ++k)
  {
    generators.append(vertex_loop(mesh, topo->generator(k)));
    lengths.push_back(topo->generator_length(k));
  }
  out["generators"] = generators;
  out["generator_lengths"] = vector_array(lengths);
  out["intersection_form"] = matrix_array(Eigen::Matrix<std::int64_t, Eigen::Dynamic, Eigen::Dynamic>(
    topo->intersection_form().cast<std::int64_t>()));
  out["canonical_cycles"] = matrix_array(Eigen::Matrix<std::int64_t, Eigen::Dynamic, Eigen::Dynamic>(
    topo->canonical_cycles().cast<std::int64_t>()));
  const py::array_t<std::int64_t> edges = edge_array(mesh);
  std::vector<std::int64_t> cut_edges;
  for(Eigen::Index e = 0; e < cut.size(); ++e)
    if(cut[e])
      cut_edges.push_back(std::int64_t(e));
  out["edges"] = edges;
  out["cut_edges"] = vector_array(cut_edges);
  out["timings"] = timings_dict(topo->timings(), input->input_ms, start);
  return out;
}

// The coefficients of basis form j of n.
Eigen::VectorXcd unit_vector(std::size_t n, std::size_t j)
{
  Eigen::VectorXcd e = Eigen::VectorXcd::Zero(Eigen::Index(n));
  e[Eigen::Index(j)] = 1.;
  return e;
}

py::dict holomorphic_forms(const py::object& V, const py::object& F, const std::string& solver_name,
                           bool exact_complex_structure)
{
  const auto start = std::chrono::steady_clock::now();
  const Solver solver = parse_solver(solver_name);
  const std::unique_ptr<Input> input = load(V, F);
  const Mesh& mesh = input->mesh;
  return with_solver(solver, [&](const auto& traits) {
    typedef GCP::Holomorphic_one_forms<Mesh, std::decay_t<decltype(traits)> > Forms;
    std::unique_ptr<Forms> forms;
    const Eigen::Index E = Eigen::Index(mesh.number_of_edges());
    Eigen::MatrixXd harmonic, conjugate_forms;
    Eigen::MatrixXcd holomorphic;
    {
      py::gil_scoped_release release;
      GCP::Holomorphic_options options;
      options.exact_complex_structure = exact_complex_structure;
      forms = std::make_unique<Forms>(mesh, options, traits);
      if(forms->is_valid())
      {
        const std::size_t n = forms->number_of_forms();
        holomorphic.resize(E, Eigen::Index(n));
        for(std::size_t j = 0; j < n; ++j)
          forms->holomorphic_form(unit_vector(n, j), edge_column_map(holomorphic, Eigen::Index(j)));
        // Closed: the 2g harmonic forms, and their conjugates *w_i = sum_j L_ji w_j.
        // Bordered: the real parts of the symmetric forms, whose imaginary parts are their conjugates.
        const Eigen::Index k = forms->is_bordered() ? Eigen::Index(n) : forms->harmonic_gram().rows();
        harmonic.resize(E, k);
        for(Eigen::Index j = 0; j < k; ++j)
          forms->harmonic_form(std::size_t(j), edge_column_map(harmonic, j));
        conjugate_forms = forms->is_bordered() ? Eigen::MatrixXd(holomorphic.imag())
                                               : Eigen::MatrixXd(harmonic * forms->conjugate());
      }
    }
    if(!forms->is_valid())
      raise_error(forms->error_code(), forms->error_message());

    py::dict out;
    out["genus"] = forms->genus();
    out["bordered"] = forms->is_bordered();
    out["period_genus"] = forms->period_genus();
    out["number_of_forms"] = forms->number_of_forms();
    out["edges"] = edge_array(mesh);
    out["harmonic"] = matrix_array(harmonic);
    out["conjugate_forms"] = matrix_array(conjugate_forms);
    out["holomorphic"] = matrix_array(holomorphic);
    out["gram"] = matrix_array(forms->harmonic_gram());
    out["wedge"] = matrix_array(forms->wedge_matrix());
    out["conjugate"] = matrix_array(forms->conjugate());
    out["period_matrix"] = matrix_array(forms->period_matrix());
    const std::complex<double> tau = forms->reduced_modulus();
    out["tau"] = std::isnan(tau.real()) ? py::object(py::none()) : py::object(py::cast(tau));
    out["lattice_minima"] = forms->period_genus() <= 6 ? py::object(vector_array(forms->lattice_minima(8)))
                                                       : py::object(py::none());
    const GCP::Form_residuals& r = forms->residuals();
    py::dict residuals;
    residuals["closedness"] = r.closedness;
    residuals["coclosedness"] = r.coclosedness;
    residuals["intersection_form"] = r.intersection_form;
    residuals["gram_symmetry"] = r.gram_symmetry;
    residuals["conjugate"] = r.conjugate;
    residuals["period_symmetry"] = r.period_symmetry;
    residuals["im_period_min_eigenvalue"] = r.im_period_min_eigenvalue;
    residuals["mirror_symmetry"] = r.mirror_symmetry;
    out["residuals"] = residuals;
    out["timings"] = timings_dict(forms->timings(), input->input_ms, start);
    return out;
  });
}

py::dict conformal_map(const py::object& V, const py::object& F, const py::object& coefficients_object,
                       const std::string& solver_name)
{
  const auto start = std::chrono::steady_clock::now();
  const Solver solver = parse_solver(solver_name);
  Eigen::VectorXcd coefficients;
  const bool given = read_coefficients(coefficients_object, coefficients);
  const std::unique_ptr<Input> input = load(V, F);
  Mesh& mesh = input->mesh;
  return with_solver(solver, [&](const auto& traits) {
    typedef GCP::Holomorphic_one_forms<Mesh, std::decay_t<decltype(traits)> > Forms;
    std::unique_ptr<Forms> forms;
    auto uv = mesh.add_property_map<Mesh::Halfedge_index, Point_2>("h:uv").first;
    GCP::Map_distortion distortion;
    std::vector<typename Forms::Zero_point> zeros;
    double non_uniformity = 0.;
    GCP::Error_code code = GCP::Error_code::OK;
    std::string message;
    {
      py::gil_scoped_release release;
      forms = std::make_unique<Forms>(mesh, GCP::Holomorphic_options(), traits);
      code = forms->error_code();
      message = forms->error_message();
      if(code == GCP::Error_code::OK)
      {
        if(!given)
          coefficients = forms->most_uniform_form();
        code = forms->integrate(coefficients, uv, distortion);
        if(code == GCP::Error_code::OK)
          code = forms->zeros(coefficients, zeros);
        if(code == GCP::Error_code::OK)
          code = forms->non_uniformity(coefficients, non_uniformity);
        if(code == GCP::Error_code::ERROR_WRONG_NUMBER_OF_COEFFICIENTS)
          message = std::to_string(coefficients.size()) + " coefficients given, the mesh has " +
                    std::to_string(forms->number_of_forms()) + " basis forms";
      }
    }
    if(code != GCP::Error_code::OK)
      raise_error(code, message);

    py::dict out;
    out["uv"] = corner_uv_array(mesh, input->triangles, uv);
    out["coefficients"] = vector_array(std::vector<std::complex<double> >(coefficients.data(),
                                                                          coefficients.data() + coefficients.size()));
    out["distortion"] = distortion_dict(distortion);
    out["non_uniformity"] = non_uniformity;
    std::vector<std::int64_t> zero_vertices, multiplicities;
    for(const auto& z : zeros)
    {
      zero_vertices.push_back(std::int64_t(z.vertex));
      multiplicities.push_back(z.multiplicity);
    }
    out["zeros"] = vector_array(zero_vertices);
    out["zero_multiplicities"] = vector_array(multiplicities);
    out["genus"] = forms->genus();
    out["bordered"] = forms->is_bordered();
    out["timings"] = timings_dict(forms->timings(), input->input_ms, start);
    return out;
  });
}

// What map_to_sphere and map_to_disk both return.
py::dict genus_zero_dict(const GCP::Genus_zero_map_result& r)
{
  py::dict out;
  out["method"] = GCP::genus_zero_method_name(r.method);
  out["distortion"] = distortion_dict(r.distortion);
  out["collapsed_faces"] = r.collapsed_faces;
  out["angle_optimized"] = r.angle_optimized;
  out["optimization_steps"] = r.optimization_steps;
  out["conformal_energy_before"] = r.conformal_energy_before;
  out["conformal_energy"] = r.conformal_energy;
  out["normalization_residual"] = r.normalization_residual;
  out["warning"] = r.message;
  return out;
}

py::dict map_to_sphere(const py::object& V, const py::object& F, const std::string& solver_name)
{
  const auto start = std::chrono::steady_clock::now();
  const Solver solver = parse_solver(solver_name);
  const std::unique_ptr<Input> input = load(V, F);
  Mesh& mesh = input->mesh;
  auto sphere = mesh.add_property_map<Mesh::Vertex_index, Point_3>("v:sphere").first;
  const GCP::Genus_zero_map_result result = with_solver(solver, [&](const auto& traits) {
    py::gil_scoped_release release;
    return GCP::conformal_map_to_sphere(mesh, sphere, GCP::Genus_zero_map_options(),
                                        CGAL::parameters::sparse_linear_solver(traits));
  });
  if(result.code != GCP::Error_code::OK)
    raise_error(result.code, result.message);
  py::dict out = genus_zero_dict(result);
  py::array_t<double> points(std::vector<py::ssize_t>{py::ssize_t(mesh.number_of_vertices()), 3});
  auto p = points.mutable_unchecked<2>();
  for(Mesh::Vertex_index v : mesh.vertices())
    for(py::ssize_t k = 0; k < 3; ++k)
      p(py::ssize_t(v), k) = sphere[v][int(k)];
  out["points"] = points;
  out["total_ms"] = elapsed_ms(start);
  return out;
}

py::dict map_to_disk(const py::object& V, const py::object& F, std::int64_t centre, const std::string& solver_name)
{
  const auto start = std::chrono::steady_clock::now();
  const Solver solver = parse_solver(solver_name);
  const std::unique_ptr<Input> input = load(V, F);
  Mesh& mesh = input->mesh;
  if(centre < -1 || centre >= std::int64_t(mesh.number_of_vertices()))
    throw py::value_error("centre must be -1 (chosen by the library) or a row of V, not " + std::to_string(centre));
  const Mesh::Vertex_index c = centre < 0 ? Mesh::null_vertex() : Mesh::Vertex_index(Mesh::size_type(centre));
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, Point_2>("h:uv").first;
  const GCP::Genus_zero_map_result result = with_solver(solver, [&](const auto& traits) {
    py::gil_scoped_release release;
    return GCP::conformal_map_to_disk(mesh, c, uv, GCP::Genus_zero_map_options(),
                                      CGAL::parameters::sparse_linear_solver(traits));
  });
  if(result.code != GCP::Error_code::OK)
    raise_error(result.code, result.message);
  py::dict out = genus_zero_dict(result);
  out["uv"] = corner_uv_array(mesh, input->triangles, uv);
  out["centre_image"] = result.centre_image;
  out["total_ms"] = elapsed_ms(start);
  return out;
}

// gcparam's names of the Separator_shapes (--atlas-separators).
GCP::Separator_shapes parse_separator_shapes(const std::string& name)
{
  if(name == "both")
    return GCP::Separator_shapes::STRAIGHT_THEN_BENT;
  if(name == "straight")
    return GCP::Separator_shapes::STRAIGHT_ONLY;
  if(name == "bent")
    return GCP::Separator_shapes::BENT_ONLY;
  raise_error(GCP::Error_code::ERROR_WRONG_PARAMETER,
              "separators must be 'both', 'straight' or 'bent', not '" + name + "'");
}

py::dict conformal_atlas(const py::object& V, const py::object& F, const py::object& coefficients_object,
                         const std::string& solver_name, double search_length, std::size_t forms_to_try,
                         const std::string& separator_shapes)
{
  const auto start = std::chrono::steady_clock::now();
  const Solver solver = parse_solver(solver_name);
  const GCP::Separator_shapes shapes = parse_separator_shapes(separator_shapes);
  Eigen::VectorXcd coefficients;
  const bool given = read_coefficients(coefficients_object, coefficients);
  const std::unique_ptr<Input> input = load(V, F);
  const Mesh& mesh = input->mesh;
  return with_solver(solver, [&](const auto& traits) {
    typedef GCP::Holomorphic_one_forms<Mesh, std::decay_t<decltype(traits)> > Forms;
    std::unique_ptr<Forms> forms;
    GCP::Conformal_atlas<Mesh> atlas;
    {
      py::gil_scoped_release release;
      forms = std::make_unique<Forms>(mesh, GCP::Holomorphic_options(), traits);
      if(forms->is_valid())
      {
        GCP::Atlas_options options;
        options.search_length = search_length;
        options.forms_to_try = forms_to_try;
        options.separator_shapes = shapes;
        atlas = forms->conformal_atlas(given ? coefficients : forms->most_uniform_form(), options);
      }
    }
    if(!forms->is_valid())
      raise_error(forms->error_code(), forms->error_message());
    if(atlas.code != GCP::Error_code::OK)
      raise_error(atlas.code, atlas.message);

    const GCP::Branched_map<Mesh>& map = atlas.map;
    const py::ssize_t T = py::ssize_t(map.triangles.size());
    py::array_t<double> points(std::vector<py::ssize_t>{py::ssize_t(map.points.size()), 3});
    auto p = points.mutable_unchecked<2>();
    for(std::size_t i = 0; i < map.points.size(); ++i)
      for(py::ssize_t k = 0; k < 3; ++k)
        p(py::ssize_t(i), k) = map.points[i][std::size_t(k)];
    py::array_t<std::int64_t> triangles(std::vector<py::ssize_t>{T, 3});
    py::array_t<double> corner_uv(std::vector<py::ssize_t>{T, 3, 2});
    py::array_t<std::int64_t> faces(std::vector<py::ssize_t>{T});
    py::array_t<std::int64_t> charts(std::vector<py::ssize_t>{T});
    auto t_out = triangles.mutable_unchecked<2>();
    auto uv_out = corner_uv.mutable_unchecked<3>();
    auto f_out = faces.mutable_unchecked<1>();
    auto c_out = charts.mutable_unchecked<1>();
    for(py::ssize_t t = 0; t < T; ++t)
    {
      for(py::ssize_t k = 0; k < 3; ++k)
      {
        t_out(t, k) = std::int64_t(map.triangles[std::size_t(t)][std::size_t(k)]);
        uv_out(t, k, 0) = map.corner_uv[std::size_t(t)][std::size_t(k)].real();
        uv_out(t, k, 1) = map.corner_uv[std::size_t(t)][std::size_t(k)].imag();
      }
      f_out(t) = std::int64_t(map.triangle_faces[std::size_t(t)]);
      c_out(t) = map.triangle_charts[std::size_t(t)];
    }
    py::list chart_list;
    for(const GCP::Atlas_chart& c : atlas.charts)
    {
      py::dict d;
      d["faces"] = c.faces;
      d["boundary_loops"] = c.boundary_loops;
      d["flat_area"] = c.flat_area;
      d["covering"] = c.covering;
      d["flipped_faces"] = c.flipped_faces;
      d["intersection_number"] = c.intersection_number;
      d["closure_residual"] = c.closure_residual;
      d["origin"] = c.domain.origin;
      d["first_side"] = c.domain.first_side;
      d["second_side"] = c.domain.second_side;
      chart_list.append(d);
    }
    py::list separators;
    for(const GCP::Handle_separator& s : atlas.separators)
    {
      py::dict d;
      d["first_zero"] = s.first_zero;
      d["second_zero"] = s.second_zero;
      d["vertices"] = vector_array(std::vector<std::int64_t>(s.vertices.begin(), s.vertices.end()));
      d["segment"] = s.segment;
      d["legs"] = vector_array(s.legs);
      separators.append(d);
    }
    py::dict out;
    out["points"] = points;
    out["input_vertices"] = map.input_vertices.size();
    out["triangles"] = triangles;
    out["triangle_faces"] = faces;
    out["triangle_charts"] = charts;
    out["corner_uv"] = corner_uv;
    out["charts"] = chart_list;
    out["separators"] = separators;
    out["transition_residual"] = atlas.transition_residual;
    out["distortion"] = distortion_dict(map.distortion);
    out["coefficients"] = vector_array(std::vector<std::complex<double> >(
      atlas.coefficients.data(), atlas.coefficients.data() + atlas.coefficients.size()));
    out["forms_tried"] = atlas.search.forms_tried;
    out["timings"] = timings_dict(forms->timings(), input->input_ms, start);
    return out;
  });
}

} // namespace

PYBIND11_MODULE(global_conformal, m)
{
  m.doc() = "Gu and Yau's global conformal parameterization of triangle meshes (the C++ package "
            "Global_conformal_parameterization): topology, holomorphic one-forms, period matrix, conformal maps, "
            "genus-0 sphere and disk maps, and the conformal atlas.\n\n"
            "Every function takes a mesh as V, an (n, 3) float64 array of vertex positions, and F, an (m, 3) "
            "int32 or int64 array of counterclockwise triangles (rows of V), both C-contiguous; or as the path of "
            "an OFF, OBJ, PLY, STL or GOCAD file alone, read and triangulated as gcparam does (see read_mesh). "
            "Results are NumPy arrays and plain Python values. Problems of the arrays raise TypeError or "
            "ValueError; problems of the surface (non-manifold, non-orientable, degenerate, wrong topology...) "
            "raise global_conformal.Error with the library's ErrorCode. The computations release the GIL.";
  m.attr("__version__") = CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_VERSION_STR;
#if defined(CGAL_GCP_HAS_CHOLMOD)
  m.attr("has_cholmod") = true;
#else
  m.attr("has_cholmod") = false;
#endif

  // ErrorCode: an IntEnum with the names and values of GCP::Error_code.
  py::list names;
  for(int code = 0; error_code_name(GCP::Error_code(code)) != nullptr; ++code)
    names.append(py::make_tuple(error_code_name(GCP::Error_code(code)), code));
  py::object enum_class = py::module_::import("enum").attr("IntEnum")("ErrorCode", names, py::arg("module") = m.attr("__name__"));
  enum_class.attr("__doc__") = "The library's Error_code: the code of a global_conformal.Error (int(code) is the C++ "
                               "value, code.name its enumerator).";
  m.attr("ErrorCode") = enum_class;
  error_code_enum = enum_class.release().ptr();

  error_type = PyErr_NewExceptionWithDoc(
    "global_conformal.Error",
    "A call of the library failed on its input: an invalid surface, a file that cannot be read, the wrong topology "
    "for the function, coefficients of the wrong number. Attributes: code (an ErrorCode), message (the library's "
    "details, naming the offending element); str(error) is the code's description and the message.",
    PyExc_RuntimeError, nullptr);
  m.attr("Error") = py::handle(error_type);

  m.def("read_mesh", &read_mesh, py::arg("path"), py::arg("repair") = false,
        "read_mesh(path, repair=False) -> (V, F)\n\n"
        "Reads an OFF, OBJ, PLY, STL or GOCAD file with the package's reader (read_polygon_soup_file), "
        "triangulates its polygons and leaves out the points no face uses (prepare_polygon_soup), and validates "
        "it. With repair=True, also merges, orients, splits non-manifold elements, removes degenerate and needle "
        "faces and keeps the largest component (gcparam --repair). Returns V, an (n, 3) float64 array, and F, an "
        "(m, 3) int64 array. Raises Error (ERROR_FILE_NOT_FOUND, ERROR_MALFORMED_FILE, the validation's code...).");
  m.def("validate", &validate, py::arg("V"), py::arg("F") = py::none(),
        "validate(V, F) -> None\n\n"
        "Checks a mesh (arrays, or a file path alone) as every function does: raises TypeError or ValueError for "
        "arrays of the wrong dtype, shape or layout, out-of-range indices or non-finite coordinates, and Error "
        "with the library's code for an invalid surface (empty, non-manifold edge or vertex, non-orientable, "
        "inconsistently oriented, degenerate face, out-of-range coordinates, disconnected). Returns None when the "
        "mesh is valid.");
  m.def("topology", &topology, py::arg("V"), py::arg("F") = py::none(),
        "topology(V, F) -> dict\n\n"
        "The exact topology (Surface_topology): 'genus', 'euler_characteristic', 'number_of_vertices', "
        "'number_of_edges', 'number_of_faces'; 'boundary_loops', a list of vertex-index arrays; 'generators', "
        "the 2g (closed) or 2g + b - 1 (bordered) homology generators as closed vertex loops (arrays of vertex "
        "indices), with 'generator_lengths'; 'intersection_form', the exact integer matrix of the cocycles "
        "(closed meshes; empty otherwise), and 'canonical_cycles' (column m: canonical cycle a_1..a_g, b_1..b_g "
        "on the generators); 'edges', the (E, 2) vertices of each edge, and 'cut_edges', the indices into "
        "'edges' of the cut graph that opens the surface into a disk; 'timings' in milliseconds.");
  m.def("holomorphic_forms", &holomorphic_forms, py::arg("V"), py::arg("F") = py::none(),
        py::arg("solver") = "default", py::arg("exact_complex_structure") = false,
        "holomorphic_forms(V, F, solver='default', exact_complex_structure=False) -> dict\n\n"
        "The harmonic and holomorphic one-forms (Holomorphic_one_forms). A form is one value per edge of "
        "'edges' ((E, 2) vertex pairs), its integral from the first vertex to the second. 'harmonic' (E, k) "
        "float64: closed meshes, the 2g harmonic forms dual to the generators; bordered ones, the real parts of "
        "the symmetric forms of the double cover; 'conjugate_forms' (E, k): their conjugates; 'holomorphic' "
        "(E, number_of_forms) complex128: the normalized basis forms. 'gram', 'wedge', 'conjugate' (the matrix "
        "Lambda), 'period_matrix' (complex, period_genus x period_genus), 'tau' (the reduced modulus when "
        "period_genus is 1, else None), 'lattice_minima' (None above period genus 6), 'residuals' (a dict), "
        "'genus', 'bordered', 'period_genus', 'number_of_forms', 'timings'. solver: 'default' (CHOLMOD when "
        "built with it, else Eigen's LDLT), 'ldlt' or 'cholmod'. Raises Error with ERROR_NO_HOLOMORPHIC_FORMS on "
        "a sphere or a disk (see map_to_sphere and map_to_disk).");
  m.def("conformal_map", &conformal_map, py::arg("V"), py::arg("F") = py::none(), py::arg("coefficients") = py::none(),
        py::arg("solver") = "default",
        "conformal_map(V, F, coefficients=None, solver='default') -> dict\n\n"
        "The map of the holomorphic form sum_j c_j Phi_j integrated over the surface cut open: 'uv', an (m, 3, 2) "
        "float64 array, uv[f, k] the image of the corner of face f at vertex F[f, k] (the two sides of a cut "
        "differ by a period). coefficients: number_of_forms complex numbers, or None for the most uniform form; "
        "the ones used are returned as 'coefficients'. Also 'distortion' (a dict: angle errors, quasi-conformal "
        "ratio, area scales, flipped faces), 'non_uniformity' (of the conformal factor), 'zeros' (vertex indices) "
        "and 'zero_multiplicities', 'genus', 'bordered', 'timings'. Raises Error with "
        "ERROR_WRONG_NUMBER_OF_COEFFICIENTS or ERROR_INVALID_COEFFICIENTS for bad coefficients.");
  m.def("map_to_sphere", &map_to_sphere, py::arg("V"), py::arg("F") = py::none(), py::arg("solver") = "default",
        "map_to_sphere(V, F, solver='default') -> dict\n\n"
        "The one-to-one conformal map of a closed genus-0 surface to the unit sphere "
        "(conformal_map_to_sphere), centred: 'points', an (n, 3) array, one point of the sphere per vertex; "
        "'method', 'distortion', 'collapsed_faces', 'angle_optimized', 'optimization_steps', "
        "'conformal_energy_before', 'conformal_energy', 'normalization_residual', 'warning', 'total_ms'. Raises "
        "Error with ERROR_WRONG_PARAMETER for another topology, ERROR_MAP_NOT_BIJECTIVE when no one-to-one map "
        "was found.");
  m.def("map_to_disk", &map_to_disk, py::arg("V"), py::arg("F") = py::none(), py::arg("centre") = -1,
        py::arg("solver") = "default",
        "map_to_disk(V, F, centre=-1, solver='default') -> dict\n\n"
        "The one-to-one conformal map of a topological disk onto the unit disk (conformal_map_to_disk), vertex "
        "`centre` sent to 0 (-1: chosen by the library): 'uv', (m, 3, 2) per-corner points as in conformal_map, "
        "'centre_image', and the entries of map_to_sphere but 'points'. Raises Error with ERROR_WRONG_PARAMETER "
        "for another topology or a centre on the boundary.");
  m.def("conformal_atlas", &conformal_atlas, py::arg("V"), py::arg("F") = py::none(),
        py::arg("coefficients") = py::none(), py::arg("solver") = "default", py::arg("search_length") = 1.,
        py::arg("forms_to_try") = 20, py::arg("separators") = "both",
        "conformal_atlas(V, F, coefficients=None, solver='default', search_length=1.0, forms_to_try=20, "
        "separators='both') -> dict\n\n"
        "The conformal atlas of a closed surface (Holomorphic_one_forms::conformal_atlas): genus 1 in its period "
        "parallelogram, genus g >= 2 cut along g - 1 handle separators into g charts. It lives on a refinement "
        "of the mesh: 'points' (N, 3), whose first 'input_vertices' rows are V; 'triangles' (T, 3); "
        "'triangle_faces', the face of F each lies in; 'triangle_charts'; 'corner_uv' (T, 3, 2), each corner's "
        "coordinates in its chart. 'charts', one dict per chart ('faces', 'covering' (1 when it covers its "
        "parallelogram once), 'flipped_faces', 'flat_area', 'boundary_loops', 'intersection_number', "
        "'closure_residual', and the parallelogram 'origin', 'first_side', 'second_side'); 'separators', one dict "
        "per separator ('first_zero', 'second_zero', 'vertices', 'segment', and 'legs', the straight pieces of "
        "its image: one for a pair of saddle connections, more for a bent pair); 'transition_residual'; "
        "'distortion'; 'coefficients' of the form used (the most uniform one when None); 'forms_tried'; "
        "'timings'. search_length, forms_to_try and separators ('both': straight ones, then bent ones where "
        "those fail; 'straight'; 'bent') are the Atlas_options, as gcparam's --atlas-separators. Raises Error with "
        "ERROR_WRONG_PARAMETER on a bordered mesh, ERROR_ATLAS_FAILED when no atlas was found.");
}
