// gcparam: global conformal parameterization of a triangle mesh of any genus.
//
//   gcparam INPUT [--report FILE.json] [--uv FILE.obj] [--form K | --form 're,im,...' | --form optimal]
//           [--atlas] [--atlas-forms N] [--atlas-search-length L] [--atlas-separators both|straight|bent]
//           [--geometry-image N PREFIX] [--auto-holes MAX]
//           [--render FILE.png] [--render-uv FILE.png] [--picture-size PIXELS]
//           [--repair] [--merge-points TOL] [--needle-ratio R] [--components largest|all]
//           [--solver auto|ldlt|cg|cholmod|amg] [--laplacian cotangent|intrinsic-delaunay] [--exact-complex-structure]
//           [--angle-optimization when-needed|always] [--max-memory SIZE] [--verbose]
//
// Reads an OFF, OBJ, PLY, STL or GOCAD file (GCP::read_polygon_soup_file),
// triangulates its polygons and leaves out the points no face uses
// (GCP::prepare_polygon_soup), validates it, computes its exact topology, the
// holomorphic one-forms (of the mesh when closed, the mirror-symmetric ones
// of its double cover when bordered), the period matrix and a conformal map:
// the map of the chosen form, branched at its zeros (the faces holding a zero
// are split there, so that no face folds; the OBJ of --uv holds the refined
// triangles).
// --repair orients the faces, splits non-manifold edges and vertices,
// removes degenerate and needle faces and keeps the largest component;
// --merge-points merges points closer than TOL first; --components all maps
// every component on its own (output files and report entries per component).
// A closed genus-0 mesh is mapped to the unit sphere and a topological disk to
// the unit disk instead (the report's "method" says which), one-to-one or not
// at all (exit 1); --angle-optimization always also minimizes the angle
// distortion of a linear map that does not fold. Options that do not apply
// to the topology are named in one line and under "ignored_options".
// --solver auto, the default, takes amg for a closed mesh of genus 1 of at
// least a million faces or of genus 2 of at least 4 million where hypre is
// built, cholmod (or ldlt) otherwise.
// --solver amg solves with conjugate gradients preconditioned by hypre's
// algebraic multigrid (Hypre_amg_solver_traits; the report's "amg" gives the
// iterations and residuals), where the build found hypre; started with
// `mpirun -np N gcparam ... --solver amg`, the solves are distributed over
// the N ranks (rank 0 runs the rest and writes the outputs).
// --laplacian intrinsic-delaunay solves the harmonic forms of a closed mesh
// with the Laplacian of its intrinsic Delaunay triangulation (no negative
// weight; closer to the mesh's own conformal structure on obtuse meshes).
// --atlas cuts a closed mesh into one parallelogram chart per handle (the UVs
// of --uv are then the charts', one OBJ group per chart, on the triangles
// refined at the zeros and along the handle separators); --geometry-image
// resamples every chart on an N x N grid and writes PREFIX_chartK_positions.pfm,
// _normals.pfm, _mask.pfm and the rebuilt mesh PREFIX_chartK.off. Both use
// the most uniform form unless --form is given; --atlas-forms,
// --atlas-search-length and --atlas-separators set the search's budget and
// the shapes of separators it considers (Atlas_options). --auto-holes punches up to MAX
// small holes where the map shrinks most, while that makes it more uniform
// (Gu & Yau, section 6.2), and maps the punched mesh. --render draws the mesh
// with a checkerboard from its UVs (a sphere map from longitude and latitude),
// zeros in red; --render-uv draws the UV layout, charts coloured.
// The output files begin with comment lines that say how their mesh was
// made from the input (what was triangulated, left out or repaired).
// --max-memory refuses (exit 1) an input whose file size, or whose numbers of
// points and triangles once read, imply more memory than SIZE (default: half
// the physical memory).
// Exit status: 0 on success, 1 on invalid input or no result, 2 on a
// malformed command line, 3 when a file cannot be read or written.

#include <CGAL/global_conformal_parameterization.h>
#include <CGAL/Global_conformal_parameterization/IO/write_png.h>
#include <CGAL/Global_conformal_parameterization/draw_parameterization.h>
#include <CGAL/Global_conformal_parameterization/geometry_image.h>
#if defined(CGAL_GCP_HAS_HYPRE)
#include <CGAL/Global_conformal_parameterization/Hypre_amg_solver_traits.h>
#endif

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "gcparam_input.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstring>
#include <fstream>
#include <optional>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace GCP = CGAL::Global_conformal_parameterization;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_2 Point_2;
typedef Kernel::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;

