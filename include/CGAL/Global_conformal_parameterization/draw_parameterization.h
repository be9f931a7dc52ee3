// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_DRAW_PARAMETERIZATION_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_DRAW_PARAMETERIZATION_H

/// \file draw_parameterization.h
/// A headless software rasteriser: a parameterized mesh drawn with a
/// checkerboard texture, or its UV layout, into an RGB image in memory
/// (`write_png()` saves it). No GPU, no display, no dependency beyond CGAL.

#include <CGAL/Global_conformal_parameterization/Chart_domain.h>
#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/internal/foreign_vertex.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationPictures
/// An 8-bit color: red, green, blue.
typedef std::array<unsigned char, 3> Rgb_color;

/// \ingroup PkgGlobalConformalParameterizationPictures
/// An 8-bit RGB image in memory.
struct Rgb_image
{
  int width = 0;                    ///< Number of columns.
  int height = 0;                   ///< Number of rows.
  /// Three bytes (red, green, blue) per pixel, row-major, top row first:
  /// pixel (column, row) starts at byte `3 * (row * width + column)`.
  std::vector<unsigned char> pixels;

  /// The color of the pixel at `column`, `row`.
  /// \param column in [0, `width`).
  /// \param row in [0, `height`), 0 at the top.
  /// \return its three bytes.
  Rgb_color pixel(int column, int row) const
  {
    const std::size_t i = 3 * (std::size_t(row) * std::size_t(width) + std::size_t(column));
    return Rgb_color{{pixels[i], pixels[i + 1], pixels[i + 2]}};
  }
};

/// \ingroup PkgGlobalConformalParameterizationPictures
/// Options of `render_textured_mesh()` and `render_uv_layout()`; each member
/// says which of the two reads it.
struct Render_options
{
  int width = 1024;                 ///< Image width in pixels, in [1, 8192].
  int height = 1024;                ///< Image height in pixels, in [1, 8192].
  /// Fraction of the width and of the height left empty on each side, in
  /// [0, 0.5): the drawing is scaled (aspect ratio kept) and centred to fill
  /// the rest in one direction.
  double margin = 0.1;
  Rgb_color background_color{{255, 255, 255}}; ///< Color of the pixels that show nothing.

  /// Textured mesh: side of one checker square in units of texture coordinate;
  /// 0 (default) chooses about 16 squares along the square root of the total
  /// UV area, rounded so that a whole number of squares spans one unit (or one
  /// square a whole number of units): a period 1 of the UVs then tiles without a seam.
  double checker_size = 0.;
  Rgb_color first_checker_color{{236, 232, 220}};  ///< Textured mesh: squares with an even \f$\lfloor u/s\rfloor + \lfloor v/s\rfloor\f$.
  Rgb_color second_checker_color{{58, 96, 168}};   ///< Textured mesh: the other squares.
  Rgb_color untextured_color{{170, 170, 170}};     ///< Textured mesh: faces whose UVs are not all finite.
  /// Textured mesh: the light that reaches every surface, in [0, 1]; the rest
  /// comes from a light near the eye, two-sided (back faces are lit alike).
  double ambient = 0.3;
  /// Textured mesh: brightness factor, in [0, 1], of the faces seen from
  /// behind (against their orientation), so that the inside of a bordered
  /// surface reads as such.
  double back_face_brightness = 0.6;
  /// Textured mesh: interpolate area-weighted vertex normals (smooth) or use face normals (flat).
  bool smooth_shading = true;
  /// Textured mesh: the direction the camera looks along (from the eye towards
  /// the object). Zero (default): automatic, along the axis of least spread of
  /// the vertices (so the object is seen broadside), tilted by 30 degrees.
  std::array<double, 3> view_direction{{0., 0., 0.}};
  /// Textured mesh: a vector that points up in the image (its part orthogonal
  /// to the view direction is used). Zero (default): automatic, so that the
  /// axis of largest spread of the vertices runs along the width.
  std::array<double, 3> up{{0., 0., 0.}};

  /// Radius in pixels of the disks that mark points (a dark rim of 1.5 pixels is added), >= 0.
  double marker_radius = 8.;
  Rgb_color marker_color{{220, 30, 30}}; ///< Fill color of the markers.

  /// UV layout: draw every edge faintly, 1 pixel wide, when the median edge is
  /// at least 3 pixels long (finer meshes would turn dark).
  bool draw_edges = true;
  /// UV layout: width in pixels, >= 0, of the dark outline of the layout:
  /// border edges, cut edges (whose two sides have different UVs), edges
  /// between charts. 0 draws none.
  double outline_width = 1.5;
};

/// \ingroup PkgGlobalConformalParameterizationPictures
/// The orthographic projection a picture was drawn with, so that a caller can
/// find where a point appears. Pixel (i, j) covers [i, i + 1) x [j, j + 1) in
/// (column, row) coordinates; rows grow downwards. A UV layout is drawn with
/// `right` = (1, 0, 0), `up` = (0, 1, 0) and the UV point (u, v) taken as (u, v, 0).
struct Orthographic_camera
{
  std::array<double, 3> right{{1., 0., 0.}};       ///< Unit vector along which the column grows.
  std::array<double, 3> up{{0., 1., 0.}};          ///< Unit vector towards the top of the image.
  std::array<double, 3> towards_eye{{0., 0., 1.}}; ///< Unit vector from the object to the eye: `right` x `up`.
  double scale = 1.;                               ///< Pixels per unit of length.
  double column_offset = 0.;                       ///< Column of the origin.
  double row_offset = 0.;                          ///< Row of the origin.

