// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of read_polygon_soup_file() and prepare_polygon_soup(): every file
// problem gets its own code and a message naming the file; the formats'
// variants read as CGAL reads them where CGAL reads them; polygons are
// triangulated keeping their shape, unused points left out, and each repair
// reports what it did, truthfully; the input is never modified.

#include <CGAL/Global_conformal_parameterization/IO/read_polygon_soup_file.h>
#include <CGAL/Global_conformal_parameterization/prepare_polygon_soup.h>
#include <CGAL/Global_conformal_parameterization/validate.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#ifndef GCP_DATA_DIR
#error "GCP_DATA_DIR must be defined (the path of the data folder)"
#endif
#ifndef GCP_SHARED_DATA_DIR
#error "GCP_SHARED_DATA_DIR must be defined (the path of the shared data folder, which may be absent)"
#endif

namespace {

namespace GCP = CGAL::Global_conformal_parameterization;
namespace fs = std::filesystem;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3                                          Point;
typedef std::vector<Point>                                  Points;
typedef std::vector<std::vector<std::size_t> >              Polygons;
typedef GCP::Prepared_soup<Point>                           Soup;

using Catch::Matchers::Contains;

std::string data_file(const std::string& name) { return std::string(GCP_DATA_DIR) + "/" + name; }
std::string shared_file(const std::string& name) { return std::string(GCP_SHARED_DATA_DIR) + "/" + name; }

// A scratch file with the given bytes.
std::string scratch(const std::string& name, const std::string& bytes)
{
  const fs::path dir = fs::temp_directory_path() / "gcp_test_input";
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

GCP::File_read_report read(const std::string& path, Points& points, Polygons& polygons)
{
  points.clear();
  polygons.clear();
  return GCP::read_polygon_soup_file(path, points, polygons);
}

// Reads a file that must be read.
void read_ok(const std::string& path, Points& points, Polygons& polygons)
{
  const GCP::File_read_report r = read(path, points, polygons);
  INFO(path << ": " << r.message);
  REQUIRE(r.is_valid());
}

// Reads a file that must fail with `code`, leaving the ranges as they were.
std::string read_fails(const std::string& path, GCP::Error_code code)
{
  Points points(1, Point(7, 7, 7));
  Polygons polygons(1, {0, 0, 0});
  const GCP::File_read_report r = GCP::read_polygon_soup_file(path, points, polygons);
  INFO(path << ": " << r.message);
  CHECK(r.code == code);
  CHECK_THAT(r.message, Contains(path));
  CHECK(points.size() == 1);
  CHECK(polygons.size() == 1);
  return r.message;
}

std::string big_endian_32(std::uint32_t v)
{
  const char b[4] = {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  return std::string(b, 4);
}

template <class T>
std::string bytes_of(const T& v) // little-endian on the machines the tests run on
{
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  return std::string(b, sizeof(T));
}

// prepare_polygon_soup() on a copy that must come back unchanged, and the
// checks every successful result passes: each soup is valid and connected,
// and its maps lead back to the input's points and faces.
// Bitwise equal (NaN included).
bool same_points(const Points& a, const Points& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Point)) == 0;
}

GCP::Soup_preparation_report prepare(const Points& points, const Polygons& polygons, std::vector<Soup>& soups,
                                     const GCP::Soup_preparation_options& options = GCP::Soup_preparation_options())
{
  const Points points_before = points;
  const Polygons polygons_before = polygons;
  const GCP::Soup_preparation_report r = GCP::prepare_polygon_soup(points, polygons, soups, options);
  CHECK(same_points(points, points_before));
  CHECK(polygons == polygons_before);
  INFO(r.message);
  CHECK(r.input_points == points.size());
  CHECK(r.input_faces == polygons.size());
  if(!r.is_valid())
  {
    CHECK(soups.empty());
    CHECK_FALSE(r.message.empty());
    return r;
  }
  CHECK(r.message.empty());
  REQUIRE_FALSE(soups.empty());
  for(const Soup& soup : soups)
  {
    const GCP::Validation_report v = GCP::validate_polygon_soup(soup.points, soup.triangles);
    INFO(v.message);
    CHECK(v.code == GCP::Error_code::OK);
    CHECK(v.number_of_components == 1);
    REQUIRE(soup.input_points.size() == soup.points.size());
    REQUIRE(soup.input_faces.size() == soup.triangles.size());
    for(std::size_t i = 0; i < soup.points.size(); ++i)
    {
      REQUIRE(soup.input_points[i] < points.size());
      CHECK(soup.points[i] == points[soup.input_points[i]]);
    }
    // Unless collapses moved vertices, a triangle's points are corners of its input face.
    const bool collapsed = r.faces_removed_with_degenerate_faces + r.faces_removed_with_needles != 0;
    for(std::size_t f = 0; f < soup.triangles.size(); ++f)
    {
      REQUIRE(soup.input_faces[f] < polygons.size());
      if(collapsed || options.merge_tolerance >= 0.) continue;
      const std::vector<std::size_t>& corners = polygons[soup.input_faces[f]];
      for(std::size_t i : soup.triangles[f])
        CHECK(std::find(corners.begin(), corners.end(), soup.input_points[i]) != corners.end());
    }
  }
  return r;
}

GCP::Soup_preparation_options repair(GCP::Component_selection components = GCP::Component_selection::LARGEST)
{
  GCP::Soup_preparation_options o;
  o.repair = true;
  o.components = components;
  return o;
}

// Reads a data file that prepare_polygon_soup() refuses with `code` as it
// is, and returns what it does with `options`, which must succeed.
GCP::Soup_preparation_report refused_then_prepared(const std::string& name, GCP::Error_code code, Points& points,
                                                   Polygons& polygons, std::vector<Soup>& soups,
                                                   const GCP::Soup_preparation_options& options)
{
  read_ok(data_file(name), points, polygons);
  CHECK(prepare(points, polygons, soups).code == code);
  const GCP::Soup_preparation_report r = prepare(points, polygons, soups, options);
  REQUIRE(r.is_valid());
  return r;
}

std::size_t euler_characteristic(const Soup& soup)
{
  std::set<std::pair<std::size_t, std::size_t> > edges;
  for(const auto& t : soup.triangles)
    for(int k = 0; k < 3; ++k)
      edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  return soup.points.size() + soup.triangles.size() - edges.size();
}

} // namespace

