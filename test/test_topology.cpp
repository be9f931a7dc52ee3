// Exact topology: tree-cotree, generators, integer cocycles, intersection
// form, symplectic basis and cut graph, on every valid mesh of data/ and on
// generated tori, for Surface_mesh and Polyhedron_3.

#include <CGAL/Global_conformal_parameterization/Surface_topology.h>
#include <CGAL/Global_conformal_parameterization/make_surfaces.h>
#include <CGAL/Global_conformal_parameterization/modify_topology.h>
#include <CGAL/Global_conformal_parameterization/punch_holes.h>
#include <CGAL/Global_conformal_parameterization/seam_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/Seam_mesh.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh_parameterization/Barycentric_mapping_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <map>
#include <set>
#include <string>

namespace GCP = CGAL::Global_conformal_parameterization;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Surface_mesh;
typedef CGAL::Polyhedron_3<Kernel> Polyhedron;

namespace {

struct Known_mesh
{
  const char* file;
  int genus;
  std::size_t boundary_loops;
};

const Known_mesh known_meshes[] = {
  {"sphere.obj", 0, 0},      {"spot.obj", 0, 0},        {"torus.obj", 1, 0},
  {"kitten.off", 1, 0},      {"eight.off", 2, 0},       {"double-torus.obj", 2, 0},
  {"boot.obj", 12, 0},       {"half-torus.obj", 0, 2},  {"chipped-torus.obj", 1, 1},
  {"eight-hole.off", 2, 1},  {"face.obj", 0, 1}};

template <class Mesh>
Mesh read_mesh(const std::string& name)
{
  Mesh tm;
  const std::string path = std::string(GCP_DATA_DIR) + "/" + name;
  REQUIRE(CGAL::IO::read_polygon_mesh(path, tm));
  return tm;
}

// Every invariant the topology promises, checked through the public API.
template <class Mesh>
void check_topology(const Mesh& tm, int expected_genus, std::size_t expected_boundary_loops)
{
  typedef boost::graph_traits<Mesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;

  GCP::Surface_topology<Mesh> topology(tm);
  REQUIRE(topology.is_valid());
  const std::size_t V = num_vertices(tm), E = num_edges(tm), F = num_faces(tm);
  CHECK(topology.number_of_vertices() == V);
  CHECK(topology.number_of_edges() == E);
  CHECK(topology.number_of_faces() == F);
  CHECK(topology.genus() == expected_genus);
  CHECK(topology.number_of_boundary_loops() == expected_boundary_loops);
  CHECK(topology.euler_characteristic() == 2 - 2 * expected_genus - (long long)(expected_boundary_loops));

  const bool closed = expected_boundary_loops == 0;
  const std::size_t rank = closed ? 2 * expected_genus : 2 * expected_genus + expected_boundary_loops - 1;
  CHECK(topology.number_of_primal_tree_edges() == V - 1);
  CHECK(topology.number_of_dual_tree_edges() == (closed ? F - 1 : F));
  REQUIRE(topology.number_of_generators() == rank);

  // Turning around each vertex meets each of its edges once: every edge is
  // met twice in all, from its two ends, and leads to its other end.
  {
    const GCP::internal::Indexed_mesh& m = topology.data().mesh;
    std::vector<int> meetings(m.number_of_edges, 0);
    bool leads_to_other_end = true;
    for(std::size_t v = 0; v < m.number_of_vertices; ++v)
      m.for_each_vertex_neighbor(int(v), [&](int w, int e) {
        ++meetings[std::size_t(e)];
        const std::array<int, 2>& ends = m.edge_vertices[std::size_t(e)];
        leads_to_other_end = leads_to_other_end && ((ends[0] == int(v) && ends[1] == w) || (ends[1] == int(v) && ends[0] == w));
      });
    CHECK(leads_to_other_end);
    CHECK(std::count(meetings.begin(), meetings.end(), 2) == std::ptrdiff_t(m.number_of_edges));
  }

  // Generators are simple closed loops of existing halfedges.
  std::vector<std::vector<halfedge_descriptor> > loops;
  for(std::size_t k = 0; k < rank; ++k)
  {
    loops.push_back(topology.generator(k));
    const std::vector<halfedge_descriptor>& loop = loops.back();
    REQUIRE(!loop.empty());
    std::set<typename GT::vertex_descriptor> visited;
    bool connected = true;
    for(std::size_t i = 0; i < loop.size(); ++i)
    {
      connected = connected && target(loop[i], tm) == source(loop[(i + 1) % loop.size()], tm);
      visited.insert(source(loop[i], tm));
    }
    CHECK(connected);
    CHECK(visited.size() == loop.size());
    CHECK(topology.generator_length(k) > 0.);
  }

  // Cocycles: integer values in {-1, 0, 1}, closed on every face, dual to the loops.
  std::map<edge_descriptor, int> values;
  auto value_map = boost::make_assoc_property_map(values);
  // The map's keys are the edges as edges(tm) lists them, whose halfedge()
  // is the canonical one (for Surface_mesh, edge(h, tm) remembers h).
  auto along = [&](halfedge_descriptor h) {
    const auto it = values.find(edge(h, tm));
    return halfedge(it->first, tm) == h ? it->second : -it->second;
  };
  for(std::size_t k = 0; k < rank; ++k)
  {
    values.clear();
    topology.cocycle(k, value_map);
    REQUIRE(values.size() == E);
    bool in_range = true, closed_on_faces = true;
    for(const auto& ev : values)
      in_range = in_range && ev.second >= -1 && ev.second <= 1;
    for(auto f : faces(tm))
    {
      int sum = 0;
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
        sum += along(h);
      closed_on_faces = closed_on_faces && sum == 0;
    }
    CHECK(in_range);
    CHECK(closed_on_faces);
    for(std::size_t j = 0; j < rank; ++j)
    {
      int period = 0;
      for(halfedge_descriptor h : loops[j])
        period += along(h);
      CHECK(period == (j == k ? 1 : 0));
    }
    // The support that the solvers read the cocycle along: every edge where
    // it is non-zero, each once.
    std::vector<int> support = topology.data().cocycle_supports[k];
    const std::vector<signed char>& zeta = topology.data().cocycles[k];
    std::sort(support.begin(), support.end());
    CHECK(std::adjacent_find(support.begin(), support.end()) == support.end());
    CHECK(std::size_t(std::count_if(support.begin(), support.end(), [&](int e) { return zeta[std::size_t(e)] != 0; })) ==
          std::size_t(zeta.size() - std::size_t(std::count(zeta.begin(), zeta.end(), 0))));
  }

  // Intersection form and symplectic basis (closed meshes).
  if(closed)
  {
    typedef typename GCP::Surface_topology<Mesh>::Integer_matrix Matrix;
    const Matrix& K = topology.intersection_form();
    REQUIRE(std::size_t(K.rows()) == rank);
    CHECK(K == Matrix(-K.transpose()));
    CHECK(GCP::internal::exact_determinant(K) == 1);
    REQUIRE(topology.has_symplectic_basis());
    const Matrix& P = topology.symplectic_basis();
    const int g = expected_genus;
    Matrix J = Matrix::Zero(2 * g, 2 * g);
    J.topRightCorner(g, g) = Matrix::Identity(g, g);
    J.bottomLeftCorner(g, g) = -Matrix::Identity(g, g);
    CHECK(Matrix(P.transpose() * K * P) == J);
    CHECK(GCP::internal::exact_determinant(P) * GCP::internal::exact_determinant(P) == 1);
    // The canonical cycles are dual to the symplectic cocycles.
    CHECK(Matrix(P.transpose() * topology.canonical_cycles()) == Matrix::Identity(2 * g, 2 * g));
  }
  else
  {
    CHECK(topology.intersection_form().size() == 0);
    CHECK(!topology.has_symplectic_basis());
  }
}

// Cutting along the cut graph with CGAL::Seam_mesh gives one disk, on which
// Surface_mesh_parameterization's own functions run.
void check_cut_graph_is_a_disk(const Surface_mesh& input)
{
  Surface_mesh sm = input; // the seam maps are properties of the mesh: work on a copy
  typedef Surface_mesh::Property_map<Surface_mesh::Edge_index, bool> Seam_edges;
  typedef Surface_mesh::Property_map<Surface_mesh::Vertex_index, bool> Seam_vertices;
  typedef CGAL::Seam_mesh<Surface_mesh, Seam_edges, Seam_vertices> Seam;
  typedef boost::graph_traits<Seam>::halfedge_descriptor seam_halfedge;
  Seam_edges seam_edges = sm.add_property_map<Surface_mesh::Edge_index, bool>("e:seam", false).first;
  Seam_vertices seam_vertices = sm.add_property_map<Surface_mesh::Vertex_index, bool>("v:seam", false).first;

  GCP::Surface_topology<Surface_mesh> topology(sm);
  REQUIRE(topology.is_valid());
  Seam seam_mesh(sm, seam_edges, seam_vertices);
  std::size_t added = 0;
  REQUIRE(GCP::add_cut_graph_seams(topology, seam_mesh, added) == GCP::Error_code::OK);
  auto cut = get(CGAL::dynamic_edge_property_t<bool>(), sm);
  CHECK(added == topology.cut_graph(cut));
  CHECK(seam_mesh.number_of_seam_edges() == added);
  for(auto e : edges(sm))
  {
    CHECK(get(seam_edges, e) == get(cut, e));
    if(get(cut, e))
    {
      CHECK(!is_border(e, sm));
      CHECK(get(seam_vertices, source(e, sm)));
      CHECK(get(seam_vertices, target(e, sm)));
    }
  }
  // A second call would mark the seams twice: refused (a disk has none: nothing to mark again).
  std::size_t again = 0;
  CHECK(GCP::add_cut_graph_seams(topology, seam_mesh, again) == (added > 0 ? GCP::Error_code::ERROR_WRONG_PARAMETER : GCP::Error_code::OK));
  CHECK(again == 0);

  // The counts Seam_mesh reports are those of its halfedge structure.
  CHECK(std::size_t(num_halfedges(seam_mesh)) == std::size_t(std::distance(halfedges(seam_mesh).begin(),
                                                                           halfedges(seam_mesh).end())));
  CHECK(std::size_t(num_halfedges(seam_mesh)) == 2 * std::size_t(num_edges(seam_mesh)));
  const long long chi = (long long)(num_vertices(seam_mesh)) - (long long)(num_edges(seam_mesh)) +
                        (long long)(num_faces(seam_mesh));
  CHECK(chi == 1);
  std::size_t border_cycles = 0;
  std::set<seam_halfedge> seen;
  for(auto h : halfedges(seam_mesh))
  {
    if(!is_border(h, seam_mesh) || seen.count(h))
      continue;
    ++border_cycles;
    for(auto c : CGAL::halfedges_around_face(h, seam_mesh))
      seen.insert(c);
  }
  CHECK(border_cycles == 1);

  // Tutte's embedding onto a circle (Surface_mesh_parameterization) of the
  // seam mesh: a disk, so SMP succeeds and no face turns over. Not on a
  // sphere, whose cut is one edge: a border of two edges is no polygon.
  if(seen.size() < 3)
  {
    CHECK((topology.is_closed() && topology.genus() == 0));
    return;
  }
  typedef Surface_mesh::Property_map<Surface_mesh::Halfedge_index, Kernel::Point_2> Seam_uv;
  Seam_uv uv = sm.add_property_map<Surface_mesh::Halfedge_index, Kernel::Point_2>("h:seam_uv").first;
  const seam_halfedge border = CGAL::Polygon_mesh_processing::longest_border(seam_mesh).first;
  REQUIRE(border != seam_halfedge());
  typedef CGAL::Surface_mesh_parameterization::Circular_border_uniform_parameterizer_3<Seam> Circle;
  typedef CGAL::Surface_mesh_parameterization::Barycentric_mapping_parameterizer_3<Seam, Circle> Tutte;
  REQUIRE(CGAL::Surface_mesh_parameterization::parameterize(seam_mesh, Tutte(), border, uv) ==
          CGAL::Surface_mesh_parameterization::OK);
  std::size_t flipped = 0;
  for(auto f : faces(seam_mesh))
  {
    const seam_halfedge h = halfedge(f, seam_mesh);
    // The UV of a seam mesh vertex is stored on one halfedge of the mesh.
    const auto point = [&](seam_halfedge c) { return get(uv, target(c, seam_mesh)); };
    flipped += CGAL::orientation(point(h), point(next(h, seam_mesh)), point(next(next(h, seam_mesh), seam_mesh))) !=
                   CGAL::LEFT_TURN ? 1 : 0;
  }
  CHECK(flipped == 0);

  // Pruned: every vertex of the cut graph that is not on the border has cut degree >= 2.
  std::map<Surface_mesh::Vertex_index, int> degree;
  for(auto e : edges(sm))
    if(get(seam_edges, e))
    {
      ++degree[source(e, sm)];
      ++degree[target(e, sm)];
    }
  if(topology.genus() > 0 || topology.number_of_boundary_loops() > 1)
    for(const auto& vd : degree)
      if(!is_border(vd.first, sm))
        CHECK(vd.second >= 2);
}

// The cut graph as pairs of vertex positions (in the order of vertices(tm)).
template <class Mesh>
std::set<std::pair<std::size_t, std::size_t> > cut_edge_set(const Mesh& tm, const GCP::Surface_topology<Mesh>& topology)
{
  auto cut = get(CGAL::dynamic_edge_property_t<bool>(), tm);
  topology.cut_graph(cut);
  auto position = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  std::size_t i = 0;
  for(auto v : vertices(tm))
    put(position, v, i++);
  std::set<std::pair<std::size_t, std::size_t> > result;
  for(auto e : edges(tm))
    if(get(cut, e))
    {
      const std::size_t a = get(position, source(e, tm)), b = get(position, target(e, tm));
      result.insert(std::make_pair(std::min(a, b), std::max(a, b)));
    }
  return result;
}

} // namespace