namespace {

namespace Exit = gcparam::Exit;

struct Options
{
  gcparam::Input_options input;
  std::string mesh_comment; // the comment lines the output files begin with
  std::string report, uv, form = "1", solver = "auto", laplacian = "cotangent";
  bool exact_complex_structure = false, verbose = false, atlas = false;
  int auto_holes = 0;
  std::string render, render_uv;
  int picture_size = 1024;
  std::size_t geometry_image_size = 0;
  std::string geometry_image_prefix;
  GCP::Angle_optimization angle_optimization = GCP::Angle_optimization::WHEN_NEEDED;
  // The options given that apply only to surfaces with holomorphic forms, and only to genus 0.
  std::vector<std::string> holomorphic_form_options, genus_zero_options;
  GCP::Atlas_options atlas_options;
};

template <class Matrix>
nlohmann::json to_json(const Matrix& a)
{
  nlohmann::json rows = nlohmann::json::array();
  for(Eigen::Index i = 0; i < a.rows(); ++i)
  {
    nlohmann::json row = nlohmann::json::array();
    for(Eigen::Index j = 0; j < a.cols(); ++j)
      row.push_back(a(i, j));
    rows.push_back(row);
  }
  return rows;
}

// A whole string read as a finite number, or as an integer, in C syntax.
bool parse_finite(const std::string& text, double& value)
{
  const char* first = text.data();
  const char* last = first + text.size();
  const std::from_chars_result r = std::from_chars(first, last, value);
  return !text.empty() && r.ec == std::errc() && r.ptr == last && std::isfinite(value);
}

bool parse_integer(const std::string& text, long long& value)
{
  const char* first = text.data();
  const char* last = first + text.size();
  const std::from_chars_result r = std::from_chars(first, last, value);
  return !text.empty() && r.ec == std::errc() && r.ptr == last;
}

// The text of --form: "optimal", "K" (form K, 1-based), or "re,im,re,im,..."
// (finite, not all zero). Returns the coefficients' values, empty for the first
// two; false with `error` set if the text is none of these.
bool parse_form_text(const std::string& text, std::vector<double>& values, std::string& error)
{
  values.clear();
  long long k = 0;
  if(text == "optimal" || (parse_integer(text, k) && k >= 1))
    return true;
  std::stringstream in(text);
  bool nonzero = false;
  for(std::string item; std::getline(in, item, ',');)
  {
    double v = 0.;
    if(!parse_finite(item, v))
    {
      error = "--form: '" + item + "' is not a finite number; --form takes K (a positive integer), "
              "'re,im,...' (finite numbers) or optimal";
      return false;
    }
    nonzero = nonzero || v != 0.;
    values.push_back(v);
  }
  if(values.empty() || values.size() % 2 != 0 || text.back() == ',')
  {
    error = "--form needs K (a positive integer), optimal, or an even count of comma-separated numbers (re,im per basis form)";
    return false;
  }
  if(!nonzero)
  {
    error = "--form: the coefficients are all zero, which is no form";
    return false;
  }
  return true;
}

// The complex coefficients of the chosen form on the basis of `count` forms,
// from a --form text that parse_form_text() accepted.
bool parse_form(const std::string& text, int count, Eigen::VectorXcd& coefficients, std::string& error)
{
  coefficients = Eigen::VectorXcd::Zero(count);
  std::vector<double> values;
  parse_form_text(text, values, error);
  if(values.empty())
  {
    long long k = 0;
    parse_integer(text, k);
    if(k > count)
    {
      error = "--form K needs 1 <= K <= " + std::to_string(count) + " (the number of basis forms)";
      return false;
    }
    coefficients[k - 1] = 1.;
    return true;
  }
  if(values.size() != 2 * std::size_t(count))
  {
    error = "--form needs " + std::to_string(2 * count) + " comma-separated numbers (re,im per basis form)";
    return false;
  }
  for(int j = 0; j < count; ++j)
    coefficients[j] = std::complex<double>(values[2 * j], values[2 * j + 1]);
  return true;
}

// A file that cannot be written: main() reports it and exits with Exit::io.
struct Output_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

std::ofstream open_output(const std::string& path)
{
  std::ofstream out(path);
  if(!out)
    throw Output_error("cannot write " + path + ": " + std::strerror(errno));
  out.precision(17);
  return out;
}

// Closing flushes the buffer: a full disk is only seen here.
void close_output(std::ofstream& out, const std::string& path)
{
  out.close();
  if(out.fail())
    throw Output_error("cannot write " + path + ": " + std::strerror(errno));
}

typedef Mesh::Property_map<halfedge_descriptor, Point_2> UV_map;
typedef Mesh::Property_map<Mesh::Face_index, int> Chart_map;

double elapsed_ms(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The report's timings_ms object (created empty if absent).
nlohmann::json& report_timings(nlohmann::json& report)
{
  nlohmann::json& timings = report["timings_ms"];
  if(!timings.is_object())
    timings = nlohmann::json::object();
  return timings;
}

// Runs `output` (the writing of files or pictures, returning false on
// failure) and adds its wall clock to the report's timings_ms.file_output,
// which timings_ms.total leaves out.
template <class Output>
bool timed_output(nlohmann::json& report, Output output)
{
  const auto start = std::chrono::steady_clock::now();
  const bool written = output();
  nlohmann::json& timings = report_timings(report);
  timings["file_output"] = timings.value("file_output", 0.) + elapsed_ms(start);
  return written;
}

// The comment lines that say how the mesh was made from the input, unless
// --auto-holes has replaced it by a punched copy.
void write_mesh_comment(std::ostream& out, const Options& options)
{
  out << options.mesh_comment;
  if(options.auto_holes > 0)
    out << "# --auto-holes punched holes into this mesh (see the report's topology_modification):"
           " the input points and faces above are those of the mesh before\n";
}

// The OBJ file of --uv: one `vt` per corner, and a group per chart if
// `charts` is given. Throws Output_error if it cannot be written.
void write_uv_obj(const Options& options, const Mesh& mesh, const UV_map& uv, const Chart_map* charts = nullptr)
{
  std::ofstream out = open_output(options.uv);
  write_mesh_comment(out, options);
  const bool written = charts ? GCP::write_textured_obj(out, mesh, uv, CGAL::parameters::face_patch_map(*charts))
                               : GCP::write_textured_obj(out, mesh, uv);
  if(!written)
    throw Output_error("cannot write " + options.uv + (out ? ": a UV or a point is not finite" : ": " + std::string(std::strerror(errno))));
  close_output(out, options.uv);
}

// The mesh of a sphere map, for --uv: OFF if the name ends in .off, OBJ
// otherwise. Throws Output_error if it cannot be written.
void write_mapped_mesh(const Options& options, const Mesh& mesh)
{
  const std::string& path = options.uv;
  const bool off = path.size() >= 4 && path.compare(path.size() - 4, 4, ".off") == 0;
  std::ofstream out = open_output(path);
  if(off)
    out << "OFF\n";
  write_mesh_comment(out, options);
  if(off)
    out << mesh.number_of_vertices() << " " << mesh.number_of_faces() << " 0\n";
  for(auto v : vertices(mesh))
    out << (off ? "" : "v ") << mesh.point(v) << "\n";
  for(auto f : faces(mesh))
  {
    out << (off ? "3" : "f");
    for(auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh))
      out << " " << (std::size_t(target(h, mesh)) + (off ? 0 : 1));
    out << "\n";
  }
  close_output(out, path);
}

// The pictures of --render and --render-uv: the mesh textured by `uv` with
// `zeros` marked, and the layout of `uv`, coloured by `charts` if given, with
// the chart parallelograms `domains` outlined. Returns false if a picture
// cannot be drawn; throws Output_error if it cannot be written.
bool draw(const Mesh& mesh, const UV_map& uv, const Chart_map* charts, const std::vector<GCP::Chart_domain>& domains,
          const std::vector<Mesh::Vertex_index>& zeros, const Options& options)
{
  GCP::Render_options render_options;
  render_options.width = render_options.height = options.picture_size;
  GCP::Rgb_image image;
  std::string error;
  if(!options.render.empty())
  {
    const GCP::Render_result r = GCP::render_textured_mesh(mesh, uv, zeros, render_options, image);
    if(r.code != GCP::Error_code::OK)
    {
      std::cerr << "gcparam: --render: " << r.message << "\n";
      return false;
    }
    if(!GCP::write_png(options.render, image, error))
      throw Output_error(error);
    std::cout << "picture written to " << options.render << "\n";
  }
  if(!options.render_uv.empty())
  {
    GCP::Uv_layout_overlay overlay;
    overlay.domains = domains;
    for(Mesh::Vertex_index v : zeros)
    {
      const Point_2& q = uv[halfedge(v, mesh)];
      overlay.markers.emplace_back(q.x(), q.y());
    }
    const GCP::Render_result r =
      charts ? GCP::render_uv_layout(mesh, uv, *charts, overlay, render_options, image)
             : GCP::render_uv_layout(mesh, uv, CGAL::Constant_property_map<Mesh::Face_index, int>(0), overlay,
                                     render_options, image);
    if(r.code != GCP::Error_code::OK)
    {
      std::cerr << "gcparam: --render-uv: " << r.message << "\n";
      return false;
    }
    if(!GCP::write_png(options.render_uv, image, error))
      throw Output_error(error);
    std::cout << "UV layout written to " << options.render_uv << "\n";
  }
  return true;
}

// Texture coordinates of a sphere map for --render: longitude and latitude,
// each face unwrapped across the date line.
UV_map longitude_latitude(Mesh& mesh, const Mesh::Property_map<Mesh::Vertex_index, Point_3>& sphere)
{
  const double pi = 3.14159265358979323846;
  UV_map uv = mesh.add_property_map<halfedge_descriptor, Point_2>("h:sphere_uv").first;
  for(auto f : faces(mesh))
  {
    double first = 0.;
    bool is_first = true;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh))
    {
      const Point_3& p = sphere[target(h, mesh)];
      double longitude = std::atan2(p.y(), p.x());
      if(is_first)
        first = longitude;
      else if(longitude - first > pi)
        longitude -= 2. * pi;
      else if(first - longitude > pi)
        longitude += 2. * pi;
      is_first = false;
      uv[h] = Point_2(longitude, std::asin(std::max(-1., std::min(1., p.z()))));
    }
  }
  return uv;
}