// ---------------------------------------------------------------------------
// Reading.
// ---------------------------------------------------------------------------

TEST_CASE("read_polygon_soup_file: the data files read as CGAL reads them", "[input][read][data]")
{
  for(const auto& entry : fs::directory_iterator(GCP_DATA_DIR))
  {
    const std::string path = entry.path().string();
    const std::string ext = entry.path().extension().string();
    if(ext != ".off" && ext != ".obj") continue;
    Points points, cgal_points;
    Polygons polygons, cgal_polygons;
    read_ok(path, points, polygons);
    INFO(path);
    REQUIRE(CGAL::IO::read_polygon_soup(path, cgal_points, cgal_polygons));
    CHECK(points == cgal_points);
    CHECK(polygons == cgal_polygons);
  }
}

TEST_CASE("read_polygon_soup_file: each kind of problem has its code and names the file", "[input][read]")
{
  SECTION("missing")
  {
    read_fails(scratch("x", "") + "-does-not-exist.off", GCP::Error_code::ERROR_FILE_NOT_FOUND);
  }
  SECTION("a directory")
  {
    const std::string dir = (fs::temp_directory_path() / "gcp_test_input" / "folder.off").string();
    fs::create_directories(dir);
    CHECK_THAT(read_fails(dir, GCP::Error_code::ERROR_FILE_NOT_READABLE), Contains("directory"));
  }
  SECTION("empty, or only white space")
  {
    CHECK_THAT(read_fails(scratch("empty.off", ""), GCP::Error_code::ERROR_EMPTY_FILE), Contains("0 bytes"));
    read_fails(scratch("blank.obj", " \n\t\r\n"), GCP::Error_code::ERROR_EMPTY_FILE);
  }
  SECTION("unknown extension, with a guess from the contents")
  {
    const std::string off = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    CHECK_THAT(read_fails(scratch("mesh.txt", off), GCP::Error_code::ERROR_UNKNOWN_FILE_FORMAT),
               Contains("'.txt'") && Contains("look like OFF"));
    CHECK_THAT(read_fails(scratch("mesh", off), GCP::Error_code::ERROR_UNKNOWN_FILE_FORMAT), Contains("no extension"));
  }
  SECTION("a feature that is not read")
  {
    read_fails(scratch("four.off", "nOFF 4\n3 1 0\n0 0 0 0\n1 0 0 0\n0 1 0 0\n3 0 1 2\n"),
               GCP::Error_code::ERROR_UNSUPPORTED_FILE_FEATURE);
    read_fails(scratch("colour.off", "COFF BINARY\n" + big_endian_32(0) + big_endian_32(0) + big_endian_32(0)),
               GCP::Error_code::ERROR_UNSUPPORTED_FILE_FEATURE);
  }
  SECTION("syntax errors and truncated files, with the line")
  {
    CHECK_THAT(read_fails(scratch("word.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n"), GCP::Error_code::ERROR_MALFORMED_FILE),
               Contains("line 4") && Contains("'zero'"));
    CHECK_THAT(read_fails(scratch("short.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), GCP::Error_code::ERROR_MALFORMED_FILE),
               Contains("ends after 1 of the 2 faces"));
    CHECK_THAT(read_fails(scratch("header.off", "OFB\n3 1 0\n"), GCP::Error_code::ERROR_MALFORMED_FILE), Contains("OFF keyword"));
    CHECK_THAT(read_fails(scratch("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), GCP::Error_code::ERROR_MALFORMED_FILE),
               Contains("line 4") && Contains("from 1"));
    read_fails(scratch("header.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"), GCP::Error_code::ERROR_MALFORMED_FILE);
    read_fails(scratch("garbage.obj", std::string("\x7f\x01\x02garbage\xff\xfe", 12)), GCP::Error_code::ERROR_MALFORMED_FILE);
  }
  SECTION("indices out of range")
  {
    CHECK_THAT(read_fails(scratch("index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"), GCP::Error_code::ERROR_INVALID_VERTEX_INDEX),
               Contains("vertex 3") && Contains("0 to 2"));
    read_fails(scratch("negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"), GCP::Error_code::ERROR_INVALID_VERTEX_INDEX);
    CHECK_THAT(read_fails(scratch("back.obj", "v 0 0 0\nv 1 0 0\nf -1 -2 -3\n"), GCP::Error_code::ERROR_INVALID_VERTEX_INDEX),
               Contains("only 2 were defined"));
    read_fails(scratch("beyond.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"), GCP::Error_code::ERROR_INVALID_VERTEX_INDEX);
  }
}

// CGAL 5.5's readers allocate what a header declares (48 GB for the OFF
// header below, 16 GB for the PLY list): the counts are checked against the
// bytes of the file first.
TEST_CASE("read_polygon_soup_file: counts larger than the file are refused before any allocation", "[input][read]")
{
  CHECK_THAT(read_fails(scratch("huge.off", "OFF\n999999999 999999999 0\n0 0 0\n"), GCP::Error_code::ERROR_MALFORMED_FILE),
             Contains("declares 999999999 vertices") && Contains("line 2"));
  CHECK_THAT(read_fails(scratch("huge_faces.off", "OFF\n3 999999999 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                        GCP::Error_code::ERROR_MALFORMED_FILE), Contains("999999999 faces"));
  read_fails(scratch("negative_count.off", "OFF\n-5 3 0\n0 0 0\n"), GCP::Error_code::ERROR_MALFORMED_FILE);
  read_fails(scratch("huge_polygon.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2000000000 0 1 2\n"), GCP::Error_code::ERROR_MALFORMED_FILE);
  read_fails(scratch("huge_binary.off", "OFF BINARY\n" + big_endian_32(2000000000) + big_endian_32(2000000000) +
                                        big_endian_32(0) + std::string(100, '\0')), GCP::Error_code::ERROR_MALFORMED_FILE);
  read_fails(scratch("negative_binary.off", "OFF BINARY\n" + big_endian_32(0xffffffffu) + big_endian_32(0xffffffffu) +
                                            big_endian_32(0)), GCP::Error_code::ERROR_MALFORMED_FILE);
  const std::string ply_header = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                                 "property float y\nproperty float z\nelement face 1\n"
                                 "property list uint int vertex_indices\nend_header\n";
  CHECK_THAT(read_fails(scratch("huge_list.ply", ply_header + std::string(36, '\0') + bytes_of(std::uint32_t(4000000000u)) +
                                                 std::string(12, '\0')), GCP::Error_code::ERROR_MALFORMED_FILE),
             Contains("list of 4000000000"));
  read_fails(scratch("huge_element.ply", "ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty float x\n"
                                         "property float y\nproperty float z\nend_header\n0 0 0\n"),
             GCP::Error_code::ERROR_MALFORMED_FILE);
}

TEST_CASE("read_polygon_soup_file: OFF as Geomview defines it", "[input][read][off]")
{
  Points points;
  Polygons polygons;
  const Polygons expected = {{0, 1, 2}, {0, 2, 3, 1}};
  SECTION("faces over several lines, comments, colours after a face, counts on the keyword line")
  {
    read_ok(scratch("lines.off", "OFF 4 2 0 # counts\n# a comment\n0 0 0\n1 0 0 # x\n0 1 0\n0 0 1\n"
                                 "3 0\n1\n2\n4 0 2 3\n  1 255 0 0\n"), points, polygons);
    CHECK(polygons == expected);
    REQUIRE(points.size() == 4);
    CHECK(points[3] == Point(0, 0, 1));
    const GCP::File_read_report r = read(scratch("lines.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0\n1 2\n4 0 2 3 1\n"),
                                         points, polygons);
    REQUIRE(r.notes.size() == 1);
    CHECK_THAT(r.notes[0], Contains("1 face records span several lines"));
  }
  SECTION("homogeneous coordinates, normals and colours of vertices, no edge count, no final newline")
  {
    read_ok(scratch("h.off", "4OFF\n4 2\n0 0 0 1\n2 0 0 2\n0 3 0 3\n0 0 4 4\n3 0 1 2\n4 0 2 3 1"), points, polygons);
    CHECK(polygons == expected);
    CHECK(points[1] == Point(1, 0, 0));
    CHECK(points[3] == Point(0, 0, 1));
    read_ok(scratch("nc.off", "CNOFF\n4 2 0\n0 0 0 0 0 1 1 0 0\n1 0 0 0 0 1\n0 1 0 0 0 1 0.5\n0 0 1 1 0 0\n"
                              "3 0 1 2\n4 0 2 3 1\n"), points, polygons);
    CHECK(polygons == expected);
    CHECK(points[2] == Point(0, 1, 0));
  }
  SECTION("binary")
  {
    std::string body = big_endian_32(4) + big_endian_32(2) + big_endian_32(0);
    const float xyz[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    for(float c : xyz)
    {
      std::uint32_t bits;
      std::memcpy(&bits, &c, 4);
      body += big_endian_32(bits);
    }
    for(const auto& face : expected)
    {
      body += big_endian_32(std::uint32_t(face.size()));
      for(std::size_t i : face) body += big_endian_32(std::uint32_t(i));
      body += big_endian_32(0);
    }
    const GCP::File_read_report r = read(scratch("binary.off", "OFF BINARY\n" + body), points, polygons);
    INFO(r.message);
    REQUIRE(r.is_valid());
    CHECK(r.format == "binary OFF");
    CHECK(polygons == expected);
    CHECK(points[3] == Point(0, 0, 1));
  }
}

TEST_CASE("read_polygon_soup_file: PLY faces and triangle strips", "[input][read][ply]")
{
  Points points;
  Polygons polygons;
  const std::string vertices = "element vertex 5\nproperty float x\nproperty float y\nproperty float z\n";
  SECTION("ascii, with other elements and properties read past")
  {
    read_ok(scratch("a.ply", "ply\nformat ascii 1.0\ncomment made by hand\n" + vertices +
                             "property uchar red\nelement face 2\nproperty uchar flags\n"
                             "property list uchar int vertex_indices\nelement edge 1\nproperty int a\nproperty int b\n"
                             "end_header\n0 0 0 9\n1 0 0 9\n0 1 0 9\n1 1 0 9\n2 2 2 9\n7 3 0 1 2\n7 4 1 3 4 2\n0 1\n"),
            points, polygons);
    CHECK(polygons == Polygons({{0, 1, 2}, {1, 3, 4, 2}}));
    CHECK(points[4] == Point(2, 2, 2));
  }
  SECTION("binary big-endian, doubles and unsigned short indices")
  {
    std::string body;
    const double xyz[15] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 2, 2, 2};
    for(double c : xyz)
    {
      std::uint64_t bits;
      std::memcpy(&bits, &c, 8);
      for(int k = 7; k >= 0; --k) body += char(bits >> (8 * k));
    }
    body += std::string("\x03\x00\x00\x00\x01\x00\x02", 7);
    read_ok(scratch("be.ply", "ply\nformat binary_big_endian 1.0\nelement vertex 5\nproperty double x\nproperty double y\n"
                              "property double z\nelement face 1\nproperty list uchar ushort vertex_indices\nend_header\n" +
                              body), points, polygons);
    CHECK(polygons == Polygons({{0, 1, 2}}));
    CHECK(points[4] == Point(2, 2, 2));
  }
  SECTION("triangle strips: every other triangle reversed, -1 restarts, joining triangles dropped")
  {
    const GCP::File_read_report r =
      read(scratch("strip.ply", "ply\nformat ascii 1.0\n" + vertices + "element tristrips 1\n"
                                "property list int int vertex_indices\nend_header\n"
                                "0 0 0\n1 0 0\n0 1 0\n1 1 0\n2 2 2\n8 0 1 2 3 3 4 -1 2\n"), points, polygons);
    INFO(r.message);
    REQUIRE(r.is_valid());
    // Strip 0 1 2 3 3 4 gives (0,1,2), (2,1,3), and (2,3,3), (3,3,4), which join
    // strips and are dropped; the strip after -1 is vertex 2 alone.
    CHECK(polygons == Polygons({{0, 1, 2}, {2, 1, 3}}));
    REQUIRE(r.notes.size() == 1);
    CHECK_THAT(r.notes[0], Contains("2 triangle strips") && Contains("into 2 triangles") && Contains("2 zero-area"));
  }
}

TEST_CASE("read_polygon_soup_file: OBJ corners, relative indices and skipped statements", "[input][read][obj]")
{
  Points points;
  Polygons polygons;
  const GCP::File_read_report r =
    read(scratch("corners.obj", "mtllib m.mtl\no thing\nv 0 0 0\nv 1 0 0 0.5 0.5 0.5\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
                                "g a\nusemtl red\nf 1/1/1 2/1/1 3/1/1\nv 1 1 0\nf -1//1 -2//1 -3//1\nl 1 2\nl 2 3\n"
                                "xyz unknown statement\n"), points, polygons);
  INFO(r.message);
  REQUIRE(r.is_valid());
  CHECK(points.size() == 4);
  CHECK(polygons == Polygons({{0, 1, 2}, {3, 2, 1}}));
  REQUIRE(r.notes.size() == 2);
  CHECK_THAT(r.notes[0], Contains("2 polyline (l)"));
  CHECK_THAT(r.notes[1], Contains("1 lines with an unknown statement") && Contains("line 15"));
}

TEST_CASE("read_polygon_soup_file: appends to the ranges it is given", "[input][read]")
{
  const std::string off = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                          "element tristrips 1\nproperty list int int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  for(const auto& file : {std::make_pair("append.off", off), std::make_pair("append.obj", obj),
                          std::make_pair("append.ply", ply)})
  {
    Points points(2, Point(9, 9, 9));
    Polygons polygons(1, {0, 1, 0});
    const GCP::File_read_report r = GCP::read_polygon_soup_file(scratch(file.first, file.second), points, polygons);
    INFO(file.first << ": " << r.message);
    REQUIRE(r.is_valid());
    CHECK(points.size() == 5);
    CHECK(polygons == Polygons({{0, 1, 0}, {2, 3, 4}}));
  }
}

TEST_CASE("read_polygon_soup_file: the shared real meshes that CGAL's readers refuse", "[input][read][real]")
{
  Points points;
  Polygons polygons;
  if(!fs::exists(shared_file("real/c3d_igea.ply")))
  {
    WARN("skipped: " << shared_file("real") << " is absent");
    return;
  }
  // CGAL 5.5 reads no face: the faces are triangle strips.
  const GCP::File_read_report igea = read(shared_file("real/c3d_igea.ply"), points, polygons);
  REQUIRE(igea.is_valid());
  CHECK(points.size() == 134345);
  CHECK(polygons.size() == 268686);
  CHECK(GCP::validate_polygon_soup(points, polygons).code == GCP::Error_code::OK);

  // CGAL 5.5's reader fails: a face's indices span several lines.
  Points cgal_points;
  Polygons cgal_polygons;
  const std::string conjugate = shared_file("real/igl_inspired_mesh_quads_Conjugate.off");
  CHECK_FALSE(CGAL::IO::read_polygon_soup(conjugate, cgal_points, cgal_polygons));
  read_ok(conjugate, points, polygons);
  CHECK(points.size() == 1749);
  CHECK(polygons.size() == 1633);
  CHECK(points == cgal_points); // CGAL read the points before it failed
  for(const auto& p : polygons) CHECK(p.size() == 4);
}

// ---------------------------------------------------------------------------
// Preparation.
// ---------------------------------------------------------------------------

TEST_CASE("prepare_polygon_soup: a quad mesh", "[input][prepare]")
{
  Points points;
  Polygons polygons;
  read_ok(data_file("quad_torus.off"), points, polygons);
  std::vector<Soup> soups;
  const GCP::Soup_preparation_report r = prepare(points, polygons, soups);
  REQUIRE(r.is_valid());
  CHECK(r.triangulated_faces == 288);
  CHECK(r.triangles_from_polygons == 576);
  CHECK(r.non_simple_faces == 0);
  CHECK(r.unused_points == 0);
  CHECK(r.steps.empty());
  REQUIRE(soups.size() == 1);
  CHECK(soups[0].points.size() == 288);
  CHECK(soups[0].triangles.size() == 576);
  CHECK(euler_characteristic(soups[0]) == 0); // still a torus
  // Without the triangulation, the validation names the first quad and says how.
  const GCP::Validation_report v = GCP::validate_polygon_soup(points, polygons);
  CHECK(v.code == GCP::Error_code::ERROR_NON_TRIANGLE_FACE);
  CHECK_THAT(v.message, Contains("face 0 has 4 vertices") && Contains("prepare_polygon_soup()"));
}

TEST_CASE("prepare_polygon_soup: mixed polygons with non-convex faces keep their shape", "[input][prepare]")
{
  Points points;
  Polygons polygons;
  read_ok(data_file("l_prism.obj"), points, polygons);
  REQUIRE(polygons.size() == 8);
  std::vector<Soup> soups;
  const GCP::Soup_preparation_report r = prepare(points, polygons, soups);
  REQUIRE(r.is_valid());
  CHECK(r.triangulated_faces == 8);
  CHECK(r.triangles_from_polygons == 20);
  REQUIRE(soups.size() == 1);
  CHECK(euler_characteristic(soups[0]) == 2);
  // The triangles of each L-shaped hexagon (faces 0 and 1, in planes z = 0
  // and z = 1, integer coordinates) cover the L exactly: each one turns like
  // the face, and their areas add up to the L's area, 3. A fan from a corner
  // would fold over the reflex corner and fail both.
  for(std::size_t face = 0; face < 2; ++face)
  {
    double area = 0.;
    std::size_t triangles = 0;
    for(std::size_t f = 0; f < soups[0].triangles.size(); ++f)
    {
      if(soups[0].input_faces[f] != face) continue;
      const auto& t = soups[0].triangles[f];
      const Point& a = soups[0].points[t[0]];
      const Point& b = soups[0].points[t[1]];
      const Point& c = soups[0].points[t[2]];
      const double twice = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
      CHECK((face == 0 ? -twice : twice) > 0.); // face 0 faces down
      area += std::abs(twice) / 2.;
      ++triangles;
    }
    CHECK(triangles == 4);
    CHECK(area == 3.);
  }
}

TEST_CASE("prepare_polygon_soup: points used by no face", "[input][prepare]")
{
  Points points;
  Polygons polygons;
  read_ok(data_file("sphere.obj"), points, polygons);
  // Three unused points: one first, one inside, one NaN at the end.
  points.insert(points.begin(), Point(5, 5, 5));
  for(auto& p : polygons) for(std::size_t& i : p) ++i;
  points.insert(points.begin() + 100, Point(6, 6, 6));
  for(auto& p : polygons) for(std::size_t& i : p) if(i >= 100) ++i;
  points.push_back(Point(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  CHECK(GCP::validate_polygon_soup(points, polygons).code == GCP::Error_code::ERROR_NON_FINITE_COORDINATE);
  std::vector<Soup> soups;
  const GCP::Soup_preparation_report r = prepare(points, polygons, soups);
  REQUIRE(r.is_valid());
  CHECK(r.unused_points == 3);
  REQUIRE(soups.size() == 1);
  CHECK(soups[0].points.size() == points.size() - 3);
  CHECK(soups[0].input_points[0] == 1);
  CHECK(soups[0].input_points[98] == 99);
  CHECK(soups[0].input_points[99] == 101);
  // The triangles are the input's, renumbered.
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(int k = 0; k < 3; ++k)
      CHECK(soups[0].input_points[soups[0].triangles[f][k]] == polygons[f][k]);
}

TEST_CASE("prepare_polygon_soup: the defective data files, without and with repair", "[input][prepare][repair][data]")
{
  Points points;
  Polygons polygons;
  std::vector<Soup> soups;
  SECTION("fan3.obj: three triangles on one edge")
  {
    const GCP::Soup_preparation_report r =
      refused_then_prepared("fan3.obj", GCP::Error_code::ERROR_NON_MANIFOLD_EDGE, points, polygons, soups, repair());
    CHECK(r.non_manifold_edges == 1);
    CHECK(r.duplicated_points == 4); // the edge's two points, twice
    CHECK(r.component_sizes == std::vector<std::size_t>({1, 1, 1}));
    REQUIRE(soups.size() == 1);
    CHECK(soups[0].triangles.size() == 1);
    CHECK(soups[0].input_faces[0] == 0);
  }
  SECTION("hourglass_ico.obj: two closed surfaces pinched at a vertex")
  {
    const GCP::Soup_preparation_report r = refused_then_prepared(
      "hourglass_ico.obj", GCP::Error_code::ERROR_NON_MANIFOLD_VERTEX, points, polygons, soups, repair(GCP::Component_selection::ALL));
    CHECK(r.non_manifold_vertices == 1);
    CHECK(r.duplicated_points == 1);
    CHECK(r.flipped_faces == 0);
    CHECK(r.component_sizes == std::vector<std::size_t>({20, 20}));
    REQUIRE(soups.size() == 2);
    for(const Soup& s : soups) CHECK(euler_characteristic(s) == 2);
    // The pinch point is in both, once as itself and once as its copy.
    std::vector<std::size_t> shared;
    for(std::size_t i : soups[0].input_points)
      if(std::find(soups[1].input_points.begin(), soups[1].input_points.end(), i) != soups[1].input_points.end())
        shared.push_back(i);
    CHECK(shared.size() == 1);
  }
  SECTION("moebius.obj: quads on a non-orientable surface, which no repair orients")
  {
    read_ok(data_file("moebius.obj"), points, polygons);
    const GCP::Soup_preparation_report plain = prepare(points, polygons, soups);
    CHECK(plain.code == GCP::Error_code::ERROR_NON_ORIENTABLE);
    CHECK(plain.triangulated_faces == 224);
    const GCP::Soup_preparation_report r = prepare(points, polygons, soups, repair());
    CHECK(r.code == GCP::Error_code::ERROR_NON_ORIENTABLE);
    CHECK_THAT(r.message, Contains("not orientable") && Contains("no repair"));
  }
  SECTION("degtri_four.off: a collinear triangle")
  {
    const GCP::Soup_preparation_report r =
      refused_then_prepared("degtri_four.off", GCP::Error_code::ERROR_DEGENERATE_FACE, points, polygons, soups, repair());
    CHECK(r.degenerate_faces == 1);
    CHECK(r.degenerate_faces_left == 0);
    CHECK(r.faces_removed_with_degenerate_faces == 1);
    REQUIRE(soups.size() == 1);
    CHECK(soups[0].triangles.size() == 3);
  }
  SECTION("teapot.obj: five components")
  {
    read_ok(data_file("teapot.obj"), points, polygons);
    const GCP::Soup_preparation_report plain = prepare(points, polygons, soups);
    CHECK(plain.code == GCP::Error_code::ERROR_DISCONNECTED);
    CHECK_THAT(plain.message, Contains("5 connected components"));
    GCP::Soup_preparation_options largest;
    largest.components = GCP::Component_selection::LARGEST;
    const GCP::Soup_preparation_report r = prepare(points, polygons, soups, largest);
    REQUIRE(r.is_valid());
    const std::vector<std::size_t> sizes = {1128, 336, 288, 288, 216};
    CHECK(r.component_sizes == sizes);
    REQUIRE(soups.size() == 1);
    CHECK(soups[0].triangles.size() == 1128);
    const GCP::Soup_preparation_report all = prepare(points, polygons, soups, repair(GCP::Component_selection::ALL));
    REQUIRE(all.is_valid());
    REQUIRE(soups.size() == 5);
    std::size_t triangles = 0;
    for(std::size_t c = 0; c < 5; ++c)
    {
      CHECK(soups[c].triangles.size() == sizes[c]);
      triangles += soups[c].triangles.size();
    }
    CHECK(triangles == polygons.size());
  }
  SECTION("inverted_triangles.obj: 10408 faces flipped against their neighbours")
  {
    const GCP::Soup_preparation_report r = refused_then_prepared(
      "inverted_triangles.obj", GCP::Error_code::ERROR_INCONSISTENT_ORIENTATION, points, polygons, soups, repair());
    CHECK_THAT(GCP::validate_polygon_soup(points, polygons).message, Contains("flipping 10408 of the 24685 faces"));
    CHECK(r.flipped_faces == 10408);
    REQUIRE(soups.size() == 1);
    // Exactly the reported faces run backwards compared to the input.
    std::size_t reversed = 0;
    for(std::size_t f = 0; f < soups[0].triangles.size(); ++f)
    {
      const auto& t = soups[0].triangles[f];
      const std::vector<std::size_t>& in = polygons[soups[0].input_faces[f]];
      const std::size_t a = soups[0].input_points[t[0]], b = soups[0].input_points[t[1]];
      const std::size_t k = std::size_t(std::find(in.begin(), in.end(), a) - in.begin());
      reversed += in[(k + 1) % 3] != b ? 1 : 0;
    }
    CHECK(reversed == 10408);
  }
}

TEST_CASE("prepare_polygon_soup: the shared real meshes", "[input][prepare][real]")
{
  Points points;
  Polygons polygons;
  std::vector<Soup> soups;
  if(!fs::exists(shared_file("real/c3d_stanford-bunny.obj")))
  {
    WARN("skipped: " << shared_file("real") << " is absent");
    return;
  }
  SECTION("c3d_stanford-bunny.obj: 1113 points used by no face")
  {
    read_ok(shared_file("real/c3d_stanford-bunny.obj"), points, polygons);
    const GCP::Validation_report v = GCP::validate_polygon_soup(points, polygons);
    CHECK(v.number_of_components == 1114);
    const GCP::Soup_preparation_report r = prepare(points, polygons, soups);
    REQUIRE(r.is_valid());
    CHECK(r.unused_points == 1113);
    CHECK(soups[0].points.size() == 35947 - 1113);
  }
  SECTION("igl_horse_quad.obj: quads")
  {
    read_ok(shared_file("real/igl_horse_quad.obj"), points, polygons);
    const GCP::Soup_preparation_report r = prepare(points, polygons, soups);
    REQUIRE(r.is_valid());
    CHECK(r.triangulated_faces == 2398);
    CHECK(soups[0].triangles.size() == 4796);
    CHECK(euler_characteristic(soups[0]) == 2);
  }
  SECTION("igl_camel_b.obj: 243 points at the position of another, merged on request")
  {
    read_ok(shared_file("real/igl_camel_b.obj"), points, polygons);
    REQUIRE(prepare(points, polygons, soups).is_valid());
    GCP::Soup_preparation_options merge;
    merge.merge_tolerance = 0.;
    const GCP::Soup_preparation_report r = prepare(points, polygons, soups, merge);
    CHECK(r.merged_points == 243);
    CHECK(r.code == GCP::Error_code::ERROR_NON_MANIFOLD_VERTEX); // the merged seam pinches a vertex
    merge.repair = true;
    const GCP::Soup_preparation_report repaired = prepare(points, polygons, soups, merge);
    REQUIRE(repaired.is_valid());
    CHECK(repaired.non_manifold_vertices == 1);
  }
}

TEST_CASE("prepare_polygon_soup: merging points", "[input][prepare][merge]")
{
  // Two triangles that share an edge through copies of its points, and a
  // third point 1.2 units from the first (0.6 from the second).
  const Points points = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0),
                         Point(1, 0, 0), Point(0, 1, 0), Point(1, 1, 0)};
  const Polygons polygons = {{0, 1, 2}, {3, 5, 4}};
  std::vector<Soup> soups;
  CHECK(prepare(points, polygons, soups).code == GCP::Error_code::ERROR_DISCONNECTED);
  GCP::Soup_preparation_options merge;
  merge.merge_tolerance = 0.;
  const GCP::Soup_preparation_report r = prepare(points, polygons, soups, merge);
  REQUIRE(r.is_valid());
  CHECK(r.merged_points == 2);
  CHECK(r.faces_collapsed_by_merge == 0);
  REQUIRE(soups.size() == 1);
  CHECK(soups[0].points.size() == 4);
  CHECK(soups[0].input_points == std::vector<std::size_t>({0, 1, 2, 5}));

  // Points within the tolerance go to the first one; merges do not chain.
  const Points line = {Point(0, 0, 0), Point(0.6, 0, 0), Point(1.2, 0, 0), Point(0, 5, 0), Point(1.2, 5, 0)};
  const Polygons two = {{0, 1, 3}, {1, 2, 4}};
  merge.merge_tolerance = 1.;
  merge.components = GCP::Component_selection::ALL;
  const GCP::Soup_preparation_report chained = prepare(line, two, soups, merge);
  CHECK(chained.merged_points == 1);         // point 1 into point 0, not point 2
  CHECK(chained.faces_collapsed_by_merge == 1); // (0, 1, 3) became (0, 0, 3)
  REQUIRE(chained.is_valid());
  REQUIRE(soups.size() == 1);
  CHECK(soups[0].input_faces == std::vector<std::size_t>({1}));
  CHECK(soups[0].input_points == std::vector<std::size_t>({0, 2, 4}));

  // The same options as named parameters.
  std::vector<Soup> named;
  const GCP::Soup_preparation_report by_name = GCP::prepare_polygon_soup(
    line, two, named, GCP::parameters::merge_tolerance(1.).components(GCP::Component_selection::ALL));
  CHECK(by_name.merged_points == 1);
  CHECK(by_name.faces_collapsed_by_merge == 1);
  REQUIRE(named.size() == 1);
  CHECK(named[0].input_points == soups[0].input_points);
  CHECK(GCP::prepare_polygon_soup(points, polygons, named, GCP::parameters::merge_tolerance(0.)).merged_points == 2);
}

TEST_CASE("prepare_polygon_soup: needles are removed by the repair, keeping the topology", "[input][prepare][repair]")
{
  // An octahedron whose edge (0, 2) is split at a point 1e-5 from point 0:
  // the two triangles at that end are needles (edge ratio about 1e5).
  Points points = {Point(1, 0, 0), Point(-1, 0, 0), Point(0, 1, 0), Point(0, -1, 0), Point(0, 0, 1), Point(0, 0, -1),
                   Point(1 - 1e-5, 1e-5, 0)};
  Polygons polygons = {{0, 6, 4}, {6, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                       {6, 0, 5}, {2, 6, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  std::vector<Soup> soups;
  REQUIRE(prepare(points, polygons, soups).is_valid()); // not an error without repair
  const GCP::Soup_preparation_report r = prepare(points, polygons, soups, repair());
  REQUIRE(r.is_valid());
  CHECK(r.needle_faces == 2);
  CHECK(r.needle_faces_left == 0);
  CHECK(r.faces_removed_with_needles == 2);
  REQUIRE(soups.size() == 1);
  CHECK(soups[0].triangles.size() == 8);
  CHECK(euler_characteristic(soups[0]) == 2);
  GCP::Soup_preparation_options no_needles = repair();
  no_needles.needle_ratio = 0.;
  const GCP::Soup_preparation_report kept = prepare(points, polygons, soups, no_needles);
  CHECK(kept.needle_faces == 0);
  CHECK(soups[0].triangles.size() == 10);
}

TEST_CASE("prepare_polygon_soup: polygons that are not simple, and faces of fewer than three vertices", "[input][prepare]")
{
  // A square pyramid whose base is given as a bow tie (0, 2, 1, 3 crosses itself).
  const Points points = {Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(0.5, 0.5, 1),
                         Point(0.5, 0.5, 0)};
  std::vector<Soup> soups;
  const Polygons bow_tie = {{0, 5, 2, 1, 5, 3}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  const GCP::Soup_preparation_report r = prepare(points, bow_tie, soups);
  CHECK(r.triangulated_faces == 1);
  CHECK(r.non_simple_faces == 1);
  CHECK_FALSE(r.is_valid()); // its triangles cannot close the pyramid
  CHECK_THAT(r.message, Contains("of faces 0, 0, 3"));

  const Polygons with_an_edge = {{0, 1}, {0, 1, 2}};
  const GCP::Soup_preparation_report edge = prepare(points, with_an_edge, soups);
  CHECK(edge.code == GCP::Error_code::ERROR_NON_TRIANGLE_FACE);
  CHECK_THAT(edge.message, Contains("face 0 has 2 vertices"));
  const GCP::Soup_preparation_report removed = prepare(points, with_an_edge, soups, repair());
  REQUIRE(removed.is_valid());
  CHECK(removed.faces_repeating_a_vertex == 1);
  CHECK(soups[0].input_faces == std::vector<std::size_t>({1}));
}