TEST_CASE("Exact topology of every valid data mesh", "[topology]")
{
  for(const Known_mesh& known : known_meshes)
  {
    SECTION(known.file)
    {
      const Surface_mesh sm = read_mesh<Surface_mesh>(known.file);
      check_topology(sm, known.genus, known.boundary_loops);
      check_cut_graph_is_a_disk(sm);
    }
  }
}

TEST_CASE("Exact topology of generated tori and planar domains", "[topology]")
{
  Surface_mesh sm;
  REQUIRE(GCP::make_torus_of_revolution(2., 1., 32, 16, sm));
  check_topology(sm, 1, 0);
  check_cut_graph_is_a_disk(sm);

  GCP::Grid_triangulation irregular;
  irregular.jitter = 0.3;
  irregular.random_diagonals = true;
  REQUIRE(GCP::make_torus_of_revolution(2., 1., 40, 20, sm, irregular));
  check_topology(sm, 1, 0);
  check_cut_graph_is_a_disk(sm);

  REQUIRE(GCP::make_planar_annulus(1., 2., 6, 32, sm));
  check_topology(sm, 0, 2);
  check_cut_graph_is_a_disk(sm);

  REQUIRE(GCP::make_planar_disk(1., 6, sm));
  check_topology(sm, 0, 1);
  check_cut_graph_is_a_disk(sm);
}