  /// The image position and depth of a point.
  /// \param p a point (x, y, z).
  /// \return (column, row, depth): column = `column_offset` + `scale` p.`right`,
  ///         row = `row_offset` - `scale` p.`up`, depth = p.`towards_eye` (larger is nearer).
  std::array<double, 3> project(const std::array<double, 3>& p) const
  {
    const auto dot = [&p](const std::array<double, 3>& a) { return p[0] * a[0] + p[1] * a[1] + p[2] * a[2]; };
    return {{column_offset + scale * dot(right), row_offset - scale * dot(up), dot(towards_eye)}};
  }
};

/// \ingroup PkgGlobalConformalParameterizationPictures
/// What `render_textured_mesh()` or `render_uv_layout()` did.
struct Render_result
{
  Error_code code = Error_code::OK;              ///< `Error_code::OK`, or why nothing was drawn (the image is then empty).
  std::string message;               ///< Details of a failure.
  /// Faces whose three corner UVs are not all finite: drawn in
  /// `Render_options::untextured_color` by `render_textured_mesh()`, left out
  /// by `render_uv_layout()`.
  std::size_t faces_without_uv = 0;
  std::size_t drawn_markers = 0;     ///< Markers drawn (visible ones, for `render_textured_mesh()`).
  Orthographic_camera camera;        ///< The projection used.
};

/// \ingroup PkgGlobalConformalParameterizationPictures
/// What `render_uv_layout()` draws over the layout.
struct Uv_layout_overlay
{
  std::vector<std::complex<double> > markers; ///< UV points drawn as disks (e.g. zeros of the form).
  std::vector<Chart_domain> domains;          ///< Parallelograms drawn as outlines (e.g. chart domains).
};

/// \ingroup PkgGlobalConformalParameterizationPictures
/// The fill color of chart `chart` in `render_uv_layout()`: light colors whose
/// hues turn by the golden angle from one chart to the next, so that charts
/// with close indices differ clearly; grey for a negative index.
/// \param chart a chart index.
/// \return its color.
inline Rgb_color chart_color(int chart)
{
  if(chart < 0)
    return Rgb_color{{200, 200, 200}};
  const double hue = std::fmod(30. + 137.50776405 * double(chart), 360.) / 60.; // in [0, 6)
  const double saturation = 0.45, value = 0.96;
  const double c = value * saturation, x = c * (1. - std::abs(std::fmod(hue, 2.) - 1.)), m = value - c;
  double rgb[3] = {0., 0., 0.};
  const int sector = int(hue);
  const int first = (sector + 1) % 6 / 2, second = (7 - sector) % 3;  // channel holding c, channel holding x
  rgb[first] = c;
  rgb[second] = x;
  Rgb_color color;
  for(int k = 0; k < 3; ++k)
    color[k] = (unsigned char)(std::lround(255. * (rgb[k] + m)));
  return color;
}