void print_topology(const GCP::Surface_topology<Mesh>& topology, nlohmann::json& report)
{
  std::vector<double> lengths;
  for(std::size_t k = 0; k < topology.number_of_generators(); ++k)
    lengths.push_back(topology.generator_length(k));
  report["input"]["vertices"] = topology.number_of_vertices();
  report["input"]["edges"] = topology.number_of_edges();
  report["input"]["faces"] = topology.number_of_faces();
  report["input"]["components"] = 1;
  report["input"]["boundary_loops"] = topology.number_of_boundary_loops();
  report["input"]["euler_characteristic"] = topology.euler_characteristic();
  report["input"]["genus"] = topology.genus();
  report["homology"]["rank"] = topology.number_of_generators();
  report["homology"]["intersection_form"] = to_json(topology.intersection_form());
  report["homology"]["generator_lengths"] = lengths;
  report["homology"]["canonical_cycles"] = to_json(topology.canonical_cycles());

  std::cout << "vertices " << topology.number_of_vertices() << ", edges " << topology.number_of_edges()
            << ", faces " << topology.number_of_faces() << ", boundary loops "
            << topology.number_of_boundary_loops() << ", Euler characteristic "
            << topology.euler_characteristic() << ", genus " << topology.genus() << "\n";
  std::cout << "homology rank " << topology.number_of_generators() << "\n";
  if(topology.intersection_form().size() > 0)
    std::cout << "intersection form K =\n" << topology.intersection_form() << "\n";
}

nlohmann::json distortion_json(const GCP::Map_distortion& d)
{
  return {{"angle_mean_deg", d.angle_mean_deg}, {"angle_max_deg", d.angle_max_deg},
          {"qc_mean", d.qc_mean}, {"qc_max", d.qc_max},
          {"area_scale_min", d.area_scale_min}, {"area_scale_max", d.area_scale_max},
          {"log_area_scale_std", d.log_area_scale_std}, {"flipped_faces", d.flipped_faces}};
}

// Options given on the command line that do not apply to the surface at
// hand: named in one line and in the report.
void note_ignored_options(const std::vector<std::string>& given, const std::string& surface, nlohmann::json& report)
{
  if(given.empty())
    return;
  std::string list;
  for(const std::string& option : given)
    list += (list.empty() ? "" : ", ") + option;
  std::cout << "ignored: " << list << " (not for " << surface << ")\n";
  for(const std::string& option : given)
    report["ignored_options"].push_back(option);
}

// A sphere goes to the unit sphere (the OBJ of --uv then holds the mapped
// vertices), a disk to the unit disk centred at the interior vertex farthest
// from the boundary (one vt per corner). Both maps are one-to-one, or the
// run fails.
template <class Solver>
int run_genus_zero(Mesh& mesh, const Options& options, const Solver& solver, bool closed, nlohmann::json& report)
{
  std::cout << (closed ? "closed genus 0: conformal map to the unit sphere\n"
                       : "topological disk: conformal map to the unit disk\n");
  report["method"] = closed ? "sphere map" : "disk map";
  report.erase("status");
  report.erase("message");
  GCP::Genus_zero_map_options map_options;
  map_options.angle_optimization = options.angle_optimization;
  GCP::Genus_zero_map_result result;
  if(closed)
  {
    auto sphere = mesh.add_property_map<Mesh::Vertex_index, Point_3>("v:sphere").first;
    result = GCP::conformal_map_to_sphere(mesh, sphere, map_options, CGAL::parameters::sparse_linear_solver(solver));
    if(result.code == GCP::Error_code::OK && !options.uv.empty())
    {
      Mesh mapped = mesh;
      for(auto v : vertices(mapped))
        mapped.point(v) = sphere[v];
      timed_output(report, [&] { write_mapped_mesh(options, mapped); return true; });
      std::cout << "sphere map written to " << options.uv << "\n";
    }
    if(result.code == GCP::Error_code::OK &&
       !timed_output(report, [&] { return draw(mesh, longitude_latitude(mesh, sphere), nullptr, {}, {}, options); }))
      return Exit::invalid_input;
  }
  else
  {
    auto uv = mesh.add_property_map<halfedge_descriptor, Point_2>("h:uv").first;
    result = GCP::conformal_map_to_disk(mesh, boost::graph_traits<Mesh>::null_vertex(), uv, map_options,
                                        CGAL::parameters::sparse_linear_solver(solver));
    if(result.code == GCP::Error_code::OK && !options.uv.empty())
    {
      timed_output(report, [&] { write_uv_obj(options, mesh, uv); return true; });
      std::cout << "UV map written to " << options.uv << "\n";
    }
    if(result.code == GCP::Error_code::OK && !timed_output(report, [&] { return draw(mesh, uv, nullptr, {}, {}, options); }))
      return Exit::invalid_input;
  }
  report["genus_zero"] = {{"construction", GCP::genus_zero_method_name(result.method)},
                          {"angle_optimized", result.angle_optimized},
                          {"optimization_steps", result.optimization_steps},
                          {"conformal_energy_before", result.conformal_energy_before},
                          {"conformal_energy", result.conformal_energy},
                          {"collapsed_faces", result.collapsed_faces}};
  if(!closed)
    report["genus_zero"]["centre_image"] = {result.centre_image.real(), result.centre_image.imag()};
  report["distortion"] = distortion_json(result.distortion);
  report["normalization_residual"] = result.normalization_residual;
  if(result.code != GCP::Error_code::OK)
  {
    std::cerr << "gcparam: " << GCP::get_error_message(result.code) << ": " << result.message << "\n";
    report["status"] = GCP::get_error_message(result.code);
    report["message"] = result.message;
    return Exit::invalid_input;
  }
  if(!result.message.empty())
  {
    std::cerr << "gcparam: " << result.message << "\n";
    report["warning"] = result.message;
  }
  report["status"] = "Success";
  std::cout.precision(3);
  std::cout << GCP::genus_zero_method_name(result.method) << (result.angle_optimized ? ", angles optimized" : "")
            << ": mean angle error " << result.distortion.angle_mean_deg << " deg, max "
            << result.distortion.angle_max_deg << " deg, flipped faces " << result.distortion.flipped_faces
            << (closed ? ", centring residual " : ", boundary off the unit circle by ")
            << result.normalization_residual << "\n";
  return Exit::success;
}

// The triangles of a branched map (the input mesh refined at the zeros, and
// along the separators of an atlas) as a mesh, vertex i and face t being
// vertex i and triangle t of the map, with the corner images in `uv` and, in
// an atlas, the charts in `charts`.
Mesh refined_mesh(const GCP::Branched_map<Mesh>& map, UV_map& uv, Chart_map& charts)
{
  Mesh refined;
  uv = refined.add_property_map<halfedge_descriptor, Point_2>("h:uv").first;
  charts = refined.add_property_map<Mesh::Face_index, int>("f:chart", 0).first;
  GCP::branched_map_to_mesh(map, refined, uv, CGAL::parameters::face_patch_map(charts));
  return refined;
}

// A writable property map that keeps nothing, for a map whose distortion
// alone is wanted (a 1M-face mesh's corners would hold 48 MB).
struct Discarded_uv
{
  typedef halfedge_descriptor key_type;
  typedef Point_2 value_type;
  typedef Point_2 reference;
  typedef boost::writable_property_map_tag category;
  friend void put(Discarded_uv, halfedge_descriptor, const Point_2&) {}
};

nlohmann::json branched_map_json(const GCP::Branched_map<Mesh>& map)
{
  nlohmann::json zeros = nlohmann::json::array();
  for(const auto& b : map.branch_points)
  {
    const std::array<double, 3>& p = map.points[b.vertex];
    zeros.push_back({{"vertex", b.vertex}, {"multiplicity", b.multiplicity}, {"position", {p[0], p[1], p[2]}}});
  }
  return {{"vertices", map.number_of_vertices()}, {"triangles", map.number_of_triangles()},
          {"new_vertices", map.new_vertices.size()}, {"split_faces", map.split_faces},
          {"folded_faces_of_the_plain_map", map.folded_faces}, {"midpoint_refinements", map.refinements},
          {"branch_points", zeros},
          {"distortion", distortion_json(map.distortion)}};
}