TEST_CASE("The radix order of loop lengths is a stable sort by decreasing length", "[topology]")
{
  std::mt19937 random(3);
  std::uniform_int_distribution<int> small(0, 20);
  std::uniform_real_distribution<double> spread(0., 1e6);
  for(int trial = 0; trial < 4; ++trial)
  {
    // Many ties (small integers), zeros, and values spread over many binades.
    std::vector<double> weight(trial == 0 ? 0 : 5000 * trial);
    for(std::size_t i = 0; i < weight.size(); ++i)
      weight[i] = (i % 3 == 0) ? double(small(random)) : spread(random) * std::pow(10., -double(small(random)));
    std::vector<int> expected(weight.size());
    std::iota(expected.begin(), expected.end(), 0);
    std::stable_sort(expected.begin(), expected.end(), [&](int a, int b) { return weight[a] > weight[b]; });
    CHECK(GCP::internal::decreasing_order(weight) == expected);
  }
}

TEST_CASE("Surface_mesh and Polyhedron_3 give identical topology", "[topology]")
{
  for(const char* name : {"eight.off", "double-torus.obj", "chipped-torus.obj", "torus.obj"})
  {
    SECTION(name)
    {
      const Surface_mesh sm = read_mesh<Surface_mesh>(name);
      const Polyhedron poly = read_mesh<Polyhedron>(name);
      GCP::Surface_topology<Surface_mesh> a(sm);
      GCP::Surface_topology<Polyhedron> b(poly);
      REQUIRE(a.is_valid());
      REQUIRE(b.is_valid());
      CHECK(a.genus() == b.genus());
      REQUIRE(a.number_of_generators() == b.number_of_generators());
      for(std::size_t k = 0; k < a.number_of_generators(); ++k)
      {
        CHECK(a.generator(k).size() == b.generator(k).size());
        CHECK(a.generator_length(k) == b.generator_length(k));
      }
      CHECK(a.intersection_form() == b.intersection_form());
      CHECK(a.symplectic_basis() == b.symplectic_basis());
      CHECK(cut_edge_set(sm, a) == cut_edge_set(poly, b));
    }
  }
}

