// gcparam's input: reading the mesh file, preparing it for the pipeline
// (polygons triangulated, unused points left out, --merge-points, --repair,
// --components), the report's "input" and "repair" entries, and the comment
// that the output files carry to say how their mesh was made from the input.

#ifndef GCPARAM_INPUT_H
#define GCPARAM_INPUT_H

#include <CGAL/Global_conformal_parameterization/IO/read_polygon_soup_file.h>
#include <CGAL/Global_conformal_parameterization/prepare_polygon_soup.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <nlohmann/json.hpp>

#include <cctype>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>
#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace gcparam {

namespace GCP = CGAL::Global_conformal_parameterization;

// The exit status of gcparam.
namespace Exit {
constexpr int success = 0;       // every map asked for was made and written
constexpr int invalid_input = 1; // the input is invalid, or no valid result
constexpr int usage = 2;         // the command line is malformed
constexpr int io = 3;            // a file cannot be read or written
} // namespace Exit

struct Input_options
{
  std::string file;
  bool repair = false;
  double merge_tolerance = -1.; // negative: no merge
  double needle_ratio = 1000.;
  std::string components;       // "", "largest" or "all"
  std::uint64_t max_memory = 0; // bytes an input may need (--max-memory); 0: no limit
};

// --max-memory: the memory an input is estimated to need, from the size of
// its file before it is read (the reader checks every count a header declares
// against the bytes left, so the file's size bounds what it allocates) and
// from its numbers of points and triangles once read, before the pipeline.
// The factors are 2-2.5 times the peak resident sizes measured on gcparam
// (the manual's gcparam section gives the measurements).
namespace Memory {
constexpr std::uint64_t per_file_byte = 12;  // reading: the file's bytes, the points and polygons
constexpr std::uint64_t per_triangle = 4096; // the pipeline of the largest map, per triangle
constexpr std::uint64_t fixed = std::uint64_t(64) << 20;

// Half of the machine's physical memory (0 where it is not known: no limit).
inline std::uint64_t default_limit()
{
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGE_SIZE)
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if(pages > 0 && page > 0)
    return std::uint64_t(pages) * std::uint64_t(page) / 2;
#endif
  return 0;
}

// Parses "SIZE" with an optional K, M, G or T suffix (powers of 1024); 0: no limit.
inline bool parse_size(const std::string& text, std::uint64_t& bytes)
{
  std::size_t digits = 0;
  while(digits < text.size() && std::isdigit(static_cast<unsigned char>(text[digits]))) ++digits;
  if(digits == 0 || digits > 15 || text.size() > digits + 1) return false;
  std::uint64_t value = std::stoull(text.substr(0, digits));
  if(digits < text.size())
  {
    const std::string units = "KMGT";
    const std::size_t unit = units.find(char(std::toupper(static_cast<unsigned char>(text[digits]))));
    if(unit == std::string::npos) return false;
    for(std::size_t k = 0; k <= unit; ++k)
    {
      if(value > (std::uint64_t(-1) >> 10)) return false;
      value <<= 10;
    }
  }
  bytes = value;
  return true;
}

inline std::string megabytes(std::uint64_t bytes) { return std::to_string((bytes + (1 << 20) - 1) >> 20) + " MiB"; }
} // namespace Memory

// A mesh to map, and the comment lines (each starting with "# ") that say
// how it was made from the input file.
template <class Mesh>
struct Input_mesh
{
  Mesh mesh;
  std::string comment;
};

inline std::string list(const std::vector<std::size_t>& values)
{
  std::ostringstream out;
  for(std::size_t i = 0; i < values.size(); ++i) out << (i ? " " : "") << values[i];
  return out.str();
}

inline bool is_identity(const std::vector<std::size_t>& map, std::size_t size)
{
  if(map.size() != size) return false;
  for(std::size_t i = 0; i < map.size(); ++i)
    if(map[i] != i) return false;
  return true;
}

// The repair steps as the report and the comment give them.
inline nlohmann::json repair_json(const Input_options& options, const GCP::Soup_preparation_report& r)
{
  nlohmann::json steps = nlohmann::json::array();
  for(const std::string& step : r.steps)
  {
    nlohmann::json s = {{"step", step}};
    if(step == "merge_points")
      s.update({{"tolerance", options.merge_tolerance}, {"merged_points", r.merged_points},
                {"faces_collapsed", r.faces_collapsed_by_merge}});
    else if(step == "remove_faces_repeating_a_vertex")
      s["removed_faces"] = r.faces_repeating_a_vertex;
    else if(step == "orient")
      s["flipped_faces"] = r.flipped_faces;
    else if(step == "split_non_manifold")
      s.update({{"non_manifold_edges", r.non_manifold_edges}, {"non_manifold_vertices", r.non_manifold_vertices},
                {"duplicated_points", r.duplicated_points}});
    else if(step == "remove_degenerate_faces")
      s.update({{"degenerate_faces", r.degenerate_faces}, {"left", r.degenerate_faces_left},
                {"faces_removed", r.faces_removed_with_degenerate_faces}});
    else if(step == "remove_needles")
      s.update({{"needle_ratio", options.needle_ratio}, {"needle_faces", r.needle_faces},
                {"left", r.needle_faces_left}, {"faces_removed", r.faces_removed_with_needles}});
    else if(step == "select_components")
      s.update({{"component_sizes", r.component_sizes},
                {"kept", options.components == "all" ? "all" : "largest"}});
    steps.push_back(s);
  }
  return {{"enabled", options.repair}, {"steps", steps}};
}