// The conformal atlas of the map of `coefficients`, and its geometry images.
template <class Forms>
int run_atlas(const Forms& forms, const Eigen::VectorXcd& coefficients, const Options& options, nlohmann::json& report)
{
  const auto start = std::chrono::steady_clock::now();
  const auto atlas = forms.conformal_atlas(coefficients, options.atlas_options);
  const double atlas_ms = elapsed_ms(start);
  nlohmann::json& out = report["atlas"];
  out["status"] = GCP::get_error_message(atlas.code);
  out["time_ms"] = atlas_ms;
  out["search"] = {{"forms_tried", atlas.search.forms_tried}, {"flat_triangles", atlas.search.flat_triangles},
                   {"flat_vertices_left", atlas.search.flat_vertices_left},
                   {"saddle_connections", atlas.search.saddle_connections},
                   {"separator_pairs", atlas.search.separator_pairs}, {"bent_pairs", atlas.search.bent_pairs},
                   {"pairs_tried", atlas.search.pairs_tried},
                   {"search_length", atlas.search.search_length}};
  if(atlas.code != GCP::Error_code::OK)
  {
    out["message"] = atlas.message;
    std::cerr << "gcparam: atlas: " << atlas.message << "\n";
    return 1;
  }
  nlohmann::json form = nlohmann::json::array();
  for(Eigen::Index k = 0; k < atlas.coefficients.size(); ++k)
    form.push_back({atlas.coefficients[k].real(), atlas.coefficients[k].imag()});
  out["coefficients"] = form;
  nlohmann::json chart_list = nlohmann::json::array();
  for(const GCP::Atlas_chart& c : atlas.charts)
    chart_list.push_back({{"faces", c.faces}, {"slits", c.boundary_loops},
                          {"origin", {c.domain.origin.real(), c.domain.origin.imag()}},
                          {"first_side", {c.domain.first_side.real(), c.domain.first_side.imag()}},
                          {"second_side", {c.domain.second_side.real(), c.domain.second_side.imag()}},
                          {"flat_area", c.flat_area}, {"covering", c.covering}, {"flipped_faces", c.flipped_faces},
                          {"intersection_number", c.intersection_number}, {"closure_residual", c.closure_residual}});
  nlohmann::json separator_list = nlohmann::json::array();
  for(const auto& s : atlas.separators)
    separator_list.push_back({{"zeros", {s.first_zero, s.second_zero}}, {"edges", s.vertices.size()},
                              {"segment", {s.segment.real(), s.segment.imag()}}, {"length", std::abs(s.segment)},
                              {"legs", s.legs.size()}});
  out["charts"] = chart_list;
  out["separators"] = separator_list;
  out["transition_residual"] = atlas.transition_residual;
  out["map"] = branched_map_json(atlas.map);
  std::cout << "atlas: " << atlas.charts.size() << " charts, " << atlas.separators.size() << " handle separators ("
            << atlas_ms << " ms, " << atlas.search.forms_tried << (atlas.search.forms_tried == 1 ? " form" : " forms")
            << " tried); covering of each parallelogram:";
  for(const GCP::Atlas_chart& c : atlas.charts)
    std::cout << " " << c.covering;
  std::cout << "\n";

  UV_map uv;
  Chart_map charts;
  Mesh mesh = refined_mesh(atlas.map, uv, charts);
  if(!options.uv.empty())
  {
    timed_output(report, [&] { write_uv_obj(options, mesh, uv, &charts); return true; });
    std::cout << "atlas UVs written to " << options.uv << " (" << atlas.map.number_of_triangles()
              << " triangles: the input refined at the zeros and along the separators)\n";
  }
  std::vector<GCP::Chart_domain> domains;
  for(const GCP::Atlas_chart& c : atlas.charts)
    domains.push_back(c.domain);
  std::vector<Mesh::Vertex_index> ends;
  for(const auto& separator : atlas.separators)
  {
    ends.push_back(Mesh::Vertex_index(Mesh::size_type(separator.first_zero)));
    ends.push_back(Mesh::Vertex_index(Mesh::size_type(separator.second_zero)));
  }
  if(!timed_output(report, [&] { return draw(mesh, uv, &charts, domains, ends, options); }))
    return 1;
  if(options.geometry_image_size == 0)
    return 0;
  nlohmann::json images = nlohmann::json::array();
  for(std::size_t k = 0; k < atlas.charts.size(); ++k)
  {
    const GCP::Geometry_image image =
      GCP::sample_geometry_image(mesh, uv, charts, int(k), atlas.charts[k].domain, options.geometry_image_size);
    if(image.code != GCP::Error_code::OK)
    {
      std::cerr << "gcparam: geometry image of chart " << k << ": " << image.message << "\n";
      return 1;
    }
    const std::string prefix = options.geometry_image_prefix + "_chart" + std::to_string(k);
    Mesh rebuilt;
    const bool written =
      GCP::geometry_image_to_mesh(image, rebuilt) == GCP::Error_code::OK && timed_output(report, [&] {
        return GCP::write_pfm(prefix + "_positions.pfm", image, GCP::Geometry_image_channel::POSITIONS) &&
               GCP::write_pfm(prefix + "_normals.pfm", image, GCP::Geometry_image_channel::NORMALS) &&
               GCP::write_pfm(prefix + "_mask.pfm", image, GCP::Geometry_image_channel::MASK) &&
               CGAL::IO::write_polygon_mesh(prefix + ".off", rebuilt, CGAL::parameters::stream_precision(17));
      });
    if(!written)
    {
      std::cerr << "gcparam: cannot write the geometry image files " << prefix << "_*\n";
      return 1;
    }
    const GCP::Geometry_image_errors e = GCP::geometry_image_errors(mesh, charts, int(k), image);
    images.push_back({{"chart", k}, {"size", image.size}, {"files", prefix + "_{positions,normals,mask}.pfm, " + prefix + ".off"},
                      {"valid_pixels", e.valid_pixels}, {"hausdorff", e.hausdorff},
                      {"image_to_input", e.image_to_input}, {"input_to_image", e.input_to_image},
                      {"mean_normal_angle_deg", e.mean_normal_angle}, {"max_normal_angle_deg", e.max_normal_angle}});
    std::cout << "geometry image of chart " << k << " (" << image.size << "x" << image.size << "): Hausdorff "
              << e.hausdorff << " of the bounding box diagonal, mean normal error " << e.mean_normal_angle
              << " deg; written to " << prefix << "_*\n";
  }
  report["geometry_image"] = {{"format", "PFM, float32 little-endian, bottom row first"}, {"charts", images}};
  return 0;
}

// Automatic topology modification: replaces `mesh` by the punched copy.
template <class Solver>
bool punch_holes_automatically(Mesh& mesh, const Options& options, const Solver& solver, nlohmann::json& report)
{
  GCP::Topology_modification_options modification;
  modification.max_holes = options.auto_holes;
  Mesh punched;
  const auto start = std::chrono::steady_clock::now();
  const auto r = GCP::modify_topology(mesh, punched, modification, CGAL::parameters::sparse_linear_solver(solver));
  if(r.code != GCP::Error_code::OK)
  {
    std::cerr << "gcparam: " << GCP::get_error_message(r.code) << ": " << r.message << "\n";
    report["topology_modification"] = {{"status", GCP::get_error_message(r.code)}, {"message", r.message}};
    return false;
  }
  nlohmann::json& j = report["topology_modification"];
  j["max_holes"] = modification.max_holes;
  j["radius"] = r.radius;
  j["holes_punched"] = r.holes_punched();
  j["stop"] = GCP::topology_modification_stop_name(r.stop);
  j["non_uniformity"] = r.non_uniformity;
  j["removed_faces"] = r.removed_faces;
  j["methods"] = nlohmann::json::array();
  for(auto m : r.methods)
    j["methods"].push_back(GCP::map_method_name(m));
  j["seeds"] = nlohmann::json::array();
  for(const auto& p : r.seeds)
    j["seeds"].push_back({p.x(), p.y(), p.z()});
  // NaN (no step was tried and refused) is left out: a null in a successful
  // report is a NaN result to the fuzz corpus tests and generated_run.py.
  if(std::isfinite(r.rejected_non_uniformity))
    j["rejected_non_uniformity"] = r.rejected_non_uniformity;
  j["time_ms"] = elapsed_ms(start);
  std::cout << "topology modification: " << r.holes_punched() << " holes (" << GCP::topology_modification_stop_name(r.stop)
            << "), non-uniformity " << r.non_uniformity.front() << " -> " << r.non_uniformity.back() << "\n";
  mesh = std::move(punched);
  return true;
}