TEST_CASE("Greedy loops are shorter than breadth-first loops", "[topology]")
{
  for(const char* name : {"eight.off", "kitten.off", "boot.obj"})
  {
    SECTION(name)
    {
      const Surface_mesh sm = read_mesh<Surface_mesh>(name);
      GCP::Topology_options bfs;
      bfs.strategy = GCP::Tree_cotree_strategy::BREADTH_FIRST;
      GCP::Surface_topology<Surface_mesh> greedy(sm), breadth_first(sm, bfs);
      REQUIRE(greedy.is_valid());
      REQUIRE(breadth_first.is_valid());
      check_topology(sm, greedy.genus(), 0);
      double total_greedy = 0., total_bfs = 0.;
      for(std::size_t k = 0; k < greedy.number_of_generators(); ++k)
      {
        total_greedy += greedy.generator_length(k);
        total_bfs += breadth_first.generator_length(k);
      }
      CHECK(total_greedy < total_bfs);
      CHECK(breadth_first.intersection_form().rows() == greedy.intersection_form().rows());
      CHECK(GCP::internal::exact_determinant(breadth_first.intersection_form()) == 1);
    }
  }
}

TEST_CASE("Invalid input and parameters are reported, not asserted", "[topology]")
{
  Surface_mesh empty;
  GCP::Surface_topology<Surface_mesh> none(empty);
  CHECK(none.error_code() == GCP::Error_code::ERROR_EMPTY_MESH);
  CHECK(!none.error_message().empty());

  Surface_mesh sm;
  REQUIRE(GCP::make_torus_of_revolution(2., 1., 8, 6, sm));
  GCP::Topology_options far;
  far.base_vertex = num_vertices(sm);
  GCP::Surface_topology<Surface_mesh> out_of_range(sm, far);
  CHECK(out_of_range.error_code() == GCP::Error_code::ERROR_WRONG_PARAMETER);
}

