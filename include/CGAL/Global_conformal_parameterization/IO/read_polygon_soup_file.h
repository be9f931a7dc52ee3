// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_IO_READ_POLYGON_SOUP_FILE_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_IO_READ_POLYGON_SOUP_FILE_H

/// \file read_polygon_soup_file.h
/// Reading a polygon soup from a file, with one error code per kind of
/// problem and every count a file declares checked against the file's size
/// before anything is allocated.

#include <CGAL/Global_conformal_parameterization/Error_code.h>

#include <CGAL/IO/GOCAD.h>
#include <CGAL/IO/STL.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationValidation
///
/// Outcome of `read_polygon_soup_file()`.
struct File_read_report
{
  /// `Error_code::OK` when the file was read, otherwise what went wrong.
  Error_code code = Error_code::OK;

  /// Empty on success; otherwise names the file and the problem, with the
  /// line (text formats) or byte offset (binary formats) where it was found.
  std::string message;

  /// The format that was read, for example "OFF", "binary OFF", "OBJ",
  /// "PLY (binary_little_endian)" or "STL"; empty if the file was not opened.
  std::string format;

  /// Parts of the file that were read in a way worth knowing, or skipped,
  /// one sentence each (for example "decoded 1 triangle strip into 268686
  /// triangles" or "ignored 12 polyline (l) statements"). Empty for a plain file.
  std::vector<std::string> notes;

  /// \brief tells whether the file was read.
  /// \return `true` if and only if `code` is `Error_code::OK`.
  bool is_valid() const { return code == Error_code::OK; }
};