// "1 face", "2 faces".
inline std::string count(std::size_t n, const std::string& one, const std::string& many)
{
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// One sentence per step that changed something, for the terminal and the comment.
inline std::vector<std::string> repair_sentences(const Input_options& options, const GCP::Soup_preparation_report& r)
{
  std::vector<std::string> out;
  auto say = [&out](std::size_t count, const std::string& text) {
    if(count != 0) out.push_back(text);
  };
  if(options.merge_tolerance >= 0)
  {
    std::ostringstream tolerance;
    tolerance << options.merge_tolerance;
    out.push_back("--merge-points " + tolerance.str() + ": merged " + count(r.merged_points, "point", "points") +
                  ", removed " + count(r.faces_collapsed_by_merge, "face", "faces") + " they collapsed");
  }
  say(r.faces_repeating_a_vertex, "--repair: removed " + count(r.faces_repeating_a_vertex, "face", "faces") +
                                  " with a repeated vertex or fewer than three");
  say(r.flipped_faces, "--repair: flipped " + count(r.flipped_faces, "face", "faces") +
                       " to orient the surface consistently");
  say(r.duplicated_points, "--repair: split " + count(r.non_manifold_edges, "non-manifold edge", "non-manifold edges") +
                           " and " + count(r.non_manifold_vertices, "non-manifold vertex", "non-manifold vertices") +
                           ", adding " + count(r.duplicated_points, "copy", "copies") + " of their points");
  say(r.degenerate_faces, "--repair: removed " + std::to_string(r.degenerate_faces - r.degenerate_faces_left) + " of " +
                          count(r.degenerate_faces, "degenerate face", "degenerate faces") + " (" +
                          std::to_string(r.faces_removed_with_degenerate_faces) + " fewer faces)");
  say(r.needle_faces, "--repair: removed " + std::to_string(r.needle_faces - r.needle_faces_left) + " of " +
                      count(r.needle_faces, "needle face", "needle faces") + " (" +
                      std::to_string(r.faces_removed_with_needles) + " fewer faces)");
  return out;
}

// What gcparam suggests when the input is rejected without --repair.
inline std::string repair_hint(GCP::Error_code code, const Input_options& options)
{
  if(options.repair) return std::string();
  switch(code)
  {
    case GCP::Error_code::ERROR_DISCONNECTED:
      return "--components largest maps the largest component, --components all each one";
    case GCP::Error_code::ERROR_NON_MANIFOLD_EDGE: case GCP::Error_code::ERROR_NON_MANIFOLD_VERTEX:
    case GCP::Error_code::ERROR_INCONSISTENT_ORIENTATION: case GCP::Error_code::ERROR_DEGENERATE_FACE:
    case GCP::Error_code::ERROR_NON_TRIANGLE_FACE:
      return "--repair repairs this (see gcparam --help)";
    default:
      return std::string();
  }
}

inline int exit_status(GCP::Error_code code)
{
  return (code == GCP::Error_code::ERROR_FILE_NOT_FOUND || code == GCP::Error_code::ERROR_FILE_NOT_READABLE) ? Exit::io : Exit::invalid_input;
}

// Reads and prepares the input: fills `meshes` (one, or one per component
// with --components all) and the report's "input" and "repair" entries, and
// returns the exit status (success if there is something to map).
template <class Mesh>
int read_input(const Input_options& options, std::vector<Input_mesh<Mesh> >& meshes, nlohmann::json& report)
{
  typedef typename Mesh::Point Point;
  nlohmann::json& input = report["input"];
  auto reject = [&report](GCP::Error_code code, const std::string& message, const std::string& hint) {
    std::cerr << "gcparam: " << GCP::get_error_message(code) << ": " << message << "\n";
    if(!hint.empty()) std::cerr << "gcparam: " << hint << "\n";
    report["status"] = GCP::get_error_message(code);
    report["message"] = message;
    return exit_status(code);
  };

  // An input that needs more memory than --max-memory is refused before
  // the memory is asked for.
  auto too_large = [&](std::uint64_t needed, const std::string& what) {
    const std::string message = what + " needs about " + Memory::megabytes(needed) + ", more than --max-memory " +
                                Memory::megabytes(options.max_memory) + " allows";
    std::cerr << "gcparam: not enough memory: " << message << "\n";
    report["status"] = "Not enough memory";
    report["message"] = message;
    return Exit::invalid_input;
  };
  std::error_code size_error;
  const std::uintmax_t file_bytes = std::filesystem::file_size(options.file, size_error);
  if(options.max_memory != 0 && !size_error &&
     Memory::fixed + Memory::per_file_byte * std::uint64_t(file_bytes) > options.max_memory)
    return too_large(Memory::fixed + Memory::per_file_byte * std::uint64_t(file_bytes),
                     "reading " + options.file + " (" + std::to_string(file_bytes) + " bytes)");

  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  const GCP::File_read_report read = GCP::read_polygon_soup_file(options.file, points, polygons);
  input["format"] = read.format;
  input["notes"] = read.notes;
  for(const std::string& note : read.notes)
    std::cout << "note: " << note << "\n";
  if(!read.is_valid())
    return reject(read.code, read.message, std::string());
  input["file_points"] = points.size();
  input["file_faces"] = polygons.size();
  if(options.max_memory != 0)
  {
    std::uint64_t triangles = 0;
    for(const std::vector<std::size_t>& polygon : polygons)
      triangles += polygon.size() > 2 ? polygon.size() - 2 : 0;
    const std::uint64_t needed = Memory::fixed + Memory::per_file_byte * std::uint64_t(file_bytes) +
                                 Memory::per_triangle * triangles;
    if(needed > options.max_memory)
      return too_large(needed, "mapping " + std::to_string(triangles) + " triangles");
  }

  GCP::Soup_preparation_options prepare;
  prepare.repair = options.repair;
  prepare.merge_tolerance = options.merge_tolerance;
  prepare.needle_ratio = options.needle_ratio;
  prepare.components = options.components == "all" ? GCP::Component_selection::ALL
                     : (options.components == "largest" || options.repair) ? GCP::Component_selection::LARGEST
                     : GCP::Component_selection::ONLY_ONE;
  std::vector<GCP::Prepared_soup<Point> > soups;
  const GCP::Soup_preparation_report r = GCP::prepare_polygon_soup(points, polygons, soups, prepare);
  input["triangulated_faces"] = r.triangulated_faces;
  input["triangles_from_polygons"] = r.triangles_from_polygons;
  input["non_simple_faces"] = r.non_simple_faces;
  input["unused_points"] = r.unused_points;
  if(!r.steps.empty())
    report["repair"] = repair_json(options, r);

  // The comment common to every output, and the notes on the terminal.
  std::ostringstream common;
  common << "# gcparam: the mesh that was mapped, made from " << options.file << " (" << read.format << ", "
         << points.size() << " points, " << polygons.size() << " faces)\n";
  std::vector<std::string> sentences;
  if(r.triangulated_faces != 0)
    sentences.push_back("triangulated " + count(r.triangulated_faces, "face", "faces") +
                        " of more than three vertices into " + std::to_string(r.triangles_from_polygons) + " triangles" +
                        (r.non_simple_faces == 0 ? std::string()
                           : " (" + std::to_string(r.non_simple_faces) +
                             " of them not simple in projection on their plane: their shape is not kept)"));
  if(r.unused_points != 0)
    sentences.push_back("ignored " + count(r.unused_points, "point", "points") + " used by no face");
  for(const std::string& s : repair_sentences(options, r))
    sentences.push_back(s);
  for(const std::string& s : sentences)
  {
    std::cout << "note: " << s << "\n";
    common << "# " << s << "\n";
  }
  if(!r.is_valid())
    return reject(r.code, r.message, repair_hint(r.code, options));

  std::size_t total = 0;
  for(std::size_t size : r.component_sizes) total += size;
  if(r.component_sizes.size() > 1)
    std::cout << "note: " << r.component_sizes.size() << " connected components; "
              << (soups.size() > 1 ? "each is mapped on its own" : "the largest is mapped") << "\n";
  for(std::size_t k = 0; k < soups.size(); ++k)
  {
    const GCP::Prepared_soup<Point>& soup = soups[k];
    Input_mesh<Mesh> m;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(soup.points, soup.triangles, m.mesh);
    std::ostringstream comment;
    comment << common.str();
    if(r.component_sizes.size() > 1)
      comment << "# component " << k << " of " << r.component_sizes.size() << " (largest first): " << soup.triangles.size()
              << " of " << total << " triangles\n";
    // Vertex i of the mesh is point i of the soup, face f its triangle f.
    if(!is_identity(soup.input_points, points.size()))
      comment << "# input point of each vertex: " << list(soup.input_points) << "\n";
    if(!is_identity(soup.input_faces, polygons.size()))
      comment << "# input face of each face: " << list(soup.input_faces) << "\n";
    m.comment = comment.str();
    meshes.push_back(std::move(m));
  }
  return Exit::success;
}

} // namespace gcparam

#endif // GCPARAM_INPUT_H