template <class Solver>
int run_forms(Mesh& mesh, const Options& options, const Solver& solver, nlohmann::json& report)
{
  if(options.auto_holes > 0 && !punch_holes_automatically(mesh, options, solver, report))
    return 1;
  GCP::Holomorphic_options forms_options;
  forms_options.exact_complex_structure = options.exact_complex_structure;
  if(options.laplacian == "intrinsic-delaunay")
    forms_options.laplacian = GCP::Laplacian_discretization::INTRINSIC_DELAUNAY;
  GCP::Holomorphic_one_forms<Mesh, Solver> forms(mesh, forms_options, solver);
  print_topology(forms.topology(), report);
  report["solver"] = options.solver;
  const bool delaunay = forms.laplacian() == GCP::Laplacian_discretization::INTRINSIC_DELAUNAY;
  report["laplacian"] = {{"used", delaunay ? "intrinsic-delaunay" : "cotangent"},
                         {"intrinsic_delaunay_flips", forms.intrinsic_delaunay_flips()}};
  report["method"] = forms.is_bordered() ? "symmetric holomorphic forms of the double cover"
                                         : "holomorphic forms of the closed surface";
  report["double_cover"] = {{"used", forms.is_bordered()}, {"genus", forms.period_genus()}};
  if(!forms.is_valid())
  {
    if(forms.error_code() == GCP::Error_code::ERROR_NO_HOLOMORPHIC_FORMS)
    {
      note_ignored_options(options.holomorphic_form_options, forms.topology().is_closed() ? "a sphere" : "a disk",
                           report);
      return run_genus_zero(mesh, options, solver, forms.topology().is_closed(), report);
    }
    std::cerr << "gcparam: " << GCP::get_error_message(forms.error_code()) << ": " << forms.error_message() << "\n";
    report["status"] = GCP::get_error_message(forms.error_code());
    report["message"] = forms.error_message();
    return 1;
  }

  note_ignored_options(options.genus_zero_options, "a surface with holomorphic one-forms", report);
  if(forms.is_bordered() && forms_options.laplacian != forms.laplacian())
    note_ignored_options({"--laplacian"}, "a bordered surface, solved on its mirror-symmetric double cover", report);
  const int g = forms.period_genus();
  const Eigen::MatrixXcd& omega = forms.period_matrix();
  report["harmonic_gram"] = to_json(forms.harmonic_gram());
  report["conjugate"] = to_json(forms.conjugate());
  report["period_matrix"]["re"] = to_json(Eigen::MatrixXd(omega.real()));
  report["period_matrix"]["im"] = to_json(Eigen::MatrixXd(omega.imag()));
  if(g == 1)
  {
    const std::complex<double> tau = forms.reduced_modulus();
    report["tau"] = {{"re", tau.real()}, {"im", tau.imag()}};
  }
  if(g <= 6)
    report["lattice_minima"] = forms.lattice_minima(8);
  const GCP::Form_residuals& r = forms.residuals();
  report["residuals"] = {{"closedness", r.closedness}, {"coclosedness", r.coclosedness},
                         {"intersection_form", r.intersection_form}, {"gram_symmetry", r.gram_symmetry},
                         {"conjugate", r.conjugate},
                         {"period_symmetry", r.period_symmetry},
                         {"im_period_min_eigenvalue", r.im_period_min_eigenvalue}};

  // Non-uniformity of each basis form, and of the most uniform combination.
  const int n = int(forms.number_of_forms());
  std::vector<double> basis_uniformity;
  for(int k = 0; k < n; ++k)
  {
    Eigen::VectorXcd e = Eigen::VectorXcd::Zero(n);
    e[k] = 1.;
    double value = 0.;
    forms.non_uniformity(e, value); // a basis form: always accepted
    basis_uniformity.push_back(value);
  }
  report["non_uniformity"]["basis"] = basis_uniformity;
  Eigen::VectorXcd coefficients;
  if(options.form == "optimal")
  {
    coefficients = forms.most_uniform_form();
    double optimal = 0.;
    forms.non_uniformity(coefficients, optimal); // from most_uniform_form(): always accepted
    report["non_uniformity"]["optimal"] = optimal;
    nlohmann::json c = nlohmann::json::array();
    for(Eigen::Index k = 0; k < coefficients.size(); ++k)
      c.push_back({coefficients[k].real(), coefficients[k].imag()});
    report["non_uniformity"]["optimal_coefficients"] = c;
    std::cout << "most uniform form: non-uniformity " << optimal << " (basis forms: best "
              << *std::min_element(basis_uniformity.begin(), basis_uniformity.end()) << ")\n";
  }
  else
  {
    std::string error;
    if(!parse_form(options.form, n, coefficients, error))
    {
      std::cerr << "gcparam: " << error << "\n";
      return 1;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  // The plain map is wanted for its distortion only (the branched map is written).
  GCP::Map_distortion plain;
  const GCP::Error_code integrated = forms.integrate(coefficients, Discarded_uv(), plain);
  if(integrated != GCP::Error_code::OK)
  {
    std::cerr << "gcparam: --form: " << GCP::get_error_message(integrated) << "\n";
    report["status"] = GCP::get_error_message(integrated);
    return 1;
  }
  const double integration_ms = elapsed_ms(start);
  // The map written and drawn: the same, branched at the zeros, with no fold.
  const auto branched_start = std::chrono::steady_clock::now();
  const GCP::Branched_map<Mesh> branched = forms.branched_map(coefficients);
  const double branched_ms = elapsed_ms(branched_start);
  report["form"] = options.form;
  report["plain_map_distortion"] = distortion_json(plain);
  report["branched_map"] = branched_map_json(branched);
  report["branched_map"]["status"] = GCP::get_error_message(branched.code);
  report["distortion"] = distortion_json(branched.distortion);
  // The form was accepted by integrate(): the queries below succeed.
  std::vector<GCP::Boundary_image> boundary_images;
  forms.boundary_images(coefficients, boundary_images);
  nlohmann::json boundary = nlohmann::json::array();
  for(const GCP::Boundary_image& b : boundary_images)
    boundary.push_back({{"edges", b.edges}, {"image_length", b.image_length},
                        {"vertical_deviation", b.vertical_deviation}});
  report["boundary_images"] = boundary;
  nlohmann::json zeros = nlohmann::json::array();
  int zero_count = 0;
  std::vector<typename GCP::Holomorphic_one_forms<Mesh, Solver>::Zero_point> zero_points;
  forms.zeros(coefficients, zero_points);
  for(const auto& zero : zero_points)
  {
    const Point_3& p = mesh.point(zero.vertex);
    zeros.push_back({{"multiplicity", zero.multiplicity}, {"vertex", std::size_t(zero.vertex)},
                     {"position", {p.x(), p.y(), p.z()}}});
    zero_count += zero.multiplicity;
  }
  report["zeros"] = zeros;
  // The paper's approximation of the zeros, to compare with the index-based ones.
  nlohmann::json minima = nlohmann::json::array();
  std::vector<boost::graph_traits<Mesh>::vertex_descriptor> stretching_minima;
  forms.stretching_factor_minima(coefficients, stretching_minima);
  for(const auto v : stretching_minima)
  {
    const Point_3& p = mesh.point(v);
    minima.push_back({{"vertex", std::size_t(v)}, {"position", {p.x(), p.y(), p.z()}}});
  }
  report["stretching_factor_minima"] = minima;
  report["residuals"]["mirror_symmetry"] = r.mirror_symmetry;
  const GCP::Stage_timings t = forms.timings();
  report_timings(report).update({{"validation", t.validation_ms}, {"topology", t.topology_ms},
                          {"homology", t.homology_ms}, {"homology_concurrent", t.concurrent_topology},
                          {"assembly", t.assembly_ms}, {"assembly_concurrent", t.concurrent_assembly},
                          {"factorization", t.factorization_ms},
                          {"symbolic_factorization", t.symbolic_factorization_ms},
                          {"homology_wait", t.homology_wait_ms}, {"solves", t.solves_ms}, {"periods", t.periods_ms},
                          {"integration", integration_ms}, {"branched_map", branched_ms}});

  std::cout.precision(10);
  if(forms.is_bordered())
    std::cout << "bordered: forms from the double cover, of genus " << g << "\n";
  std::cout << "period matrix Omega =\n" << omega << "\n";
  if(g == 1)
    std::cout << (forms.is_bordered() ? "modulus of the double cover" : "modulus") << " tau (reduced) = "
              << forms.reduced_modulus() << "\n";
  std::cout.precision(3);
  std::cout << "residuals: closedness " << r.closedness << ", co-closedness " << r.coclosedness
            << ", |W-K| " << r.intersection_form << ", |G'-G'^T|/|G'| " << r.gram_symmetry << ", |Lambda^2+I| "
            << r.conjugate << ", |Omega-Omega^T|/|Omega| " << r.period_symmetry << ", min eig Im Omega " << r.im_period_min_eigenvalue << "\n";
  std::cout << "zeros of form " << options.form << ": " << zeros.size() << " vertices, " << zero_count
            << " counted with multiplicity\n";
  std::cout << "map of form " << options.form << ": mean angle error " << plain.angle_mean_deg << " deg, max "
            << plain.angle_max_deg << " deg, mean sigma1/sigma2 " << plain.qc_mean << ", folded faces "
            << plain.flipped_faces << "\n";
  if(branched.code == GCP::Error_code::OK)
    std::cout << "branched at its zeros: " << branched.branch_points.size() << " branch points, "
              << branched.split_faces << " input faces split into " << branched.number_of_triangles()
              << " triangles in all"
              << (branched.refinements == 0
                    ? std::string()
                    : " (the form solved again with each face split into " +
                        std::to_string(std::size_t(1) << (2 * branched.refinements)) + ")")
              << ", flipped faces " << branched.distortion.flipped_faces << ", mean angle error "
              << branched.distortion.angle_mean_deg << " deg\n";
  else if(options.atlas) // without --atlas, the failure ends the run below
    std::cout << "branched at its zeros: none (" << branched.message << ")\n";
  if(options.verbose)
    std::cout << "timings (ms): validation " << t.validation_ms << ", topology " << t.topology_ms << " (homology "
              << t.homology_ms << (t.concurrent_topology ? ", beside the factorization" : "") << "), assembly "
              << t.assembly_ms << (t.concurrent_assembly ? " (beside the symbolic factorization)" : "") << ", factorization " << t.factorization_ms << " (symbolic "
              << t.symbolic_factorization_ms << "), wait for the homology " << t.homology_wait_ms << ", solves " << t.solves_ms
              << ", periods " << t.periods_ms << ", integration " << integration_ms << ", branched map "
              << branched_ms << "\n";

  if(options.atlas)
  {
    if(forms.is_bordered())
    {
      std::cerr << "gcparam: the conformal atlas is defined for closed meshes\n";
      return 1;
    }
    return run_atlas(forms, coefficients, options, report);
  }
  if(branched.code != GCP::Error_code::OK)
  {
    std::cerr << "gcparam: " << GCP::get_error_message(branched.code) << ": " << branched.message << "\n";
    report["status"] = GCP::get_error_message(branched.code);
    report["message"] = branched.message;
    return 1;
  }
  if(options.uv.empty() && options.render.empty() && options.render_uv.empty())
    return 0; // nothing to write: no mesh of the triangles (on large meshes, the largest part of the peak)
  UV_map uv;
  Chart_map unused_charts;
  const Mesh refined = refined_mesh(branched, uv, unused_charts);
  if(!options.uv.empty())
  {
    timed_output(report, [&] { write_uv_obj(options, refined, uv); return true; });
    std::cout << "UV map written to " << options.uv << " (" << branched.number_of_triangles()
              << " triangles: the input refined at the zeros)\n";
  }
  std::vector<Mesh::Vertex_index> branch_vertices;
  for(const auto& b : branched.branch_points)
    branch_vertices.push_back(Mesh::Vertex_index(Mesh::size_type(b.vertex)));
  return timed_output(report, [&] { return draw(refined, uv, nullptr, {}, branch_vertices, options); }) ? 0 : 1;
}

#if defined(CGAL_GCP_HAS_HYPRE)
// --solver auto (the default) takes the AMG solver, where hypre is built, for
// a closed mesh of genus 1 of at least 1M faces and of genus 2 of at least 4M,
// where it measured as fast as CHOLMOD over the whole run (MPI's start
// included) or faster, with a third less memory (benchmark/RESULTS.md, "The
// AMG settings"); CHOLMOD elsewhere: its back-substitutions cost nothing next
// to the 2g AMG solves, so the crossing moves up with the genus (not measured
// beyond genus 2).
std::size_t amg_from_faces(long long euler_characteristic)
{
  if(euler_characteristic == 0)
    return 1000000;
  if(euler_characteristic == -2)
    return 4000000;
  return std::size_t(-1);
}

bool auto_picks_amg(const Mesh& mesh)
{
  const long long euler = (long long)(num_vertices(mesh)) - (long long)(num_edges(mesh)) + (long long)(num_faces(mesh));
  return std::size_t(num_faces(mesh)) >= amg_from_faces(euler) && CGAL::is_closed(mesh);
}
#endif

// The solver --solver names for this mesh: --solver auto decides here.
std::string solver_for(const Mesh& mesh, const Options& options)
{
  if(options.solver != "auto")
    return options.solver;
#if defined(CGAL_GCP_HAS_HYPRE)
  if(auto_picks_amg(mesh))
    return "amg";
#endif
  (void)mesh;
  return GCP::default_solver_name();
}

// Maps one mesh with the solver named (one of --solver's but auto).
int run_mesh_with_named_solver(Mesh& mesh, const Options& options, const std::string& solver, nlohmann::json& report)
{
  if(solver == "ldlt")
    return run_forms(mesh, options, GCP::LDLT_solver_traits(), report);
  if(solver == "cg")
  {
    GCP::CG_solver_traits cg;
    cg.solver().setTolerance(1e-12);
    return run_forms(mesh, options, cg, report);
  }
#if defined(CGAL_GCP_HAS_HYPRE)
  if(solver == "amg")
  {
    // MPI runs: main() started it. Under mpirun, rank 0 runs this and the
    // other ranks serve its solves (main()); --solver auto solves on this
    // process alone.
    const GCP::Hypre_amg_solver_traits amg(options.solver == "amg" ? MPI_COMM_WORLD : MPI_COMM_SELF);
    const int status = run_forms(mesh, options, amg, report);
    const GCP::Hypre_amg_statistics& s = amg.statistics(); // shared with the copy the forms used
    report["amg"] = {{"solves", s.solves}, {"max_iterations", s.max_iterations},
                     {"total_iterations", s.total_iterations}, {"max_relative_residual", s.max_relative_residual},
                     {"relative_tolerance", amg.relative_tolerance()}, {"converged", s.converged},
                     {"ranks", amg.number_of_ranks()}};
    return status;
  }
#endif
#if defined(CGAL_GCP_HAS_CHOLMOD)
  return run_forms(mesh, options, GCP::Cholmod_solver_traits(), report);
#else
  return Exit::usage; // refused by check_options()
#endif
}

// Maps one mesh, with the solver of --solver.
int run_mesh_with_solver(Mesh& mesh, const Options& options, nlohmann::json& report)
{
  const std::string solver = solver_for(mesh, options);
  if(options.solver == "auto")
    report["solver_choice"] = "auto";
  const int status = run_mesh_with_named_solver(mesh, options, solver, report);
  if(report.contains("solver"))
    report["solver"] = solver; // the solver used, not "auto"
  return status;
}

// Maps one mesh; timings_ms.total is the wall clock of it all, from the
// validation to the last map, the file output excluded.
int run_mesh(Mesh& mesh, const Options& options, nlohmann::json& report)
{
  const auto start = std::chrono::steady_clock::now();
  const int status = run_mesh_with_solver(mesh, options, report);
  nlohmann::json& timings = report_timings(report);
  timings["total"] = elapsed_ms(start) - timings.value("file_output", 0.);
  return status;
}

// An output file of component k when several are mapped: out.obj -> out_component2.obj.
std::string component_path(const std::string& path, std::size_t k)
{
  if(path.empty())
    return path;
  const std::size_t slash = path.find_last_of('/');
  std::size_t dot = path.find_last_of('.');
  if(dot == std::string::npos || (slash != std::string::npos && dot < slash))
    dot = path.size();
  return path.substr(0, dot) + "_component" + std::to_string(k) + path.substr(dot);
}

// Maps every mesh; with several (--components all), each writes its own
// output files and report entry under "components".
int run_meshes(std::vector<gcparam::Input_mesh<Mesh> >& meshes, const Options& options, nlohmann::json& report)
{
  if(meshes.size() == 1)
  {
    Options one = options;
    one.mesh_comment = meshes[0].comment;
    const int status = run_mesh(meshes[0].mesh, one, report);
    if(status == Exit::success)
      report["status"] = "Success";
    return status;
  }
  int status = Exit::success;
  std::size_t failed = 0;
  nlohmann::json& list = report["components"] = nlohmann::json::array();
  for(std::size_t k = 0; k < meshes.size(); ++k)
  {
    std::cout << "component " << k << " of " << meshes.size() << ":\n";
    Options one = options;
    one.mesh_comment = meshes[k].comment;
    for(std::string* path : {&one.uv, &one.render, &one.render_uv, &one.geometry_image_prefix})
      *path = component_path(*path, k);
    nlohmann::json entry = {{"component", k}};
    const int s = run_mesh(meshes[k].mesh, one, entry);
    if(s == Exit::success)
      entry["status"] = "Success";
    else
    {
      ++failed;
      status = s;
    }
    list.push_back(entry);
  }
  report["status"] = failed == 0 ? std::string("Success")
                                 : std::to_string(failed) + " of " + std::to_string(meshes.size()) + " components failed";
  return status;
}

// The checks CLI11 does not make; false with `error` set on a malformed option.
bool check_options(Options& options, const CLI::App& app, const std::vector<std::string>& geometry_image,
                   std::string& error)
{
  std::vector<double> coefficients;
  if(!parse_form_text(options.form, coefficients, error))
    return false;
  if(!geometry_image.empty())
  {
    long long size = 0;
    if(!parse_integer(geometry_image[0], size) || size < 2 || size > static_cast<long long>(GCP::Geometry_image::max_size) ||
       geometry_image[1].empty())
    {
      error = "--geometry-image needs a size N (an integer from 2 to " + std::to_string(GCP::Geometry_image::max_size) +
              ") and a file name prefix, not '" + geometry_image[0] + "' '" + geometry_image[1] + "'";
      return false;
    }
    options.geometry_image_size = std::size_t(size);
    options.geometry_image_prefix = geometry_image[1];
    options.atlas = true;
  }
  if(app.count("--merge-points") != 0 && !std::isfinite(options.input.merge_tolerance))
  {
    error = "--merge-points needs a finite distance";
    return false;
  }
  const double ratio = options.input.needle_ratio;
  if(!std::isfinite(ratio) || (ratio != 0. && ratio < 1.))
  {
    error = "--needle-ratio needs 0 (no needle removed) or a finite ratio of at least 1";
    return false;
  }
#if !defined(CGAL_GCP_HAS_CHOLMOD)
  if(options.solver == "cholmod")
  {
    error = "this build has no CHOLMOD (install libsuitesparse-dev and reconfigure), use --solver ldlt or cg";
    return false;
  }
#endif
#if !defined(CGAL_GCP_HAS_HYPRE)
  if(options.solver == "amg")
  {
    error = "this build has no hypre (install libhypre-dev and reconfigure), use --solver ldlt, cg or cholmod";
    return false;
  }
#endif
  return true;
}

// The JSON report, written whole or not at all; bytes of a file name that
// are not UTF-8 are replaced (U+FFFD) instead of failing the dump.
void write_report_file(const std::string& path, const nlohmann::json& report)
{
  const std::string text = report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  std::ofstream out = open_output(path);
  out << text << "\n";
  close_output(out, path);
}

} // namespace

#if defined(CGAL_GCP_HAS_HYPRE)
// On rank 0, ends the other ranks' serving of the AMG solves on every way out of main().
struct Release_mpi_ranks
{
  bool mpi_started;
  ~Release_mpi_ranks()
  {
    if(mpi_started)
      GCP::Hypre_amg_solver_traits(MPI_COMM_WORLD).stop_serving();
  }
};
#endif

int main(int argc, char** argv)
{
#if defined(CGAL_GCP_HAS_CHOLMOD)
  // gcparam owns its process: CHOLMOD may use huge pages and run OpenBLAS on
  // one thread for small factorizations (GCP::Process_wide_settings).
  GCP::set_default_process_wide_settings(GCP::Process_wide_settings::all());
#endif
  Options options;
  CLI::App app{"Global conformal parameterization of a triangle or polygon mesh (Gu & Yau 2003)"};
  app.add_option("input", options.input.file, "Input mesh (OFF, OBJ, PLY, STL or GOCAD .ts)")->required();
  app.add_option("--report", options.report, "Write a JSON report to this file");
  app.add_option("--uv", options.uv,
                 "Write an OBJ with one vt per corner to this file (a sphere map: the mapped mesh, OFF if FILE ends in .off)");
  app.add_option("--form", options.form,
                 "Form to integrate: K (the K-th basis form), re,im,... (coefficients), or optimal (most uniform)");
  app.add_option("--solver", options.solver,
                 "Sparse solver; auto (default): amg for a closed mesh of genus 1 of a million faces or more, or of "
                 "genus 2 of 4 million or more, where hypre is built, else cholmod (ldlt without CHOLMOD)")
    ->check(CLI::IsMember({"auto", "ldlt", "cg", "cholmod", "amg"}));
  app.add_option("--laplacian", options.laplacian,
                 "Laplacian of the harmonic forms: cotangent, or intrinsic-delaunay (no negative weight, more accurate "
                 "on obtuse meshes; closed meshes only)")
    ->check(CLI::IsMember({"cotangent", "intrinsic-delaunay"}));
  app.add_flag("--exact-complex-structure", options.exact_complex_structure,
               "Use the exact complex structure Lambda(-Lambda^2)^(-1/2)");
  app.add_flag("--atlas", options.atlas, "Cut a closed mesh into one parallelogram chart per handle");
  app.add_option("--atlas-forms", options.atlas_options.forms_to_try,
                 "Forms the atlas search tries, the given one first (default 20)")
    ->check(CLI::Range(1, 1000));
  app.add_option("--atlas-search-length", options.atlas_options.search_length,
                 "First reach of the atlas search, in square roots of the flat area (default 1; then doubled 3 times)")
    ->check(CLI::Range(1e-6, 1e3));
  std::string atlas_separators = "both";
  app.add_option("--atlas-separators", atlas_separators,
                 "Handle separators the atlas search considers: both (straight, then bent ones where those fail; the "
                 "default), straight or bent")
    ->check(CLI::IsMember({"both", "straight", "bent"}));
  std::vector<std::string> geometry_image;
  app.add_option("--geometry-image", geometry_image,
                 "N PREFIX: resample each atlas chart on an N x N grid, write PREFIX_chartK_* files")
    ->expected(2);
  app.add_option("--auto-holes", options.auto_holes,
                 "Punch up to this many holes where the map shrinks most, while it gets more uniform")
    ->check(CLI::NonNegativeNumber);
  app.add_option("--render", options.render, "Draw the mesh with a checkerboard from its UVs into this PNG file");
  app.add_option("--render-uv", options.render_uv, "Draw the UV layout, charts coloured, into this PNG file");
  app.add_option("--picture-size", options.picture_size, "Width and height of the pictures, in pixels")
    ->check(CLI::Range(16, 8192));
  app.add_flag("--repair", options.input.repair,
               "Repair the mesh with CGAL: orient it, split non-manifold edges and vertices, remove degenerate and "
               "needle faces, keep the largest component (see --components)");
  app.add_option("--merge-points", options.input.merge_tolerance,
                 "TOL: first merge points closer than TOL (0: equal points)")
    ->check(CLI::NonNegativeNumber);
  app.add_option("--needle-ratio", options.input.needle_ratio,
                 "With --repair, remove faces whose longest edge is more than R times the shortest (0: none)")
    ->capture_default_str();
  app.add_option("--components", options.input.components,
                 "largest: map the largest connected component; all: map each one on its own")
    ->check(CLI::IsMember({"largest", "all"}));
  app.add_flag("--verbose", options.verbose, "Print the stage timings");
  bool one_thread = false;
  app.add_flag("--one-thread", one_thread,
               "Run the library on the calling thread only (a Sequential_scope: the same results, no second thread)");
  std::string max_memory;
  app.add_option("--max-memory", max_memory,
                 "SIZE (bytes, or with a K, M, G or T suffix; 0: no limit): refuse an input estimated to need more "
                 "(default: half the physical memory)");
  app.footer("Exit status: 0 every map asked for was made and written; 1 invalid input or no valid result (also an "
             "input larger than --max-memory allows); 2 malformed command line; 3 a file cannot be read or written.");
  std::string angle_optimization = "when-needed";
  app.add_option("--angle-optimization", angle_optimization,
                 "Sphere and disk maps: minimize their angle distortion when-needed (the linear map folds) or always")
    ->check(CLI::IsMember({"when-needed", "always"}));
  try
  {
    app.parse(argc, argv);
  }
  catch(const CLI::ParseError& e)
  {
    return app.exit(e) == 0 ? Exit::success : Exit::usage; // --help prints and succeeds
  }
  std::optional<GCP::Sequential_scope> alone;
  if(one_thread)
    alone.emplace();
  std::string error;
  options.input.max_memory = gcparam::Memory::default_limit();
  if(app.count("--max-memory") != 0 && !gcparam::Memory::parse_size(max_memory, options.input.max_memory))
  {
    std::cerr << "gcparam: --max-memory needs a size such as 4096M, 8G or 0 (no limit), not '" << max_memory << "'\n";
    return Exit::usage;
  }
  if(!check_options(options, app, geometry_image, error))
  {
    std::cerr << "gcparam: " << error << "\n";
    return Exit::usage;
  }
  options.angle_optimization =
    angle_optimization == "always" ? GCP::Angle_optimization::ALWAYS : GCP::Angle_optimization::WHEN_NEEDED;
  options.atlas_options.separator_shapes = atlas_separators == "straight" ? GCP::Separator_shapes::STRAIGHT_ONLY
                                           : atlas_separators == "bent"   ? GCP::Separator_shapes::BENT_ONLY
                                                                          : GCP::Separator_shapes::STRAIGHT_THEN_BENT;
  for(const char* name : {"--form", "--atlas", "--atlas-forms", "--atlas-search-length", "--atlas-separators", "--geometry-image",
                           "--exact-complex-structure", "--laplacian"})
    if(app.count(name) > 0)
      options.holomorphic_form_options.push_back(name);
  if(app.count("--angle-optimization") > 0)
    options.genus_zero_options.push_back("--angle-optimization");
  // The atlas needs a form with simple, well-spread zeros, and the punched
  // mesh was judged by its most uniform form: use that one.
  if((options.atlas || options.auto_holes > 0) && app.count("--form") == 0)
    options.form = "optimal";

#if defined(CGAL_GCP_HAS_HYPRE)
  // MPI for hypre, once for the process (it cannot start again once
  // finalized, and --components all maps several meshes), unless it runs
  // already (under mpirun).
  std::optional<GCP::Mpi_environment> mpi;
  if(options.solver == "amg")
    mpi.emplace();
  // Started with mpirun -np N: rank 0 runs everything, the other ranks take
  // part in its AMG setups and solves, until it is done.
  int rank = 0;
  if(mpi && GCP::Mpi_environment::is_running())
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if(rank != 0)
    return GCP::Hypre_amg_solver_traits(MPI_COMM_WORLD).serve() ? Exit::success : Exit::invalid_input;
  const Release_mpi_ranks release_ranks{mpi.has_value()};
#endif
  nlohmann::json report;
  report["input"]["file"] = options.input.file;
  int status = Exit::invalid_input;
  try
  {
    std::vector<gcparam::Input_mesh<Mesh> > meshes;
    status = gcparam::read_input(options.input, meshes, report);
#if defined(CGAL_GCP_HAS_HYPRE)
    // --solver auto starts MPI only for a mesh it gives the AMG solver.
    if(!mpi && options.solver == "auto" &&
       std::any_of(meshes.begin(), meshes.end(), [](const gcparam::Input_mesh<Mesh>& m) { return auto_picks_amg(m.mesh); }))
      mpi.emplace();
#endif
    if(status == Exit::success)
      status = run_meshes(meshes, options, report);
  }
  catch(const Output_error& e)
  {
    std::cerr << "gcparam: " << e.what() << "\n";
    report["status"] = "I/O error";
    report["message"] = e.what();
    status = Exit::io;
  }
  catch(const std::bad_alloc&)
  {
    std::cerr << "gcparam: out of memory\n";
    report["status"] = "Out of memory";
    status = Exit::invalid_input;
  }
  catch(const std::exception& e)
  {
    std::cerr << "gcparam: internal error: " << e.what() << "\n";
    report["status"] = "Internal error";
    report["message"] = e.what();
    status = Exit::invalid_input;
  }
  if(!options.report.empty())
  {
    try
    {
      write_report_file(options.report, report);
      std::cout << "report written to " << options.report << "\n";
    }
    catch(const Output_error& e)
    {
      std::cerr << "gcparam: " << e.what() << "\n";
      return Exit::io;
    }
  }
  return status;
}