namespace internal {
namespace reading {

inline std::string lower_case(std::string s)
{
  for(char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// A cursor over the bytes of a text file: whitespace-separated tokens, '#'
// comments to the end of the line, and the current line for messages.
class Text_cursor
{
public:
  Text_cursor(const char* begin, const char* end) : pos_(begin), end_(end) {}

  std::size_t line() const { return line_; }
  std::size_t bytes_left() const { return std::size_t(end_ - pos_); }
  bool at_end() { skip_blanks(true); return pos_ == end_; }

  // Skips spaces, and newlines and comments if `newlines`; stops at a newline otherwise.
  void skip_blanks(bool newlines)
  {
    while(pos_ != end_)
    {
      const char c = *pos_;
      if(c == '#')
      {
        while(pos_ != end_ && *pos_ != '\n') ++pos_;
      }
      else if(c == '\n')
      {
        if(!newlines) return;
        ++line_;
        ++pos_;
      }
      else if(c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v')
        ++pos_;
      else
        return;
    }
  }

  // The next token (empty at the end), on any line or only on the current one.
  std::string_view token(bool newlines = true)
  {
    skip_blanks(newlines);
    const char* start = pos_;
    while(pos_ != end_ && !is_blank(*pos_) && *pos_ != '#') ++pos_;
    return std::string_view(start, std::size_t(pos_ - start));
  }

  // The rest of the current line is ignored (colours, normals, texture coordinates).
  void skip_line()
  {
    while(pos_ != end_ && *pos_ != '\n') ++pos_;
  }

  bool at_line_end()
  {
    skip_blanks(false);
    return pos_ == end_ || *pos_ == '\n';
  }

  // For binary bodies that follow a text header: the byte after the header's newline.
  const char* after_line()
  {
    skip_line();
    if(pos_ != end_) { ++pos_; ++line_; }
    return pos_;
  }

  static bool is_blank(char c)
  {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
  }

private:
  const char* pos_;
  const char* end_;
  std::size_t line_ = 1;
};

// A number in C syntax, independent of the process's locale. A magnitude
// beyond double's range becomes an infinity (and the validation rejects it),
// one below it zero, as strtod() does.
inline bool parse_double(std::string_view text, double& value)
{
  if(text.empty()) return false;
  const char* first = text.data();
  const char* last = first + text.size();
  if(*first == '+') ++first;
  const std::from_chars_result r = std::from_chars(first, last, value);
  if(r.ptr != last) return false;
  if(r.ec == std::errc::result_out_of_range)
  {
    const char* e = std::find_if(first, last, [](char c) { return c == 'e' || c == 'E'; });
    const bool tiny = e != last && e + 1 != last && e[1] == '-';
    const bool negative = *first == '-';
    value = tiny ? (negative ? -0. : 0.) : (negative ? -1. : 1.) * std::numeric_limits<double>::infinity();
    return true;
  }
  return r.ec == std::errc();
}

inline bool parse_integer(std::string_view text, long long& value)
{
  if(text.empty()) return false;
  const char* first = text.data();
  const char* last = first + text.size();
  if(*first == '+') ++first;
  const std::from_chars_result r = std::from_chars(first, last, value);
  return r.ec == std::errc() && r.ptr == last;
}

inline std::string quoted(std::string_view token)
{
  std::string out = "'";
  for(char c : token.substr(0, 40))
    out += (std::isprint(static_cast<unsigned char>(c)) ? c : '?');
  if(token.size() > 40) out += "...";
  return out + "'";
}

// Collects the error of a reader: the first one wins.
struct Reader_state
{
  File_read_report& report;
  const std::string& path;

  bool fail(Error_code code, const std::string& what)
  {
    report.code = code;
    report.message = path + ": " + what;
    return false;
  }
  bool fail_at_line(std::size_t line, const std::string& what)
  {
    return fail(Error_code::ERROR_MALFORMED_FILE, "line " + std::to_string(line) + ": " + what);
  }
};

// A count declared by a header, checked against the bytes left: each of the
// `count` records needs at least `min_bytes` (the last one of a text file
// may lack its final newline), so a larger count is a lie that must not be
// allocated.
inline std::size_t max_records(std::size_t min_bytes, std::size_t bytes_left)
{
  return min_bytes == 0 ? (std::numeric_limits<std::size_t>::max)() : (bytes_left + 1) / min_bytes;
}

inline bool count_fits(unsigned long long count, std::size_t min_bytes, std::size_t bytes_left)
{
  return count <= max_records(min_bytes, bytes_left);
}

inline std::string declared_too_many(const char* what, unsigned long long count, std::size_t bytes_left,
                                     std::size_t min_bytes)
{
  std::ostringstream out;
  out << "the header declares " << count << " " << what << ", but the " << bytes_left
      << " bytes after it can hold at most " << max_records(min_bytes, bytes_left)
      << " (the file is truncated or its header is wrong)";
  return out.str();
}

template <class Polygon>
void push_index(Polygon& polygon, std::size_t index)
{
  polygon.push_back(static_cast<typename Polygon::value_type>(index));
}

// ---------------------------------------------------------------------------
// OFF, as Geomview defines it: [ST][C][N][4][n]OFF [BINARY], counts, vertex
// records, then face records "k i_1 ... i_k [colour]". Records are read as
// tokens, so a face may span several lines (CGAL 5.5's reader needs a face
// on one line); whatever follows the last number a record needs on its line
// (colours, normals, texture coordinates) is ignored.
// ---------------------------------------------------------------------------

struct Off_header
{
  bool texture = false, colour = false, normal = false, homogeneous = false, binary = false;
  int dimension = 3;
};

inline bool parse_off_keyword(std::string_view word, Off_header& h)
{
  if(word.size() < 3 || word.substr(word.size() - 3) != "OFF") return false;
  std::string_view prefix = word.substr(0, word.size() - 3);
  auto take = [&prefix](std::string_view p) {
    if(prefix.substr(0, p.size()) != p) return false;
    prefix.remove_prefix(p.size());
    return true;
  };
  h.texture = take("ST");
  h.colour = take("C");
  h.normal = take("N");
  h.homogeneous = take("4");
  const bool n = take("n");
  if(!prefix.empty()) return false;
  h.dimension = n ? -1 : 3; // -1: the dimension follows
  return true;
}

template <class Point>
Point make_point(double x, double y, double z) { return Point(x, y, z); }

template <class PointRange, class PolygonRange>
bool read_off_binary(const char* begin, const char* end, const Off_header& h, Reader_state& state,
                     PointRange& points, PolygonRange& polygons)
{
  typedef typename PointRange::value_type Point;
  typedef typename PolygonRange::value_type Polygon;
  const std::size_t first_point = points.size();
  const char* p = begin;
  auto offset = [&]() { return std::to_string(std::size_t(p - begin)); };
  auto read_u32 = [&](std::uint32_t& v) {
    if(end - p < 4) return false;
    const unsigned char* b = reinterpret_cast<const unsigned char*>(p);
    v = (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) | std::uint32_t(b[3]);
    p += 4;
    return true;
  };
  auto read_float = [&](double& v) {
    std::uint32_t bits;
    if(!read_u32(bits)) return false;
    float f;
    std::memcpy(&f, &bits, 4);
    v = f;
    return true;
  };
  if(h.colour)
    return state.fail(Error_code::ERROR_UNSUPPORTED_FILE_FEATURE,
                      "binary OFF with vertex colours (COFF BINARY) is not read: the size of its colour records is "
                      "not settled (Geomview writes four floats, CGAL 5.5 reads three)");
  std::uint32_t nv, nf, ne;
  if(!read_u32(nv) || !read_u32(nf) || !read_u32(ne))
    return state.fail(Error_code::ERROR_MALFORMED_FILE, "the binary OFF header ends before its three counts");
  if(std::int32_t(nv) < 0 || std::int32_t(nf) < 0)
    return state.fail(Error_code::ERROR_MALFORMED_FILE, "the binary OFF header declares a negative count of vertices or faces");
  const std::size_t floats_per_vertex = (h.homogeneous ? 4 : 3) + (h.normal ? 3 : 0) + (h.texture ? 2 : 0);
  // A face is at least its vertex count and its colour count.
  if(!count_fits(nv, 4 * floats_per_vertex, std::size_t(end - p)) ||
     !count_fits(nf, 8, std::size_t(end - p) - std::min(std::size_t(end - p), std::size_t(nv) * 4 * floats_per_vertex)))
    return state.fail(Error_code::ERROR_MALFORMED_FILE,
                      "the binary OFF header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                      " faces, more than its " + std::to_string(end - p) + " bytes of data can hold");
  points.reserve(points.size() + nv);
  for(std::uint32_t i = 0; i < nv; ++i)
  {
    double xyzw[4] = {0, 0, 0, 1}, ignored;
    for(std::size_t k = 0; k < (h.homogeneous ? 4u : 3u); ++k) read_float(xyzw[k]);
    for(std::size_t k = (h.homogeneous ? 4 : 3); k < floats_per_vertex; ++k) read_float(ignored);
    points.push_back(h.homogeneous ? make_point<Point>(xyzw[0] / xyzw[3], xyzw[1] / xyzw[3], xyzw[2] / xyzw[3])
                                   : make_point<Point>(xyzw[0], xyzw[1], xyzw[2]));
  }
  polygons.reserve(polygons.size() + std::min<std::size_t>(nf, std::size_t(end - p) / 20));
  for(std::uint32_t f = 0; f < nf; ++f)
  {
    std::uint32_t k;
    if(!read_u32(k))
      return state.fail(Error_code::ERROR_MALFORMED_FILE, "the file ends at byte " + offset() + ", in face " + std::to_string(f) +
                                              " of the " + std::to_string(nf) + " the header declares");
    if(std::size_t(k) > std::size_t(end - p) / 4)
      return state.fail(Error_code::ERROR_MALFORMED_FILE, "face " + std::to_string(f) + " at byte " + offset() + " declares " +
                                              std::to_string(k) + " vertices, more than the file holds");
    Polygon polygon;
    for(std::uint32_t j = 0; j < k; ++j)
    {
      std::uint32_t index;
      read_u32(index);
      if(index >= nv)
        return state.fail(Error_code::ERROR_INVALID_VERTEX_INDEX,
                          "face " + std::to_string(f) + " refers to vertex " + std::to_string(std::int32_t(index)) +
                          ", but the file has " + std::to_string(nv) + " vertices");
      push_index(polygon, first_point + index);
    }
    std::uint32_t colours;
    if(!read_u32(colours) || std::size_t(colours) > std::size_t(end - p) / 4)
      return state.fail(Error_code::ERROR_MALFORMED_FILE, "the colour count of face " + std::to_string(f) + " at byte " + offset() +
                                              " is missing or larger than the file");
    p += 4 * std::size_t(colours);
    polygons.push_back(polygon);
  }
  return true;
}

template <class PointRange, class PolygonRange>
bool read_off(const char* begin, const char* end, Reader_state& state, PointRange& points, PolygonRange& polygons)
{
  typedef typename PointRange::value_type Point;
  typedef typename PolygonRange::value_type Polygon;
  Text_cursor in(begin, end);
  const std::size_t first_point = points.size();
  Off_header h;
  std::string_view word = in.token();
  long long counts[3] = {0, 0, 0};
  int known_counts = 0;
  if(parse_off_keyword(word, h))
  {
    if(h.dimension < 0)
    {
      long long d = 0;
      if(!parse_integer(in.token(), d))
        return state.fail_at_line(in.line(), "nOFF needs the dimension after its keyword");
      h.dimension = int(std::min<long long>(d, 1000));
      if(h.dimension != 3)
        return state.fail(Error_code::ERROR_UNSUPPORTED_FILE_FEATURE,
                          "vertices of dimension " + std::to_string(d) + " (nOFF) are not read; only 3 is");
    }
    if(!in.at_line_end())
    {
      const std::string_view next = in.token(false);
      if(next == "BINARY")
      {
        state.report.format = "binary OFF";
        return read_off_binary(in.after_line(), end, h, state, points, polygons);
      }
      if(!parse_integer(next, counts[0]))
        return state.fail_at_line(in.line(), "expected the vertex count or BINARY after " + quoted(word) +
                                             ", found " + quoted(next));
      known_counts = 1;
    }
  }
  else if(parse_integer(word, counts[0]))
  {
    known_counts = 1; // a file without its keyword, as Geomview allows
    state.report.notes.push_back("the file has no OFF keyword; it was read as OFF from its counts");
  }
  else
    return state.fail_at_line(in.line(), "the file does not start with an OFF keyword (OFF, COFF, NOFF, STOFF, 4OFF, "
                                         "nOFF...) but with " + quoted(word));
  // The counts: vertices, faces and (ignored) edges; the edge count may be missing.
  for(; known_counts < 2; ++known_counts)
  {
    const std::string_view t = in.token();
    if(!parse_integer(t, counts[known_counts]))
      return state.fail_at_line(in.line(), "expected the " + std::string(known_counts == 0 ? "vertex" : "face") +
                                           " count, found " + (t.empty() ? std::string("the end of the file") : quoted(t)));
  }
  const std::size_t counts_line = in.line();
  if(!in.at_line_end()) in.token(false);
  in.skip_line();
  if(counts[0] < 0 || counts[1] < 0)
    return state.fail_at_line(counts_line, "negative count of vertices (" + std::to_string(counts[0]) + ") or faces (" +
                                           std::to_string(counts[1]) + ")");
  const unsigned long long nv = static_cast<unsigned long long>(counts[0]);
  const unsigned long long nf = static_cast<unsigned long long>(counts[1]);
  // At least "x y z\n" per vertex and "k\n" per face (a triangle takes "3 a b c\n").
  const std::size_t vertex_bytes = h.homogeneous ? 8 : 6;
  if(!count_fits(nv, vertex_bytes, in.bytes_left()))
    return state.fail_at_line(counts_line, declared_too_many("vertices", nv, in.bytes_left(), vertex_bytes));
  const std::size_t face_bytes_left = in.bytes_left() - std::min<std::size_t>(in.bytes_left(), std::size_t(nv) * vertex_bytes);
  if(!count_fits(nf, 2, face_bytes_left))
    return state.fail_at_line(counts_line, declared_too_many("faces", nf, face_bytes_left, 2));

  const int coordinates = h.homogeneous ? 4 : 3;
  points.reserve(points.size() + std::size_t(nv));
  for(unsigned long long i = 0; i < nv; ++i)
  {
    double xyzw[4] = {0, 0, 0, 1};
    for(int k = 0; k < coordinates; ++k)
    {
      const std::string_view t = in.token();
      if(t.empty())
        return state.fail_at_line(in.line(), "the file ends in vertex " + std::to_string(i) + " of the " +
                                             std::to_string(nv) + " the header declares");
      if(!parse_double(t, xyzw[k]))
        return state.fail_at_line(in.line(), "coordinate " + quoted(t) + " of vertex " + std::to_string(i) +
                                             " is not a number");
    }
    in.skip_line();
    points.push_back(h.homogeneous ? make_point<Point>(xyzw[0] / xyzw[3], xyzw[1] / xyzw[3], xyzw[2] / xyzw[3])
                                   : make_point<Point>(xyzw[0], xyzw[1], xyzw[2]));
  }
  polygons.reserve(polygons.size() + std::min<std::size_t>(std::size_t(nf), face_bytes_left / 8));
  std::size_t multi_line_faces = 0;
  for(unsigned long long f = 0; f < nf; ++f)
  {
    std::string_view t = in.token();
    const std::size_t first_line = in.line();
    long long k = 0;
    if(t.empty())
      return state.fail_at_line(in.line(), "the file ends after " + std::to_string(f) + " of the " +
                                           std::to_string(nf) + " faces the header declares");
    if(!parse_integer(t, k) || k < 0)
      return state.fail_at_line(in.line(), "face " + std::to_string(f) + " starts with " + quoted(t) +
                                           ", not with its number of vertices");
    if(!count_fits(static_cast<unsigned long long>(k), 2, in.bytes_left()))
      return state.fail_at_line(in.line(), "face " + std::to_string(f) + " declares " + std::to_string(k) +
                                           " vertices, more than the rest of the file holds");
    Polygon polygon;
    for(long long j = 0; j < k; ++j)
    {
      t = in.token();
      long long index = 0;
      if(!parse_integer(t, index))
        return state.fail_at_line(in.line(), t.empty() ? "the file ends in face " + std::to_string(f)
                                                       : "vertex " + quoted(t) + " of face " + std::to_string(f) +
                                                           " is not an integer");
      if(index < 0 || static_cast<unsigned long long>(index) >= nv)
        return state.fail(Error_code::ERROR_INVALID_VERTEX_INDEX,
                          "line " + std::to_string(in.line()) + ": face " + std::to_string(f) + " refers to vertex " +
                          std::to_string(index) + ", but the valid vertex indices are 0 to " +
                          (nv == 0 ? std::string("none (there is no vertex)") : std::to_string(nv - 1)));
      push_index(polygon, first_point + std::size_t(index));
    }
    if(in.line() != first_line) ++multi_line_faces;
    in.skip_line();
    polygons.push_back(polygon);
  }
  if(multi_line_faces != 0)
    state.report.notes.push_back(std::to_string(multi_line_faces) + " face records span several lines "
                                 "(valid OFF, which CGAL 5.5's OFF reader does not read)");
  return true;
}

// ---------------------------------------------------------------------------
// OBJ: "v x y z", "f a b c ..." with a/b/c or a//c corners and negative
// (relative) indices. Texture coordinates, normals, groups and materials are
// ignored; polylines and free-form geometry are counted in a note.
// ---------------------------------------------------------------------------

template <class PointRange, class PolygonRange>
bool read_obj(const char* begin, const char* end, Reader_state& state, PointRange& points, PolygonRange& polygons)
{
  typedef typename PointRange::value_type Point;
  typedef typename PolygonRange::value_type Polygon;
  Text_cursor in(begin, end);
  const std::size_t first_point = points.size(), first_polygon = polygons.size();
  std::size_t polylines = 0, point_elements = 0, free_form = 0, unknown = 0;
  std::string first_unknown;
  std::size_t first_unknown_line = 0;
  while(!in.at_end())
  {
    const std::size_t line = in.line();
    const std::string_view keyword = in.token();
    if(keyword == "v")
    {
      double xyz[3];
      for(double& c : xyz)
      {
        const std::string_view t = in.token(false);
        if(!parse_double(t, c))
          return state.fail_at_line(line, t.empty() ? "a vertex (v) has fewer than three coordinates"
                                                    : "coordinate " + quoted(t) + " of a vertex (v) is not a number");
      }
      points.push_back(make_point<Point>(xyz[0], xyz[1], xyz[2]));
    }
    else if(keyword == "f" || keyword == "fo")
    {
      Polygon polygon;
      while(!in.at_line_end())
      {
        const std::string_view corner = in.token(false);
        const std::string_view vertex = corner.substr(0, corner.find('/'));
        long long index = 0;
        if(!parse_integer(vertex, index) || index == 0)
          return state.fail_at_line(line, "face corner " + quoted(corner) + " does not start with a vertex number "
                                          "(OBJ numbers vertices from 1, or from -1 backwards)");
        const long long read_so_far = static_cast<long long>(points.size() - first_point);
        if(index < 0)
        {
          if(-index > read_so_far)
            return state.fail(Error_code::ERROR_INVALID_VERTEX_INDEX,
                              "line " + std::to_string(line) + ": face corner " + quoted(corner) + " refers back " +
                              std::to_string(-index) + " vertices, but only " + std::to_string(read_so_far) +
                              " were defined before it");
          index = read_so_far + index + 1;
        }
        push_index(polygon, first_point + std::size_t(index - 1));
      }
      polygons.push_back(polygon);
    }
    else if(keyword == "l") ++polylines;
    else if(keyword == "p") ++point_elements;
    else if(keyword == "cstype" || keyword == "curv" || keyword == "curv2" || keyword == "surf") ++free_form;
    else if(keyword != "vt" && keyword != "vn" && keyword != "vp" && keyword != "g" && keyword != "o" &&
            keyword != "s" && keyword != "usemtl" && keyword != "mtllib" && keyword != "usemap" &&
            keyword != "maplib" && keyword != "mg" && keyword != "lod" && keyword != "bevel" &&
            keyword != "c_interp" && keyword != "d_interp" && keyword != "shadow_obj" && keyword != "trace_obj" &&
            keyword != "ctech" && keyword != "stech" && keyword != "deg" && keyword != "bmat" &&
            keyword != "step" && keyword != "parm" && keyword != "trim" && keyword != "hole" &&
            keyword != "scrv" && keyword != "sp" && keyword != "end" && keyword != "con")
    {
      if(unknown++ == 0)
      {
        first_unknown = quoted(keyword);
        first_unknown_line = line;
      }
    }
    in.skip_line();
  }
  const std::size_t read_points = points.size() - first_point;
  if(read_points == 0 && polygons.size() == first_polygon)
    return state.fail(Error_code::ERROR_MALFORMED_FILE, unknown != 0 ? "no OBJ vertex (v) or face (f); line " +
                                                             std::to_string(first_unknown_line) + " starts with " +
                                                             first_unknown
                                                         : "no OBJ vertex (v) or face (f)");
  for(std::size_t f = first_polygon; f < polygons.size(); ++f)
    for(auto index : polygons[f])
      if(std::size_t(index) >= points.size())
        return state.fail(Error_code::ERROR_INVALID_VERTEX_INDEX, "a face refers to vertex " + std::to_string(std::size_t(index) - first_point + 1) +
                                                      " (numbered from 1), but the file has " +
                                                      std::to_string(read_points) + " vertices");
  if(polylines != 0)
    state.report.notes.push_back("ignored " + std::to_string(polylines) + " polyline (l) statements");
  if(point_elements != 0)
    state.report.notes.push_back("ignored " + std::to_string(point_elements) + " point (p) statements");
  if(free_form != 0)
    state.report.notes.push_back("ignored " + std::to_string(free_form) +
                                 " free-form geometry statements (cstype, curv, curv2, surf): they are not read");
  if(unknown != 0)
    state.report.notes.push_back("ignored " + std::to_string(unknown) + " lines with an unknown statement (the first, on line " +
                                 std::to_string(first_unknown_line) + ", starts with " + first_unknown + ")");
  return true;
}

// ---------------------------------------------------------------------------
// PLY (ascii, binary_little_endian, binary_big_endian): the element "vertex"
// (properties x, y, z), the element "face" (list vertex_indices or
// vertex_index) and the element "tristrips" (list vertex_indices, -1
// restarting a strip), which CGAL 5.5's PLY reader skips. Every other
// element and property is read past.
// ---------------------------------------------------------------------------

enum class Ply_type { INT8, UINT8, INT16, UINT16, INT32, UINT32, FLOAT32, FLOAT64, NONE };

inline Ply_type ply_type(std::string_view name)
{
  if(name == "char" || name == "int8") return Ply_type::INT8;
  if(name == "uchar" || name == "uint8") return Ply_type::UINT8;
  if(name == "short" || name == "int16") return Ply_type::INT16;
  if(name == "ushort" || name == "uint16") return Ply_type::UINT16;
  if(name == "int" || name == "int32") return Ply_type::INT32;
  if(name == "uint" || name == "uint32") return Ply_type::UINT32;
  if(name == "float" || name == "float32") return Ply_type::FLOAT32;
  if(name == "double" || name == "float64") return Ply_type::FLOAT64;
  return Ply_type::NONE;
}

inline std::size_t ply_size(Ply_type t)
{
  switch(t)
  {
    case Ply_type::INT8: case Ply_type::UINT8: return 1;
    case Ply_type::INT16: case Ply_type::UINT16: return 2;
    case Ply_type::INT32: case Ply_type::UINT32: case Ply_type::FLOAT32: return 4;
    case Ply_type::FLOAT64: return 8;
    default: return 0;
  }
}

inline bool ply_is_integer(Ply_type t) { return t != Ply_type::FLOAT32 && t != Ply_type::FLOAT64; }

struct Ply_property
{
  std::string name;
  Ply_type type = Ply_type::NONE;       // of the value, or of the list's items
  Ply_type count_type = Ply_type::NONE; // of the list's count; NONE for a scalar
  bool is_list() const { return count_type != Ply_type::NONE; }
};

struct Ply_element
{
  std::string name;
  unsigned long long count = 0;
  std::vector<Ply_property> properties;
  std::size_t header_line = 0;
};

// Reads the values of a PLY body, ascii or binary, one at a time.
class Ply_values
{
public:
  enum Encoding { TEXT, BINARY_LITTLE, BINARY_BIG };

  Ply_values(const char* begin, const char* end, Encoding encoding, std::size_t first_line)
    : begin_(begin), p_(begin), end_(end), encoding_(encoding), text_(begin, end)
  {
    line_offset_ = first_line - 1;
  }

  std::size_t bytes_left() const { return encoding_ == TEXT ? text_.bytes_left() : std::size_t(end_ - p_); }
  bool is_ascii() const { return encoding_ == TEXT; }
  // The smallest number of bytes a value of type t occupies.
  std::size_t min_size(Ply_type t) const { return encoding_ == TEXT ? 2 : ply_size(t); }

  std::string where() const
  {
    return encoding_ == TEXT ? "line " + std::to_string(text_.line() + line_offset_)
                              : "byte " + std::to_string(std::size_t(p_ - begin_)) + " of the body";
  }

  // false at the end of the data or on a value that is not a number.
  bool read(Ply_type t, double& value)
  {
    if(encoding_ == TEXT)
    {
      const std::string_view token = text_.token();
      return parse_double(token, value) && (!ply_is_integer(t) || value == std::floor(value));
    }
    const std::size_t n = ply_size(t);
    if(std::size_t(end_ - p_) < n) return false;
    unsigned char b[8];
    std::memcpy(b, p_, n);
    p_ += n;
    const bool little = encoding_ == BINARY_LITTLE;
    std::uint64_t u = 0;
    for(std::size_t i = 0; i < n; ++i)
      u |= std::uint64_t(b[little ? i : n - 1 - i]) << (8 * i);
    switch(t)
    {
      case Ply_type::INT8: value = double(std::int8_t(u)); break;
      case Ply_type::UINT8: value = double(std::uint8_t(u)); break;
      case Ply_type::INT16: value = double(std::int16_t(u)); break;
      case Ply_type::UINT16: value = double(std::uint16_t(u)); break;
      case Ply_type::INT32: value = double(std::int32_t(u)); break;
      case Ply_type::UINT32: value = double(std::uint32_t(u)); break;
      case Ply_type::FLOAT32: { const std::uint32_t w = std::uint32_t(u); float f; std::memcpy(&f, &w, 4); value = f; break; }
      case Ply_type::FLOAT64: { double d; std::memcpy(&d, &u, 8); value = d; break; }
      default: return false;
    }
    return true;
  }

private:
  const char* begin_;
  const char* p_;
  const char* end_;
  Encoding encoding_;
  Text_cursor text_;
  std::size_t line_offset_ = 0;
};

// Triangles of the strips in `indices` (-1 restarts a strip), offset by
// `first_point`; the triangles that repeat a vertex join strips and are dropped.
template <class PolygonRange>
void decode_triangle_strips(const std::vector<long long>& indices, std::size_t first_point, PolygonRange& polygons,
                            std::size_t& strips, std::size_t& triangles, std::size_t& joins)
{
  typedef typename PolygonRange::value_type Polygon;
  std::size_t start = 0;
  for(std::size_t i = 0; i <= indices.size(); ++i)
  {
    if(i < indices.size() && indices[i] >= 0) continue;
    if(i > start) ++strips;
    for(std::size_t j = start; j + 2 < i; ++j)
    {
      const long long a = indices[j], b = indices[j + 1], c = indices[j + 2];
      if(a == b || b == c || a == c) { ++joins; continue; }
      // Every other triangle of a strip is traversed backwards.
      const bool even = (j - start) % 2 == 0;
      Polygon t;
      push_index(t, first_point + std::size_t(even ? a : b));
      push_index(t, first_point + std::size_t(even ? b : a));
      push_index(t, first_point + std::size_t(c));
      polygons.push_back(t);
      ++triangles;
    }
    start = i + 1;
  }
}

template <class PointRange, class PolygonRange>
bool read_ply(const char* begin, const char* end, Reader_state& state, PointRange& points, PolygonRange& polygons)
{
  typedef typename PointRange::value_type Point;
  typedef typename PolygonRange::value_type Polygon;
  Text_cursor in(begin, end);
  const std::size_t first_point = points.size(), first_polygon = polygons.size();
  if(in.token() != "ply")
    return state.fail_at_line(1, "a PLY file starts with the line 'ply'");
  in.skip_line();
  Ply_values::Encoding encoding = Ply_values::TEXT;
  bool has_format = false;
  std::vector<Ply_element> elements;
  for(;;)
  {
    if(in.at_end())
      return state.fail_at_line(in.line(), "the PLY header has no end_header line");
    const std::size_t line = in.line();
    const std::string_view keyword = in.token();
    if(keyword == "end_header") break;
    if(keyword == "comment" || keyword == "obj_info") { in.skip_line(); continue; }
    if(keyword == "format")
    {
      const std::string_view f = in.token(false);
      if(f == "ascii") encoding = Ply_values::TEXT;
      else if(f == "binary_little_endian") encoding = Ply_values::BINARY_LITTLE;
      else if(f == "binary_big_endian") encoding = Ply_values::BINARY_BIG;
      else return state.fail_at_line(line, "unknown PLY format " + quoted(f));
      state.report.format = "PLY (" + std::string(f) + ")";
      has_format = true;
    }
    else if(keyword == "element")
    {
      Ply_element e;
      e.name = std::string(in.token(false));
      e.header_line = line;
      long long count = -1;
      if(e.name.empty() || !parse_integer(in.token(false), count) || count < 0)
        return state.fail_at_line(line, "an element needs a name and a non-negative count");
      e.count = static_cast<unsigned long long>(count);
      elements.push_back(e);
    }
    else if(keyword == "property")
    {
      if(elements.empty())
        return state.fail_at_line(line, "a property before any element");
      Ply_property p;
      std::string_view t = in.token(false);
      if(t == "list")
      {
        p.count_type = ply_type(in.token(false));
        p.type = ply_type(in.token(false));
        if(p.count_type == Ply_type::NONE || p.type == Ply_type::NONE || !ply_is_integer(p.count_type))
          return state.fail_at_line(line, "a list property needs an integer count type and a value type");
      }
      else if((p.type = ply_type(t)) == Ply_type::NONE)
        return state.fail_at_line(line, "unknown PLY property type " + quoted(t));
      p.name = std::string(in.token(false));
      elements.back().properties.push_back(p);
    }
    else
      return state.fail_at_line(line, "unknown PLY header line starting with " + quoted(keyword));
    in.skip_line();
  }
  if(!has_format)
    return state.fail(Error_code::ERROR_MALFORMED_FILE, "the PLY header has no format line");
  const std::size_t body_line = in.line() + 1;
  Ply_values values(in.after_line(), end, encoding, body_line);

  // Every element's records fit in the bytes left.
  {
    std::size_t left = values.bytes_left();
    for(const Ply_element& e : elements)
    {
      std::size_t record = 0;
      for(const Ply_property& p : e.properties)
        record += p.is_list() ? values.min_size(p.count_type) : values.min_size(p.type);
      if(!count_fits(e.count, record, left))
        return state.fail_at_line(e.header_line, declared_too_many(("'" + e.name + "' elements").c_str(), e.count,
                                                                   values.bytes_left(), record));
      left -= std::size_t(e.count) * record;
    }
  }

  std::size_t strips = 0, strip_triangles = 0, strip_joins = 0, skipped_elements = 0;
  bool has_vertices = false;
  std::vector<long long> list;
  for(const Ply_element& e : elements)
  {
    const bool is_vertex = e.name == "vertex" || e.name == "vertices";
    const bool is_face = e.name == "face" || e.name == "faces";
    const bool is_strip = e.name == "tristrips";
    int coordinate_of[3] = {-1, -1, -1};
    int index_list = -1;
    for(std::size_t k = 0; k < e.properties.size(); ++k)
    {
      const Ply_property& p = e.properties[k];
      if(is_vertex && !p.is_list() && (p.name == "x" || p.name == "y" || p.name == "z"))
        coordinate_of[p.name[0] - 'x'] = int(k);
      if((is_face || is_strip) && p.is_list() && (p.name == "vertex_indices" || p.name == "vertex_index") &&
         ply_is_integer(p.type))
        index_list = int(k);
    }
    if(is_vertex)
    {
      if(coordinate_of[0] < 0 || coordinate_of[1] < 0 || coordinate_of[2] < 0)
        return state.fail_at_line(e.header_line, "the vertex element lacks one of the properties x, y, z");
      has_vertices = true;
      points.reserve(points.size() + std::size_t(e.count));
    }
    else if(is_face || is_strip)
    {
      if(index_list < 0)
        return state.fail_at_line(e.header_line, "the '" + e.name + "' element has no integer list vertex_indices");
      if(is_face) polygons.reserve(polygons.size() + std::min<std::size_t>(std::size_t(e.count), values.bytes_left() / 8));
    }
    else
      ++skipped_elements;
    for(unsigned long long r = 0; r < e.count; ++r)
    {
      double xyz[3] = {0, 0, 0};
      for(std::size_t k = 0; k < e.properties.size(); ++k)
      {
        const Ply_property& p = e.properties[k];
        double value = 0;
        if(!values.read(p.is_list() ? p.count_type : p.type, value))
          return state.fail(Error_code::ERROR_MALFORMED_FILE, values.where() + ": the data ends, or a value is not a number, in '" +
                                                  e.name + "' " + std::to_string(r) + " of the " +
                                                  std::to_string(e.count) + " the header declares");
        if(!p.is_list())
        {
          for(int c = 0; c < 3; ++c)
            if(coordinate_of[c] == int(k)) xyz[c] = value;
          continue;
        }
        if(!(value >= 0 && value <= double(max_records(values.min_size(p.type), values.bytes_left()))))
        {
          std::ostringstream out;
          out << values.where() << ": '" << e.name << "' " << r << " declares a list of " << std::setprecision(15)
              << value << " items, more than the rest of the file holds";
          return state.fail(Error_code::ERROR_MALFORMED_FILE, out.str());
        }
        const std::size_t n = std::size_t(value);
        const bool keep = int(k) == index_list;
        if(keep) list.clear();
        for(std::size_t j = 0; j < n; ++j)
        {
          if(!values.read(p.type, value))
            return state.fail(Error_code::ERROR_MALFORMED_FILE, values.where() + ": the data ends, or a value is not a number, in '" +
                                                    e.name + "' " + std::to_string(r));
          if(!keep) continue;
          // A strip of unsigned indices restarts at the type's largest value.
          if(is_strip && !(value < double(std::uint64_t(1) << (8 * ply_size(p.type))) - 1.))
            value = -1;
          list.push_back(value < 9e18 ? static_cast<long long>(value) : (std::numeric_limits<long long>::max)());
        }
      }
      if(is_vertex)
        points.push_back(make_point<Point>(xyz[0], xyz[1], xyz[2]));
      else if(is_face)
      {
        Polygon polygon;
        for(long long index : list)
        {
          if(index < 0)
            return state.fail(Error_code::ERROR_INVALID_VERTEX_INDEX, "face " + std::to_string(r) + " refers to vertex " +
                                                          std::to_string(index));
          push_index(polygon, first_point + std::size_t(index));
        }
        polygons.push_back(polygon);
      }
      else if(is_strip)
        decode_triangle_strips(list, first_point, polygons, strips, strip_triangles, strip_joins);
    }
  }
  if(!has_vertices)
    return state.fail(Error_code::ERROR_MALFORMED_FILE, "the PLY file has no vertex element");
  for(std::size_t f = first_polygon; f < polygons.size(); ++f)
    for(auto index : polygons[f])
      if(std::size_t(index) >= points.size())
        return state.fail(Error_code::ERROR_INVALID_VERTEX_INDEX, "a face refers to vertex " +
                                                      std::to_string(std::size_t(index) - first_point) + ", but the file has " +
                                                      std::to_string(points.size() - first_point) + " vertices");
  if(strips != 0)
    state.report.notes.push_back("decoded " + std::to_string(strips) + " triangle strip" + (strips == 1 ? "" : "s") +
                                 " (PLY element tristrips, which CGAL 5.5's PLY reader skips) into " +
                                 std::to_string(strip_triangles) + " triangles" +
                                 (strip_joins == 0 ? std::string()
                                                   : ", leaving out the " + std::to_string(strip_joins) +
                                                     " zero-area triangles that join strips"));
  if(skipped_elements != 0)
    state.report.notes.push_back("read past " + std::to_string(skipped_elements) + " PLY element" +
                                 (skipped_elements == 1 ? "" : "s") + " other than vertex, face and tristrips");
  return true;
}

// The first bytes of a file whose extension is not known, to suggest one.
inline std::string guess_format(const std::string& bytes)
{
  std::size_t i = 0;
  while(i < bytes.size() && Text_cursor::is_blank(bytes[i])) ++i;
  const std::string head = bytes.substr(i, 16);
  Off_header h;
  const std::string first_word = head.substr(0, head.find_first_of(" \t\r\n"));
  if(parse_off_keyword(first_word, h)) return "OFF (.off)";
  if(head.compare(0, 3, "ply") == 0) return "PLY (.ply)";
  if(head.compare(0, 5, "solid") == 0) return "STL (.stl)";
  if(head.compare(0, 2, "v ") == 0 || head.compare(0, 1, "#") == 0) return "OBJ (.obj)";
  return std::string();
}

} // namespace reading
} // namespace internal

/// \ingroup PkgGlobalConformalParameterizationValidation
///
/// \brief reads the points and polygons of a mesh file, and says precisely
/// what is wrong with a file it cannot read.
///
/// The format follows the extension, in any case: `.off` (OFF and its
/// variants COFF, NOFF, STOFF, 4OFF, nOFF with dimension 3, ascii or
/// `BINARY`), `.obj`, `.ply` (ascii or binary, with faces or triangle strips),
/// `.stl` (ascii or binary) and `.ts` (GOCAD). OFF, OBJ and PLY are read by
/// this function itself, STL and GOCAD by CGAL's readers (`CGAL::IO::read_STL()`,
/// `CGAL::IO::read_GOCAD()`). The reasons are limitations of CGAL 5.5's
/// readers, which are documented in the user manual (section "Reading
/// Meshes"): its OFF reader wants a face on one line, overruns a buffer on
/// some colour fields and allocates whatever a header declares; its PLY
/// reader skips triangle strips and allocates whatever a list count declares.
/// Here, every count a header declares (vertices, faces, elements, list
/// lengths) is checked against the bytes left in the file before anything is
/// reserved, so a hostile header costs at most a few times the file's size.
/// Numbers are parsed independently of the process's locale.
///
/// The errors, each with a message naming the file and, in a text file, the line:
///  - `Error_code::ERROR_FILE_NOT_FOUND`: no file of that name;
///  - `Error_code::ERROR_FILE_NOT_READABLE`: it exists but cannot be read (permissions, a directory);
///  - `Error_code::ERROR_UNKNOWN_FILE_FORMAT`: an extension that is none of the above
///    (the message suggests one when the contents look like a known format);
///  - `Error_code::ERROR_EMPTY_FILE`: the file has no byte other than white space;
///  - `Error_code::ERROR_UNSUPPORTED_FILE_FEATURE`: a valid file using a feature that is not
///    read (nOFF of a dimension other than 3, binary COFF);
///  - `Error_code::ERROR_MALFORMED_FILE`: a syntax error, a truncated file, or a header
///    that declares more than the file holds;
///  - `Error_code::ERROR_INVALID_VERTEX_INDEX`: a face refers to a vertex the file does not have.
///
/// A file that is read but holds no face is not an error here; the
/// validation reports it (`Error_code::ERROR_EMPTY_MESH`).
///
/// \tparam PointRange a model of `BackInsertionSequence` whose value type is a
///         point type constructible from three `double`s (such as a CGAL kernel's `Point_3`).
/// \tparam PolygonRange a model of `BackInsertionSequence` whose value type is a
///         `BackInsertionSequence` of an integral type (such as `std::vector<std::size_t>`).
/// \param path the file to read.
/// \param points receives the points, appended.
/// \param polygons receives the polygons, appended, as indices into `points`.
/// \return a `File_read_report`: the error if any, the format read, and notes
///         on what was read in a particular way or skipped.
template <class PointRange, class PolygonRange>
File_read_report read_polygon_soup_file(const std::string& path, PointRange& points, PolygonRange& polygons)
{
  namespace R = internal::reading;
  File_read_report report;
  R::Reader_state state{report, path};

  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if(status.type() == std::filesystem::file_type::not_found)
  {
    state.fail(Error_code::ERROR_FILE_NOT_FOUND, "no such file");
    return report;
  }
  if(ec)
  {
    state.fail(Error_code::ERROR_FILE_NOT_READABLE, ec.message());
    return report;
  }
  if(std::filesystem::is_directory(status))
  {
    state.fail(Error_code::ERROR_FILE_NOT_READABLE, "is a directory, not a file");
    return report;
  }
  std::ifstream file(path, std::ios::binary);
  if(!file)
  {
    state.fail(Error_code::ERROR_FILE_NOT_READABLE, std::string("cannot be opened: ") + std::strerror(errno));
    return report;
  }
  std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if(file.bad())
  {
    state.fail(Error_code::ERROR_FILE_NOT_READABLE, "a read error occurred");
    return report;
  }
  if(std::all_of(bytes.begin(), bytes.end(), [](char c) { return R::Text_cursor::is_blank(c); }))
  {
    state.fail(Error_code::ERROR_EMPTY_FILE, bytes.empty() ? "the file is empty (0 bytes)"
                                               : "the file holds only white space (" + std::to_string(bytes.size()) +
                                                 " bytes)");
    return report;
  }

  const std::string extension = R::lower_case(std::filesystem::path(path).extension().string());
  const char* begin = bytes.data();
  const char* end = begin + bytes.size();
  const std::size_t points_before = points.size(), polygons_before = polygons.size();
  bool read = false;
  if(extension == ".off")
  {
    report.format = "OFF";
    read = R::read_off(begin, end, state, points, polygons);
  }
  else if(extension == ".obj")
  {
    report.format = "OBJ";
    read = R::read_obj(begin, end, state, points, polygons);
  }
  else if(extension == ".ply")
  {
    report.format = "PLY";
    read = R::read_ply(begin, end, state, points, polygons);
  }
  else if(extension == ".stl" || extension == ".ts")
  {
    // CGAL's STL reader merges equal points and allocates nothing from the
    // file's triangle count; its GOCAD reader is line based.
    report.format = extension == ".stl" ? "STL" : "GOCAD";
    std::istringstream in(bytes);
    std::vector<std::vector<std::size_t> > faces;
    typedef typename PointRange::value_type Point;
    std::vector<Point> read_points;
    read = extension == ".stl" ? CGAL::IO::read_STL(in, read_points, faces)
                               : CGAL::IO::read_GOCAD(in, read_points, faces);
    if(!read)
      state.fail(Error_code::ERROR_MALFORMED_FILE, "CGAL's " + report.format + " reader cannot parse it");
    else
    {
      for(const std::vector<std::size_t>& f : faces)
      {
        typename PolygonRange::value_type polygon;
        for(std::size_t i : f) R::push_index(polygon, points_before + i);
        polygons.push_back(polygon);
      }
      points.insert(points.end(), read_points.begin(), read_points.end());
    }
  }
  else
  {
    const std::string guess = R::guess_format(bytes);
    state.fail(Error_code::ERROR_UNKNOWN_FILE_FORMAT,
               (extension.empty() ? std::string("the file name has no extension")
                                  : "unknown extension " + R::quoted(extension)) +
               "; the formats read are OFF (.off), OBJ (.obj), PLY (.ply), STL (.stl) and GOCAD (.ts)" +
               (guess.empty() ? std::string() : "; its contents look like " + guess));
  }
  if(!read)
  {
    // Nothing half-read is left behind.
    points.erase(points.begin() + std::ptrdiff_t(points_before), points.end());
    polygons.erase(polygons.begin() + std::ptrdiff_t(polygons_before), polygons.end());
  }
  return report;
}

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_IO_READ_POLYGON_SOUP_FILE_H