TEST_CASE("Punching holes adds one boundary loop per hole and keeps the genus", "[topology]")
{
  for(const char* name : {"torus.obj", "eight.off", "sphere.obj"})
  {
    SECTION(name)
    {
      const Surface_mesh sm = read_mesh<Surface_mesh>(name);
      GCP::Surface_topology<Surface_mesh> before(sm);
      REQUIRE(before.is_valid());
      // Three seeds far apart: the first vertex and the two farthest from it in turn.
      std::vector<Surface_mesh::Vertex_index> seeds{*vertices(sm).begin()};
      for(int k = 0; k < 2; ++k)
      {
        auto best = seeds.front();
        double best_distance = -1.;
        for(auto v : vertices(sm))
        {
          double nearest = std::numeric_limits<double>::infinity();
          for(auto s : seeds)
            nearest = std::min(nearest, CGAL::squared_distance(sm.point(v), sm.point(s)));
          if(nearest > best_distance) { best_distance = nearest; best = v; }
        }
        seeds.push_back(best);
      }
      const std::size_t faces_before = faces(sm).size(), vertices_before = vertices(sm).size();
      Surface_mesh punched;
      const GCP::Hole_punching_result r = GCP::punch_holes(sm, seeds, 0., punched);
      REQUIRE(r.code == GCP::Error_code::OK);
      CHECK(faces(sm).size() == faces_before); // the input is untouched
      CHECK(vertices(sm).size() == vertices_before);
      CHECK(r.removed_faces > 0);
      GCP::Surface_topology<Surface_mesh> after(punched);
      REQUIRE(after.is_valid());
      CHECK(after.genus() == before.genus());
      CHECK(after.number_of_boundary_loops() == 3);
      CHECK(after.euler_characteristic() == before.euler_characteristic() - 3);

      // A larger radius removes more faces, still three holes.
      const double edge = std::sqrt(CGAL::squared_distance(sm.point(seeds[0]), sm.point(source(halfedge(seeds[0], sm), sm))));
      Surface_mesh wider;
      const GCP::Hole_punching_result w = GCP::punch_holes(sm, seeds, 2.5 * edge, wider);
      REQUIRE(w.code == GCP::Error_code::OK);
      CHECK(w.removed_faces > r.removed_faces);
      GCP::Surface_topology<Surface_mesh> wider_topology(wider);
      CHECK(wider_topology.number_of_boundary_loops() == 3);
      CHECK(wider_topology.genus() == before.genus());
    }
  }
  Surface_mesh sm, out;
  REQUIRE(GCP::make_torus_of_revolution(2., 1., 16, 8, sm));
  std::vector<Surface_mesh::Vertex_index> none;
  CHECK(GCP::punch_holes(sm, none, -1., out).code == GCP::Error_code::ERROR_WRONG_PARAMETER);
  // Misuse: a seed of another mesh (here an index past the end), the input as output.
  const std::vector<Surface_mesh::Vertex_index> foreign{*vertices(sm).begin(),
                                                        Surface_mesh::Vertex_index(num_vertices(sm) + 5)};
  const GCP::Hole_punching_result r = GCP::punch_holes(sm, foreign, 0., out);
  CHECK(r.code == GCP::Error_code::ERROR_WRONG_PARAMETER);
  CHECK(r.message.find("seed 1") != std::string::npos);
  const std::size_t faces_before = num_faces(sm);
  CHECK(GCP::punch_holes(sm, none, 0., sm).code == GCP::Error_code::ERROR_WRONG_PARAMETER);
  CHECK(num_faces(sm) == faces_before);
  CHECK(GCP::modify_topology(sm, sm).code == GCP::Error_code::ERROR_WRONG_PARAMETER);
  CHECK(num_faces(sm) == faces_before);
  // Its options as named parameters are read, and refused out of range.
  CHECK(GCP::modify_topology(sm, out, GCP::parameters::max_holes(-1)).code == GCP::Error_code::ERROR_WRONG_PARAMETER);
  CHECK(GCP::modify_topology(sm, out, GCP::parameters::separation(0.5)).code == GCP::Error_code::ERROR_WRONG_PARAMETER);
  CHECK(GCP::modify_topology(sm, out, GCP::parameters::relative_radius(-1.)).code ==
        GCP::Error_code::ERROR_WRONG_PARAMETER);
  CHECK(GCP::modify_topology(sm, out, GCP::parameters::form_evaluations(0)).code ==
        GCP::Error_code::ERROR_WRONG_PARAMETER);
}