namespace internal {
namespace pictures {

typedef std::array<double, 3> Vec3;

inline Vec3 minus(const Vec3& a, const Vec3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
inline double dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross3(const Vec3& a, const Vec3& b)
{
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
inline Vec3 combine(double s, const Vec3& a, double t, const Vec3& b)
{
  return {{s * a[0] + t * b[0], s * a[1] + t * b[1], s * a[2] + t * b[2]}};
}
// Scales a to unit length; false (a unchanged) if it is zero or not finite.
inline bool normalize(Vec3& a)
{
  const double length = std::sqrt(dot3(a, a));
  if(!(length > 0.) || !std::isfinite(length))
    return false;
  a = combine(1. / length, a, 0., a);
  return true;
}
inline bool is_finite(const Vec3& a) { return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]); }

// Unit eigenvectors of a symmetric 3x3 matrix by cyclic Jacobi rotations, by
// increasing eigenvalue, each with its largest component positive so that the
// default view does not depend on arbitrary signs.
inline std::array<Vec3, 3> principal_axes(std::array<Vec3, 3> a)
{
  std::array<Vec3, 3> v = {{{{1., 0., 0.}}, {{0., 1., 0.}}, {{0., 0., 1.}}}}; // columns are eigenvectors
  for(int sweep = 0; sweep < 50; ++sweep)
  {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diagonal = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if(!(off > 1e-30 * diagonal))
      break;
    for(int p = 0; p < 2; ++p)
      for(int q = p + 1; q < 3; ++q)
      {
        if(a[p][q] == 0.)
          continue;
        const double theta = (a[q][q] - a[p][p]) / (2. * a[p][q]);
        const double t = (theta >= 0. ? 1. : -1.) / (std::abs(theta) + std::sqrt(theta * theta + 1.));
        const double c = 1. / std::sqrt(t * t + 1.), s = t * c;
        for(int k = 0; k < 3; ++k) // A <- A J
        {
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for(int k = 0; k < 3; ++k) // A <- J^T A
        {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for(int k = 0; k < 3; ++k)
        {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  std::array<int, 3> order = {{0, 1, 2}};
  std::sort(order.begin(), order.end(), [&a](int i, int j) { return a[i][i] < a[j][j]; });
  std::array<Vec3, 3> axes;
  for(int i = 0; i < 3; ++i)
  {
    Vec3 axis = {{v[0][order[i]], v[1][order[i]], v[2][order[i]]}};
    int largest = 0;
    for(int k = 1; k < 3; ++k)
      if(std::abs(axis[k]) > std::abs(axis[largest]))
        largest = k;
    axes[i] = axis[largest] < 0. ? combine(-1., axis, 0., axis) : axis;
  }
  return axes;
}

inline bool check_options(const Render_options& o, Render_result& result)
{
  const auto fail = [&result](const std::string& message) {
    result.code = Error_code::ERROR_WRONG_PARAMETER;
    result.message = message;
    return false;
  };
  if(o.width < 1 || o.width > 8192 || o.height < 1 || o.height > 8192)
    return fail("the image size must be in [1, 8192] x [1, 8192], not " + std::to_string(o.width) + " x " +
                std::to_string(o.height));
  if(!(o.margin >= 0. && o.margin < 0.5))
    return fail("the margin must be in [0, 0.5)");
  if(!(o.checker_size >= 0.) || !std::isfinite(o.checker_size))
    return fail("the checker size must be finite and >= 0");
  if(!(o.ambient >= 0. && o.ambient <= 1.) || !(o.back_face_brightness >= 0. && o.back_face_brightness <= 1.))
    return fail("the ambient light and the back face brightness must be in [0, 1]");
  if(!(o.marker_radius >= 0.) || !std::isfinite(o.marker_radius) || !(o.outline_width >= 0.) ||
     !std::isfinite(o.outline_width))
    return fail("the marker radius and the outline width must be finite and >= 0");
  if(!is_finite(o.view_direction) || !is_finite(o.up))
    return fail("the view direction and the up vector must be finite");
  return true;
}

// A box in the plane of the image, in camera units.
struct Box_2
{
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  void add(double x, double y)
  {
    lo[0] = (std::min)(lo[0], x);
    hi[0] = (std::max)(hi[0], x);
    lo[1] = (std::min)(lo[1], y);
    hi[1] = (std::max)(hi[1], y);
  }
};

// Scales and centres the camera so that `box` fills the image minus the
// margins, aspect ratio kept; false if coordinates so large that they
// overflow made the camera non-finite.
inline bool fit_camera(const Box_2& box, const Render_options& o, Orthographic_camera& camera, Render_result& result)
{
  const double room_x = double(o.width) * (1. - 2. * o.margin), room_y = double(o.height) * (1. - 2. * o.margin);
  const double sx = box.hi[0] > box.lo[0] ? room_x / (box.hi[0] - box.lo[0]) : std::numeric_limits<double>::infinity();
  const double sy = box.hi[1] > box.lo[1] ? room_y / (box.hi[1] - box.lo[1]) : std::numeric_limits<double>::infinity();
  camera.scale = (std::min)(sx, sy);
  if(!std::isfinite(camera.scale)) // a single point
    camera.scale = 1.;
  camera.column_offset = 0.5 * double(o.width) - camera.scale * (0.5 * box.lo[0] + 0.5 * box.hi[0]);
  camera.row_offset = 0.5 * double(o.height) + camera.scale * (0.5 * box.lo[1] + 0.5 * box.hi[1]);
  if(!(camera.scale > 0.) || !std::isfinite(camera.column_offset) || !std::isfinite(camera.row_offset) ||
     !is_finite(camera.right) || !is_finite(camera.up) || !is_finite(camera.towards_eye))
  {
    result.code = Error_code::ERROR_NON_FINITE_COORDINATE;
    result.message = "the coordinates are too large to be drawn (they overflow)";
    return false;
  }
  return true;
}

inline void start_image(const Render_options& o, Rgb_image& image)
{
  image.width = o.width;
  image.height = o.height;
  image.pixels.resize(3 * std::size_t(o.width) * std::size_t(o.height));
  for(std::size_t i = 0; i < image.pixels.size(); i += 3)
    for(int k = 0; k < 3; ++k)
      image.pixels[i + std::size_t(k)] = o.background_color[k];
}

// Mixes `color` into pixel (column, row) with weight alpha in [0, 1].
inline void blend(Rgb_image& image, int column, int row, const Rgb_color& color, double alpha)
{
  if(column < 0 || row < 0 || column >= image.width || row >= image.height || !(alpha > 0.))
    return;
  unsigned char* p = &image.pixels[3 * (std::size_t(row) * std::size_t(image.width) + std::size_t(column))];
  for(int k = 0; k < 3; ++k)
    p[k] = (unsigned char)(std::lround((1. - alpha) * double(p[k]) + alpha * double(color[k])));
}

inline double coverage(double distance_inside) { return (std::min)(1., (std::max)(0., distance_inside + 0.5)); }

// An antialiased disk of `radius` pixels with a dark rim, centred at (x, y) in
// (column, row) coordinates.
inline void draw_marker(Rgb_image& image, double x, double y, double radius, const Rgb_color& color)
{
  const double rim = 1.5, outer = radius + rim;
  const Rgb_color dark = {{25, 25, 25}};
  for(int row = int(std::floor(y - outer - 1.)); row <= int(std::ceil(y + outer + 1.)); ++row)
    for(int column = int(std::floor(x - outer - 1.)); column <= int(std::ceil(x + outer + 1.)); ++column)
    {
      const double dx = double(column) + 0.5 - x, dy = double(row) + 0.5 - y;
      const double d = std::sqrt(dx * dx + dy * dy);
      blend(image, column, row, dark, coverage(outer - d));
      blend(image, column, row, color, coverage(radius - d));
    }
}

// An antialiased segment of `width` pixels with round caps, from (x0, y0) to
// (x1, y1) in (column, row) coordinates: each pixel of a band around the line
// is visited once and covered by its distance to the segment.
inline void draw_segment(Rgb_image& image, double x0, double y0, double x1, double y1, double width,
                         const Rgb_color& color, double opacity)
{
  const double r = 0.5 * width, dx = x1 - x0, dy = y1 - y0, length2 = dx * dx + dy * dy;
  const bool steep = std::abs(dy) > std::abs(dx); // walk along the longer axis
  const double a0 = steep ? y0 : x0, b0 = steep ? x0 : y0, da = steep ? dy : dx, db = steep ? dx : dy;
  const double band = (r + 1.) * (length2 > 0. ? std::sqrt(length2) / std::abs(da) : 1.);
  const double a_lo = (std::min)(a0, a0 + da), a_hi = (std::max)(a0, a0 + da);
  for(int i = int(std::floor(a_lo - r - 1.)); i <= int(std::ceil(a_hi + r + 1.)); ++i)
  {
    const double a = (std::min)(a_hi, (std::max)(a_lo, double(i) + 0.5));
    const double b = da != 0. ? b0 + (a - a0) * db / da : b0;
    for(int j = int(std::floor(b - band)); j <= int(std::ceil(b + band)); ++j)
    {
      const int column = steep ? j : i, row = steep ? i : j;
      const double px = double(column) + 0.5 - x0, py = double(row) + 0.5 - y0;
      const double t = length2 > 0. ? (std::min)(1., (std::max)(0., (px * dx + py * dy) / length2)) : 0.;
      const double ex = px - t * dx, ey = py - t * dy;
      blend(image, column, row, color, opacity * coverage(r - std::sqrt(ex * ex + ey * ey)));
    }
  }
}

// Fixed-point screen coordinates, 1/256 pixel: the edge functions are exact
// integers, so a pixel centre on an edge shared by two triangles is inside
// both, and no pixel between adjacent triangles is missed.
const std::int64_t subpixel = 256;

inline std::int64_t to_fixed(double x) { return std::llround(x * double(subpixel)); }

inline std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// Calls fragment(column, row, b0, b1, b2) for every pixel whose centre is in
// the triangle (either orientation; degenerate ones are skipped), with the
// barycentric coordinates of the centre.
template <class Fragment>
void rasterize_triangle(const std::int64_t (&x)[3], const std::int64_t (&y)[3], int width, int height,
                        Fragment&& fragment)
{
  const std::int64_t area = (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]);
  if(area == 0)
    return;
  const std::int64_t half = subpixel / 2;
  const auto first = [half](std::int64_t lo) { return floor_div(lo - half + subpixel - 1, subpixel); };
  const auto last = [half](std::int64_t hi) { return floor_div(hi - half, subpixel); };
  const std::int64_t c0 = (std::max)(std::int64_t(0), first((std::min)({x[0], x[1], x[2]})));
  const std::int64_t c1 = (std::min)(std::int64_t(width - 1), last((std::max)({x[0], x[1], x[2]})));
  const std::int64_t r0 = (std::max)(std::int64_t(0), first((std::min)({y[0], y[1], y[2]})));
  const std::int64_t r1 = (std::min)(std::int64_t(height - 1), last((std::max)({y[0], y[1], y[2]})));
  if(c0 > c1 || r0 > r1)
    return;
  const std::int64_t sign = area > 0 ? 1 : -1;
  const double inverse_area = 1. / double(area);
  // w_k: edge function of the edge opposite corner k, at a pixel centre.
  std::int64_t step_x[3], step_y[3], w_row[3];
  const std::int64_t px = c0 * subpixel + half, py = r0 * subpixel + half;
  for(int k = 0; k < 3; ++k)
  {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    step_x[k] = -(y[b] - y[a]) * subpixel;
    step_y[k] = (x[b] - x[a]) * subpixel;
    w_row[k] = (x[b] - x[a]) * (py - y[a]) - (y[b] - y[a]) * (px - x[a]);
  }
  for(std::int64_t row = r0; row <= r1; ++row)
  {
    std::int64_t w[3] = {w_row[0], w_row[1], w_row[2]};
    for(std::int64_t column = c0; column <= c1; ++column)
    {
      if(sign * w[0] >= 0 && sign * w[1] >= 0 && sign * w[2] >= 0)
        fragment(int(column), int(row), double(w[0]) * inverse_area, double(w[1]) * inverse_area,
                 double(w[2]) * inverse_area);
      for(int k = 0; k < 3; ++k)
        w[k] += step_x[k];
    }
    for(int k = 0; k < 3; ++k)
      w_row[k] += step_y[k];
  }
}

// Checks that `tm` has faces, all triangles.
template <class TriangleMesh>
bool check_faces(const TriangleMesh& tm, Render_result& result)
{
  if(faces(tm).begin() == faces(tm).end())
  {
    result.code = Error_code::ERROR_EMPTY_MESH;
    result.message = "the mesh has no face";
    return false;
  }
  std::size_t f_index = 0;
  for(auto f : faces(tm))
  {
    const auto h = halfedge(f, tm);
    if(next(next(next(h, tm), tm), tm) != h || next(h, tm) == h || next(next(h, tm), tm) == h)
    {
      result.code = Error_code::ERROR_NON_TRIANGLE_FACE;
      result.message = "face " + std::to_string(f_index) + " is not a triangle";
      return false;
    }
    ++f_index;
  }
  return true;
}

// Checks that `tm` is a non-empty triangle mesh with finite points, and
// numbers its vertices in `index`, their points in `points`.
template <class TriangleMesh, class VertexPointMap, class VertexIndexMap>
bool read_mesh(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap index, std::vector<Vec3>& points,
               Render_result& result)
{
  if(!check_faces(tm, result))
    return false;
  points.clear();
  for(auto v : vertices(tm))
  {
    const auto& p = get(vpm, v);
    const Vec3 q = {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
    if(!is_finite(q))
    {
      result.code = Error_code::ERROR_NON_FINITE_COORDINATE;
      result.message = "vertex " + std::to_string(points.size()) + " has a non-finite coordinate";
      return false;
    }
    put(index, v, int(points.size()));
    points.push_back(q);
  }
  return true;
}

// The UVs of the corners of face(h) at target(h), target(next(h)),
// target(next(next(h))); false if one is not finite.
template <class TriangleMesh, class HalfedgeUVMap, class Halfedge>
bool face_uvs(const TriangleMesh& tm, const HalfedgeUVMap& uv, Halfedge h, double (&u)[3], double (&v)[3])
{
  bool finite = true;
  for(int k = 0; k < 3; ++k, h = next(h, tm))
  {
    const auto& q = get(uv, h);
    u[k] = CGAL::to_double(q.x());
    v[k] = CGAL::to_double(q.y());
    finite = finite && std::isfinite(u[k]) && std::isfinite(v[k]);
  }
  return finite;
}

// The checker side of `Render_options::checker_size` = 0.
inline double automatic_checker_size(double uv_area)
{
  if(!(uv_area > 0.) || !std::isfinite(uv_area))
    return 1.;
  const double per_unit = 16. / std::sqrt(uv_area);
  return per_unit >= 1. ? 1. / std::round(per_unit) : std::round(1. / per_unit);
}

// The camera axes: given by the options, or the principal axes of the points
// (look along the one of least spread, tilted towards the middle one by 30
// degrees, with the one of largest spread across).
inline bool choose_axes(const std::vector<Vec3>& points, const Render_options& o, Orthographic_camera& camera,
                        Render_result& result)
{
  Vec3 mean = {{0., 0., 0.}};
  for(const Vec3& p : points)
    mean = combine(1., mean, 1. / double(points.size()), p);
  std::array<Vec3, 3> covariance = {{{{0., 0., 0.}}, {{0., 0., 0.}}, {{0., 0., 0.}}}};
  for(const Vec3& p : points)
  {
    const Vec3 d = minus(p, mean);
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        covariance[i][j] += d[i] * d[j];
  }
  const std::array<Vec3, 3> axes = principal_axes(covariance);
  Vec3 eye = combine(-1., o.view_direction, 0., o.view_direction);
  if(!normalize(eye))
  {
    const double tilt = 30. * 3.14159265358979323846 / 180.;
    eye = combine(std::cos(tilt), axes[0], std::sin(tilt), axes[1]);
  }
  Vec3 right = {{0., 0., 0.}};
  if(dot3(o.up, o.up) > 0.)
  {
    right = cross3(o.up, eye);
    if(dot3(right, right) < 1e-12 * dot3(o.up, o.up) || !normalize(right))
    {
      result.code = Error_code::ERROR_WRONG_PARAMETER;
      result.message = "the up vector is parallel to the view direction";
      return false;
    }
  }
  else // the first axis, from the largest spread, far enough from the view direction
    for(int i = 2; i >= 0; --i)
    {
      right = minus(axes[i], combine(dot3(axes[i], eye), eye, 0., eye));
      if(dot3(right, right) > 0.1 && normalize(right))
        break;
    }
  camera.towards_eye = eye;
  camera.right = right;
  camera.up = cross3(eye, right);
  return true;
}

} // namespace pictures
} // namespace internal

/// \ingroup PkgGlobalConformalParameterizationPictures
///
/// Draws `tm` with a two-color checkerboard texture read from its UVs, under
/// an orthographic camera: every face is z-buffered (no hole or crack between
/// adjacent triangles), its texture coordinate interpolated per pixel from its
/// corner UVs, and the color modulated by Lambert shading (`ambient` plus a
/// two-sided light near the eye). The default view sees the object broadside
/// and fits it to the image within the margins.
///
/// Markers are drawn as disks on top of the surface, whole, when their point
/// is not hidden: when, at its pixel or one of the eight around it, no surface
/// lies in front of it by more than 1% of the diagonal of the bounding box of
/// the mesh (so a marker on the front surface shows, one on the far side does not).
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `VertexListGraph`,
///         whose points have `x()`, `y()`, `z()`.
/// \tparam HalfedgeUVMap a readable property map from halfedges to a 2D point
///         type (`x()`, `y()`): the UV of the corner at `target(h)` in `face(h)`,
///         as `Holomorphic_one_forms::integrate()` writes it.
/// \tparam VertexRange a range of `vertex_descriptor`s of `tm`.
/// \param tm the mesh (not modified).
/// \param uv the UV of every corner.
/// \param markers the vertices to mark (e.g. zeros of a form).
/// \param options image size, colors, view; see `Render_options`.
/// \param image the output (emptied on failure).
/// \param np optional named parameters: `vertex_point_map` (default `get(CGAL::vertex_point, tm)`).
/// \return `Error_code::OK`, or `Error_code::ERROR_WRONG_PARAMETER` (options out of range, or a marker
///         that is not a vertex of `tm`), `Error_code::ERROR_EMPTY_MESH`, `Error_code::ERROR_NON_TRIANGLE_FACE`,
///         `Error_code::ERROR_NON_FINITE_COORDINATE` (a point); faces with non-finite UVs are
///         counted and drawn untextured.
template <class TriangleMesh, class HalfedgeUVMap, class VertexRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Render_result render_textured_mesh(const TriangleMesh& tm, HalfedgeUVMap uv, const VertexRange& markers,
                                   const Render_options& options, Rgb_image& image,
                                   const NamedParameters& np = CGAL::parameters::default_values())
{
  using namespace internal::pictures;
  Render_result result;
  image = Rgb_image();
  if(!check_options(options, result))
    return result;
  result.message = internal::foreign_vertex_message(tm, markers, "marker");
  if(!result.message.empty())
  {
    result.code = Error_code::ERROR_WRONG_PARAMETER;
    return result;
  }
  const auto vpm = parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                                get_const_property_map(CGAL::vertex_point, tm));
  auto index = get(CGAL::dynamic_vertex_property_t<int>(), tm);
  std::vector<Vec3> points;
  if(!read_mesh(tm, vpm, index, points, result) || !choose_axes(points, options, result.camera, result))
    return result;
  Orthographic_camera& camera = result.camera;
  Box_2 box;
  for(const Vec3& p : points)
    box.add(dot3(p, camera.right), dot3(p, camera.up));
  if(!fit_camera(box, options, camera, result))
    return result;

  // Projected vertices, area-weighted vertex normals, and the UV area.
  std::vector<std::int64_t> screen_x(points.size()), screen_y(points.size());
  std::vector<double> depth(points.size());
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    const std::array<double, 3> q = camera.project(points[i]);
    screen_x[i] = to_fixed(q[0]);
    screen_y[i] = to_fixed(q[1]);
    depth[i] = q[2];
  }
  std::vector<Vec3> normals(options.smooth_shading ? points.size() : 0, Vec3{{0., 0., 0.}});
  double uv_area = 0.;
  for(auto f : faces(tm))
  {
    const auto h = halfedge(f, tm);
    const int a = get(index, target(h, tm)), b = get(index, target(next(h, tm), tm)),
              c = get(index, source(h, tm));
    if(options.smooth_shading)
    {
      const Vec3 n = cross3(minus(points[b], points[a]), minus(points[c], points[a]));
      for(int i : {a, b, c})
        normals[i] = combine(1., normals[i], 1., n);
    }
    double u[3], v[3];
    if(face_uvs(tm, uv, h, u, v))
      uv_area += 0.5 * std::abs((u[1] - u[0]) * (v[2] - v[0]) - (v[1] - v[0]) * (u[2] - u[0]));
  }
  for(Vec3& n : normals)
    normalize(n);
  const double checker = options.checker_size > 0. ? options.checker_size : automatic_checker_size(uv_area);

  // A light near the eye, slightly above and to the left, so that the shape
  // reads better than under a pure headlight.
  Vec3 light = combine(1., camera.towards_eye, 0.35, combine(1., camera.up, -0.6, camera.right));
  normalize(light);

  start_image(options, image);
  std::vector<double> z_buffer(std::size_t(options.width) * std::size_t(options.height),
                               -std::numeric_limits<double>::infinity());
  for(auto f : faces(tm))
  {
    const auto h = halfedge(f, tm);
    const int corner[3] = {get(index, target(h, tm)), get(index, target(next(h, tm), tm)),
                           get(index, source(h, tm))};
    double u[3], v[3];
    const bool textured = face_uvs(tm, uv, h, u, v);
    if(!textured)
      ++result.faces_without_uv;
    Vec3 face_normal = cross3(minus(points[corner[1]], points[corner[0]]), minus(points[corner[2]], points[corner[0]]));
    normalize(face_normal);
    const double brightness = dot3(face_normal, camera.towards_eye) < 0. ? options.back_face_brightness : 1.;
    const std::int64_t x[3] = {screen_x[corner[0]], screen_x[corner[1]], screen_x[corner[2]]};
    const std::int64_t y[3] = {screen_y[corner[0]], screen_y[corner[1]], screen_y[corner[2]]};
    rasterize_triangle(x, y, options.width, options.height, [&](int column, int row, double b0, double b1, double b2) {
      const std::size_t pixel = std::size_t(row) * std::size_t(options.width) + std::size_t(column);
      const double z = b0 * depth[corner[0]] + b1 * depth[corner[1]] + b2 * depth[corner[2]];
      if(!(z > z_buffer[pixel]))
        return;
      z_buffer[pixel] = z;
      Vec3 n = face_normal;
      if(options.smooth_shading)
      {
        n = combine(b0, normals[corner[0]], b1, normals[corner[1]]);
        n = combine(1., n, b2, normals[corner[2]]);
        if(!normalize(n))
          n = face_normal;
      }
      const double intensity = brightness * (options.ambient + (1. - options.ambient) * std::abs(dot3(n, light)));
      const Rgb_color* color = &options.untextured_color;
      if(textured)
      {
        const double s = std::floor((b0 * u[0] + b1 * u[1] + b2 * u[2]) / checker) +
                         std::floor((b0 * v[0] + b1 * v[1] + b2 * v[2]) / checker);
        color = std::floor(0.5 * s) == 0.5 * s ? &options.first_checker_color : &options.second_checker_color;
      }
      for(int k = 0; k < 3; ++k) // intensity <= 1: no overflow
        image.pixels[3 * pixel + std::size_t(k)] = (unsigned char)(intensity * double((*color)[k]) + 0.5);
    });
  }

  // Markers, after the surface so that they are on top.
  double diagonal2 = 0.;
  {
    Vec3 lo = points.front(), hi = points.front();
    for(const Vec3& p : points)
      for(int k = 0; k < 3; ++k)
      {
        lo[k] = (std::min)(lo[k], p[k]);
        hi[k] = (std::max)(hi[k], p[k]);
      }
    diagonal2 = dot3(minus(hi, lo), minus(hi, lo));
  }
  const double tolerance = 0.01 * std::sqrt(diagonal2);
  for(auto vertex : markers)
  {
    const std::array<double, 3> q = camera.project(points[std::size_t(get(index, vertex))]);
    const int column = int(std::floor(q[0])), row = int(std::floor(q[1]));
    bool visible = false;
    for(int j = row - 1; j <= row + 1; ++j)
      for(int i = column - 1; i <= column + 1; ++i)
        visible = visible || (i >= 0 && j >= 0 && i < options.width && j < options.height &&
                              z_buffer[std::size_t(j) * std::size_t(options.width) + std::size_t(i)] <= q[2] + tolerance);
    if(visible)
    {
      draw_marker(image, q[0], q[1], options.marker_radius, options.marker_color);
      ++result.drawn_markers;
    }
  }
  return result;
}

/// \ingroup PkgGlobalConformalParameterizationPictures
///
/// Draws the UV layout of `tm`: every face's UV triangle filled with the color
/// of its chart (`chart_color()`), its edges faint and thin (see
/// `Render_options::draw_edges`), the outline of the layout dark (see
/// `Render_options::outline_width`), then the overlay: the domains' outlines
/// and the markers. The layout and the overlay are fitted to the image within
/// the margins, aspect ratio kept, v upwards.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `EdgeListGraph`.
/// \tparam HalfedgeUVMap a readable property map from halfedges to a 2D point
///         type: the UV of the corner at `target(h)` in `face(h)`.
/// \tparam FaceChartMap a readable property map from faces to `int`.
/// \param tm the mesh (not modified).
/// \param uv the UV of every corner.
/// \param chart_of_face the chart of every face.
/// \param overlay markers and parallelograms to draw over the layout.
/// \param options image size, margin, background, markers; see `Render_options`.
/// \param image the output (emptied on failure).
/// \return `Error_code::OK`, or `Error_code::ERROR_WRONG_PARAMETER` (options out of range),
///         `Error_code::ERROR_EMPTY_MESH`, `Error_code::ERROR_NON_TRIANGLE_FACE`, `Error_code::ERROR_NON_FINITE_COORDINATE`
///         (no face with finite UVs, or a non-finite overlay); faces with
///         non-finite UVs are counted and left out.
template <class TriangleMesh, class HalfedgeUVMap, class FaceChartMap>
Render_result render_uv_layout(const TriangleMesh& tm, HalfedgeUVMap uv, FaceChartMap chart_of_face,
                               const Uv_layout_overlay& overlay, const Render_options& options, Rgb_image& image)
{
  using namespace internal::pictures;
  Render_result result;
  image = Rgb_image();
  if(!check_options(options, result))
    return result;
  if(!check_faces(tm, result))
    return result;
  for(const Chart_domain& d : overlay.domains)
    if(!std::isfinite(std::abs(d.origin) + std::abs(d.first_side) + std::abs(d.second_side)))
    {
      result.code = Error_code::ERROR_NON_FINITE_COORDINATE;
      result.message = "a domain of the overlay has a non-finite coordinate";
      return result;
    }
  for(const std::complex<double>& z : overlay.markers)
    if(!std::isfinite(std::abs(z)))
    {
      result.code = Error_code::ERROR_NON_FINITE_COORDINATE;
      result.message = "a marker of the overlay has a non-finite coordinate";
      return result;
    }

  // Fit every finite corner UV, the domains' corners and the markers.
  Box_2 box;
  std::size_t textured_faces = 0;
  for(auto f : faces(tm))
  {
    double u[3], v[3];
    if(!face_uvs(tm, uv, halfedge(f, tm), u, v))
      continue;
    ++textured_faces;
    for(int k = 0; k < 3; ++k)
      box.add(u[k], v[k]);
  }
  result.faces_without_uv = std::size_t(std::distance(faces(tm).begin(), faces(tm).end())) - textured_faces;
  if(textured_faces == 0)
  {
    result.code = Error_code::ERROR_NON_FINITE_COORDINATE;
    result.message = "no face has finite UVs";
    return result;
  }
  for(const Chart_domain& d : overlay.domains)
    for(int k = 0; k < 4; ++k)
    {
      const std::complex<double> z = d.point(double(k % 2), double(k / 2));
      box.add(z.real(), z.imag());
    }
  for(const std::complex<double>& z : overlay.markers)
    box.add(z.real(), z.imag());
  Orthographic_camera& camera = result.camera;
  if(!fit_camera(box, options, camera, result))
    return result;
  const auto column_of = [&camera](double u) { return camera.column_offset + camera.scale * u; };
  const auto row_of = [&camera](double v) { return camera.row_offset - camera.scale * v; };

  start_image(options, image);
  std::vector<double> edge_lengths; // in pixels, one side per face
  edge_lengths.reserve(textured_faces);
  for(auto f : faces(tm))
  {
    const auto h = halfedge(f, tm);
    double u[3], v[3];
    if(!face_uvs(tm, uv, h, u, v))
      continue;
    std::int64_t x[3], y[3];
    for(int k = 0; k < 3; ++k)
    {
      x[k] = to_fixed(column_of(u[k]));
      y[k] = to_fixed(row_of(v[k]));
    }
    edge_lengths.push_back(camera.scale * std::sqrt((u[1] - u[0]) * (u[1] - u[0]) + (v[1] - v[0]) * (v[1] - v[0])));
    const Rgb_color color = chart_color(int(get(chart_of_face, f)));
    rasterize_triangle(x, y, options.width, options.height, [&](int column, int row, double, double, double) {
      unsigned char* p = &image.pixels[3 * (std::size_t(row) * std::size_t(options.width) + std::size_t(column))];
      for(int k = 0; k < 3; ++k)
        p[k] = color[k];
    });
  }

  // Edges: an edge is on the outline unless both sides are faces of the same
  // chart that give its two ends the same UVs.
  const Rgb_color dark = {{30, 30, 30}};
  // The median, not the mean: a few long faces (a bad map) must not turn a
  // dense layout dark.
  std::nth_element(edge_lengths.begin(), edge_lengths.begin() + std::ptrdiff_t(edge_lengths.size() / 2),
                   edge_lengths.end());
  const bool faint_edges = options.draw_edges && edge_lengths[edge_lengths.size() / 2] >= 3.;
  const double extent = camera.scale > 0. ? 1e-9 * double((std::max)(options.width, options.height)) / camera.scale : 0.;
  for(int outline = 0; outline < 2; ++outline) // faint edges first, the outline over them
    for(auto e : edges(tm))
    {
      const auto h = halfedge(e, tm), o = opposite(h, tm);
      double uh[3], vh[3], uo[3], vo[3]; // corners at target(h), target(next(h)), source(h)
      const bool side_h = !is_border(h, tm) && face_uvs(tm, uv, h, uh, vh);
      const bool side_o = !is_border(o, tm) && face_uvs(tm, uv, o, uo, vo);
      // In face(o), target(o) = source(h) is corner 0 and source(o) = target(h) is corner 2.
      const bool same = side_h && side_o &&
                        get(chart_of_face, face(h, tm)) == get(chart_of_face, face(o, tm)) &&
                        std::abs(uh[0] - uo[2]) <= extent && std::abs(vh[0] - vo[2]) <= extent &&
                        std::abs(uh[2] - uo[0]) <= extent && std::abs(vh[2] - vo[0]) <= extent;
      if(outline == 0 ? (same && faint_edges) : (!same && options.outline_width > 0.))
        for(int side = 0; side < (same ? 1 : 2); ++side)
        {
          const double* u = side == 0 ? uh : uo;
          const double* v = side == 0 ? vh : vo;
          if(side == 0 ? side_h : side_o)
            draw_segment(image, column_of(u[0]), row_of(v[0]), column_of(u[2]), row_of(v[2]),
                         outline ? options.outline_width : 1.,
                         dark, outline ? 1. : 0.35);
        }
    }

  const Rgb_color domain_color = {{10, 10, 90}};
  for(const Chart_domain& d : overlay.domains)
    for(int k = 0; k < 4; ++k)
    {
      static const double corner_s[5] = {0., 1., 1., 0., 0.}, corner_t[5] = {0., 0., 1., 1., 0.};
      const std::complex<double> a = d.point(corner_s[k], corner_t[k]), b = d.point(corner_s[k + 1], corner_t[k + 1]);
      draw_segment(image, column_of(a.real()), row_of(a.imag()), column_of(b.real()), row_of(b.imag()), 2.5,
                   domain_color, 1.);
    }
  for(const std::complex<double>& z : overlay.markers)
    draw_marker(image, column_of(z.real()), row_of(z.imag()), options.marker_radius, options.marker_color);
  result.drawn_markers = overlay.markers.size();
  return result;
}

/// \ingroup PkgGlobalConformalParameterizationPictures
/// `render_uv_layout()` with every face in chart 0 and no overlay.
/// \tparam TriangleMesh a model of `FaceListGraph` and `EdgeListGraph`.
/// \tparam HalfedgeUVMap a readable property map from halfedges to a 2D point type.
/// \param tm the mesh (not modified).
/// \param uv the UV of every corner.
/// \param options image size, margin, background; see `Render_options`.
/// \param image the output (emptied on failure).
/// \return as `render_uv_layout()`.
template <class TriangleMesh, class HalfedgeUVMap>
Render_result render_uv_layout(const TriangleMesh& tm, HalfedgeUVMap uv, const Render_options& options,
                               Rgb_image& image)
{
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  return render_uv_layout(tm, uv, CGAL::Constant_property_map<face_descriptor, int>(0), Uv_layout_overlay(),
                          options, image);
}

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_DRAW_PARAMETERIZATION_H