TEST_CASE("Misuse: add_cut_graph_seams refuses another mesh and an invalid topology", "[topology][misuse]")
{
  typedef Surface_mesh::Property_map<Surface_mesh::Edge_index, bool> Seam_edges;
  typedef Surface_mesh::Property_map<Surface_mesh::Vertex_index, bool> Seam_vertices;
  typedef CGAL::Seam_mesh<Surface_mesh, Seam_edges, Seam_vertices> Seam;
  Surface_mesh sm, other;
  REQUIRE(GCP::make_torus_of_revolution(2., 1., 16, 8, sm));
  other = sm;
  Seam_edges edges_of_other = other.add_property_map<Surface_mesh::Edge_index, bool>("e:seam", false).first;
  Seam_vertices vertices_of_other = other.add_property_map<Surface_mesh::Vertex_index, bool>("v:seam", false).first;
  Seam seam_of_other(other, edges_of_other, vertices_of_other);
  const GCP::Surface_topology<Surface_mesh> topology(sm);
  REQUIRE(topology.is_valid());
  std::size_t added = 7;
  CHECK(GCP::add_cut_graph_seams(topology, seam_of_other, added) == GCP::Error_code::ERROR_WRONG_PARAMETER);
  CHECK(added == 7);
  CHECK(seam_of_other.number_of_seam_edges() == 0);
  GCP::Topology_options bad;
  bad.base_vertex = num_vertices(sm);
  const GCP::Surface_topology<Surface_mesh> invalid(sm, bad);
  REQUIRE(invalid.error_code() == GCP::Error_code::ERROR_WRONG_PARAMETER);
  Seam_edges seam_edges = sm.add_property_map<Surface_mesh::Edge_index, bool>("e:seam", false).first;
  Seam_vertices seam_vertices = sm.add_property_map<Surface_mesh::Vertex_index, bool>("v:seam", false).first;
  Seam seam_mesh(sm, seam_edges, seam_vertices);
  CHECK(GCP::add_cut_graph_seams(invalid, seam_mesh, added) == GCP::Error_code::ERROR_WRONG_PARAMETER);
  CHECK(seam_mesh.number_of_seam_edges() == 0);
  auto cut = get(CGAL::dynamic_edge_property_t<bool>(), sm);
  CHECK(invalid.cut_graph(cut) == 0);
}

TEST_CASE("Automatic topology modification makes the map of spot more uniform", "[topology]")
{
  const Surface_mesh sm = read_mesh<Surface_mesh>("spot.obj");
  std::vector<Kernel::Point_3> points_before;
  for(auto v : vertices(sm))
    points_before.push_back(sm.point(v));
  GCP::Topology_modification_options options;
  options.max_holes = 3;
  Surface_mesh out;
  const auto r = GCP::modify_topology(sm, out, options);
  REQUIRE(r.code == GCP::Error_code::OK);

  // The input is untouched.
  REQUIRE(vertices(sm).size() == points_before.size());
  std::size_t i = 0;
  for(auto v : vertices(sm))
    CHECK(sm.point(v) == points_before[i++]);

  // Each kept step lowers the non-uniformity; the first step of a sphere punches two holes.
  REQUIRE(r.holes_punched() >= 2);
  REQUIRE(r.non_uniformity.size() == r.methods.size());
  REQUIRE(r.non_uniformity.size() >= 2);
  CHECK(r.methods.front() == GCP::Map_method::SPHERE);
  CHECK(r.methods.back() == GCP::Map_method::HOLOMORPHIC_FORM);
  // The sphere map reports the same measure of its chord triangles (on a
  // copy of the mesh, whose other face order moves the dipoles a little),
  // large for spot, small for a round sphere.
  auto sphere = get(CGAL::dynamic_vertex_property_t<Kernel::Point_3>(), sm);
  const GCP::Genus_zero_map_result spot_map = GCP::conformal_map_to_sphere(sm, sphere);
  REQUIRE(spot_map.code == GCP::Error_code::OK);
  CHECK_THAT(spot_map.distortion.log_area_scale_std, Catch::Matchers::WithinRel(r.non_uniformity.front(), 1e-4));
  CHECK(spot_map.distortion.area_scale_min < spot_map.distortion.area_scale_max);
  const Surface_mesh round = read_mesh<Surface_mesh>("sphere.obj");
  auto round_image = get(CGAL::dynamic_vertex_property_t<Kernel::Point_3>(), round);
  const GCP::Genus_zero_map_result round_map = GCP::conformal_map_to_sphere(round, round_image);
  REQUIRE(round_map.code == GCP::Error_code::OK);
  CHECK(round_map.distortion.log_area_scale_std < 0.05);
  CHECK(spot_map.distortion.log_area_scale_std > 1.);
  for(std::size_t k = 1; k < r.non_uniformity.size(); ++k)
    CHECK(r.non_uniformity[k] < r.non_uniformity[k - 1]);
  CHECK(r.non_uniformity.back() < r.non_uniformity.front());
  // One hole leaves a disk, less uniform than the sphere: why the first step punches two.
  CHECK(r.intermediate_disk_non_uniformity > r.non_uniformity.front());
  if(r.stop == GCP::Topology_modification_stop::NO_IMPROVEMENT)
    CHECK(!(r.rejected_non_uniformity < r.non_uniformity.back()));

  // A valid genus-0 mesh with one boundary loop per hole, and the removed faces only.
  GCP::Surface_topology<Surface_mesh> topology(out);
  REQUIRE(topology.is_valid());
  CHECK(topology.genus() == 0);
  CHECK(topology.number_of_boundary_loops() == r.holes_punched());
  REQUIRE(r.removed_faces.size() == r.holes_punched());
  std::size_t removed = 0;
  for(std::size_t n : r.removed_faces)
  {
    CHECK(n > 0);
    removed += n;
  }
  CHECK(faces(out).size() + removed == faces(sm).size());

  // Seeds are vertices of the input, farther apart than a hole radius.
  for(std::size_t a = 0; a < r.seeds.size(); ++a)
  {
    CHECK(std::find(points_before.begin(), points_before.end(), r.seeds[a]) != points_before.end());
    for(std::size_t b = 0; b < a; ++b)
      CHECK(CGAL::squared_distance(r.seeds[a], r.seeds[b]) > CGAL::square(r.radius));
  }

  // The last value is the distortion of the most uniform form of the output.
  GCP::Holomorphic_one_forms<Surface_mesh> forms(out);
  REQUIRE(forms.is_valid());
  auto uv = get(CGAL::dynamic_halfedge_property_t<Kernel::Point_2>(), out);
  GCP::Map_distortion d;
  REQUIRE(forms.integrate(forms.most_uniform_form(options.form_evaluations), uv, d) == GCP::Error_code::OK);
  CHECK_THAT(d.log_area_scale_std, Catch::Matchers::WithinRel(r.non_uniformity.back(), 1e-9));

  // Polyhedron_3 punches the same holes.
  const Polyhedron poly = read_mesh<Polyhedron>("spot.obj");
  Polyhedron poly_out;
  const auto p = GCP::modify_topology(poly, poly_out, options);
  REQUIRE(p.code == GCP::Error_code::OK);
  REQUIRE(p.seeds.size() == r.seeds.size());
  for(std::size_t k = 0; k < p.seeds.size(); ++k)
    CHECK(p.seeds[k] == r.seeds[k]);
  REQUIRE(p.non_uniformity.size() == r.non_uniformity.size());
  for(std::size_t k = 0; k < p.non_uniformity.size(); ++k)
    CHECK_THAT(p.non_uniformity[k], Catch::Matchers::WithinRel(r.non_uniformity[k], 1e-9));
  CHECK(faces(poly_out).size() == faces(out).size());
}

TEST_CASE("Automatic topology modification stops without a gain, and rejects bad input", "[topology]")
{
  // A round sphere is mapped uniformly: two holes only make it worse.
  const Surface_mesh sphere = read_mesh<Surface_mesh>("sphere.obj");
  Surface_mesh out;
  GCP::Topology_modification_options options;
  auto r = GCP::modify_topology(sphere, out, options);
  REQUIRE(r.code == GCP::Error_code::OK);
  CHECK(r.stop == GCP::Topology_modification_stop::NO_IMPROVEMENT);
  CHECK(r.holes_punched() == 0);
  CHECK(r.rejected_non_uniformity > r.non_uniformity.front());
  CHECK(faces(out).size() == faces(sphere).size());
  CHECK(GCP::Surface_topology<Surface_mesh>(out).is_closed());

  // A closed genus-0 mesh needs two holes for a step.
  options.max_holes = 1;
  r = GCP::modify_topology(sphere, out, options);
  CHECK(r.code == GCP::Error_code::OK);
  CHECK(r.stop == GCP::Topology_modification_stop::MAX_HOLES);
  CHECK(r.holes_punched() == 0);
  CHECK(r.non_uniformity.size() == 1);

  // A hole wider than a thin tube cuts it instead of adding a boundary loop.
  Surface_mesh tube;
  REQUIRE(GCP::make_torus_of_revolution(2., 0.1, 48, 6, tube));
  options.max_holes = 1;
  options.relative_radius = 0.1;
  r = GCP::modify_topology(tube, out, options);
  CHECK(r.code == GCP::Error_code::OK);
  CHECK(r.stop == GCP::Topology_modification_stop::HOLE_NOT_A_DISK);
  CHECK(r.holes_punched() == 0);
  CHECK(faces(out).size() == faces(tube).size());

  const GCP::Topology_modification_options defaults;
  for(int bad = 0; bad < 4; ++bad)
  {
    options = defaults;
    if(bad == 0) options.max_holes = -1;
    if(bad == 1) options.relative_radius = -0.01;
    if(bad == 2) options.relative_radius = std::numeric_limits<double>::quiet_NaN();
    if(bad == 3) options.separation = 0.5;
    r = GCP::modify_topology(sphere, out, options);
    CHECK(r.code == GCP::Error_code::ERROR_WRONG_PARAMETER);
    CHECK(r.stop == GCP::Topology_modification_stop::FAILED);
    CHECK(!r.message.empty());
    CHECK(faces(out).empty());
  }
  const Surface_mesh degenerate = read_mesh<Surface_mesh>("degtri_four.off");
  CHECK(GCP::modify_topology(degenerate, out).code == GCP::Error_code::ERROR_DEGENERATE_FACE);
  CHECK(GCP::modify_topology(Surface_mesh(), out).code == GCP::Error_code::ERROR_EMPTY_MESH);
}
