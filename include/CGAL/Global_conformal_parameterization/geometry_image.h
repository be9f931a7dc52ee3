// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_GEOMETRY_IMAGE_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_GEOMETRY_IMAGE_H

#include <CGAL/Global_conformal_parameterization/Chart_domain.h>
#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/make_surfaces.h>
#include <CGAL/Global_conformal_parameterization/internal/geometry_image_sampling.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationAtlas
/// A conformal geometry image (Gu and Yau, SGP 2003, section 6.3; Gu, Gortler
/// and Hoppe 2002): one chart of a conformal atlas resampled on a regular
/// `size` x `size` grid of its parallelogram domain. Pixel (i, j) is the
/// sample at the domain point with coordinates
/// \f$(s, t) = ((i + 1/2)/N, (j + 1/2)/N)\f$ (see `Chart_domain::coordinates()`),
/// i along `first_side` and j along `second_side`; it is stored at index
/// `j * size + i` of every array. For a periodic domain the samples of row
/// N - 1 and row 0 are one pixel apart across the identified sides, so the
/// image is seamlessly periodic. Filled by `sample_geometry_image()`.
struct Geometry_image
{
  /// Marks a pixel covered by no face in `faces`.
  static constexpr std::size_t no_face = internal::no_pixel_face;
  /// Largest accepted `size` (the arrays then hold 16.7 million pixels).
  static constexpr std::size_t max_size = 4096;

  Error_code code = Error_code::OK;  ///< `Error_code::OK`, or why the image is empty.
  std::string message;   ///< Details of a failure.
  std::size_t size = 0;  ///< N, the number of pixels along each side.
  Chart_domain domain;   ///< The sampled domain (its `periodic` flag decides how the mesh is rebuilt).
  /// `true` when the chart's faces are clockwise in (s, t) (a clockwise pair
  /// of sides, or an orientation-reversing map): the rebuilt mesh then uses
  /// clockwise grid triangles, so that it keeps the orientation of the input.
  bool reversed_orientation = false;
  /// The point of the input surface at each pixel, interpolated linearly in
  /// the covering face; (0, 0, 0) at an invalid pixel.
  std::vector<std::array<double, 3> > positions;
  /// The unit normal of the input at each pixel: its area-weighted vertex
  /// normals, interpolated linearly in the covering face and renormalised;
  /// (0, 0, 0) at an invalid pixel.
  std::vector<std::array<double, 3> > normals;
  /// 1 where a face of the chart covers the pixel centre, 0 elsewhere.
  std::vector<unsigned char> valid;
  /// The covering face, by its position in the iteration order of `faces(tm)`, or `no_face`.
  std::vector<std::size_t> faces;
  /// Number of valid pixels (N^2 when a periodic chart covers its domain).
  std::size_t number_of_valid_pixels = 0;

  /// \brief the array index of pixel (i, j).
  /// \param i the column, along `first_side`, in [0, N).
  /// \param j the row, along `second_side`, in [0, N).
  /// \return `j * size + i`.
  std::size_t index(std::size_t i, std::size_t j) const { return j * size + i; }
};

/// \ingroup PkgGlobalConformalParameterizationAtlas
/// The image `write_pfm()` writes.
enum class Geometry_image_channel
{
  POSITIONS, ///< x, y, z as the three colour channels ("PF").
  NORMALS,   ///< the unit normal as the three colour channels ("PF").
  MASK       ///< 1 at valid pixels, 0 elsewhere, greyscale ("Pf").
};

/// \ingroup PkgGlobalConformalParameterizationAtlas
/// The reconstruction error of a geometry image, from `geometry_image_errors()`.
///
/// Distances are measured between the faces of the chart and the mesh that
/// `geometry_image_to_mesh()` rebuilds, each way, at sample points: the
/// vertices and the face centroids of the mesh measured, each at its exact
/// distance to the other mesh (AABB tree). They are relative to the length of
/// the diagonal of the bounding box of the whole input mesh.
///
/// Normal error at each vertex of the rebuilt mesh (each valid pixel of a
/// rebuilt triangle): the angle between the rebuilt mesh's area-weighted vertex
/// normal and the input normal stored in `Geometry_image::normals` at that pixel.
struct Geometry_image_errors
{
  Error_code code = Error_code::OK;        ///< `Error_code::OK`, or why nothing was measured.
  std::string message;         ///< Details of a failure.
  double bounding_box_diagonal = 0.; ///< Length of the diagonal of the input's bounding box.
  double image_to_input = 0.;  ///< Largest distance from the rebuilt mesh to the chart, relative.
  double input_to_image = 0.;  ///< Largest distance from the chart to the rebuilt mesh, relative.
  double hausdorff = 0.;       ///< Two-sided Hausdorff distance: the larger of the two above.
  double mean_normal_angle = 0.; ///< Mean normal angle error over the rebuilt vertices, in degrees.
  double max_normal_angle = 0.;  ///< Largest normal angle error, in degrees.
  std::size_t valid_pixels = 0;      ///< `Geometry_image::number_of_valid_pixels`.
  std::size_t rebuilt_vertices = 0;  ///< Valid pixels used by a rebuilt triangle (where normals are compared).
  std::size_t rebuilt_faces = 0;     ///< Triangles of the rebuilt mesh.
};

/// \ingroup PkgGlobalConformalParameterizationAtlas
/// \brief resamples one chart of a conformal atlas on an N x N grid of its domain.
///
/// Each pixel centre (see `Geometry_image`) is located in the chart's faces by
/// their UVs and gets the position and normal interpolated there. A periodic
/// domain identifies UVs modulo the lattice \f$\mathbb{Z}a + \mathbb{Z}b\f$ of
/// its sides: each face is first translated by the lattice vector that brings
/// its centroid into the parallelogram, and pixel indices wrap around, so a
/// face that straddles a side covers the pixels on both sides. If the faces
/// cover the parallelogram once modulo the lattice, every pixel is valid.
/// Otherwise, pixels outside every face are invalid. A pixel centre on an edge
/// (up to \f$10^{-9}\f$ in (s, t)) belongs to the face in which it lies
/// deepest. Time: O(F + N^2) for faces of bounded size in pixels.
///
/// \tparam TriangleMesh a model of `FaceListGraph`.
/// \tparam HalfedgeUVMap a readable property map from halfedges to a 2D point
///         type with `x()` and `y()`: the UV of the corner at `target(h)` in
///         `face(h)`, as written by `Holomorphic_one_forms::integrate()`.
/// \tparam FaceChartMap a readable property map from faces to an integer type.
/// \param tm the input mesh (not modified).
/// \param uv_map the UV of every corner of the chart's faces.
/// \param chart_map the chart of every face.
/// \param chart the chart to sample.
/// \param domain the chart's parallelogram; when `periodic`, its sides must be
///        the periods of the chart's UVs.
/// \param size N, at least 2 (at least 3 when periodic, so that the
///        wrap-around grid is a simplicial torus) and at most `Geometry_image::max_size`.
/// \param np optional named parameter `vertex_point_map` (default `get(CGAL::vertex_point, tm)`).
/// \return the image; its `code` is `Error_code::ERROR_WRONG_PARAMETER` for a bad size, a
///         degenerate domain, a chart without faces, or a face of a periodic
///         chart that spans a whole period; `Error_code::ERROR_NON_FINITE_COORDINATE` for a
///         NaN or infinite point or UV; `Error_code::ERROR_NON_TRIANGLE_FACE`.
template <class TriangleMesh, class HalfedgeUVMap, class FaceChartMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Geometry_image sample_geometry_image(const TriangleMesh& tm, HalfedgeUVMap uv_map, FaceChartMap chart_map,
                                     int chart, const Chart_domain& domain, std::size_t size,
                                     const NamedParameters& np = CGAL::parameters::default_values())
{
  Geometry_image image;
  image.domain = domain;
  const std::size_t min_size = domain.periodic ? 3 : 2;
  if(size < min_size || size > Geometry_image::max_size)
  {
    image.code = Error_code::ERROR_WRONG_PARAMETER;
    image.message = "the image size " + std::to_string(size) + " is not in [" + std::to_string(min_size) + ", " +
                    std::to_string(Geometry_image::max_size) + "]";
    return image;
  }
  const double area = domain.signed_area();
  const double sides = std::abs(domain.first_side) * std::abs(domain.second_side);
  if(!std::isfinite(std::abs(domain.origin)) || !std::isfinite(area) || !std::isfinite(sides) ||
     !(std::abs(area) > 1e-12 * sides))
  {
    image.code = Error_code::ERROR_WRONG_PARAMETER;
    image.message = "the chart domain is degenerate (its sides are parallel, zero or not finite)";
    return image;
  }
  const auto vpm = parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                                get_const_property_map(CGAL::vertex_point, tm));
  const internal::Chart_triangles<TriangleMesh> mesh = internal::extract_chart_triangles(tm, vpm, chart_map, chart);
  if(mesh.code != Error_code::OK)
  {
    image.code = mesh.code;
    image.message = mesh.message;
    return image;
  }

  // Corners in (s, t); a periodic face is brought next to the parallelogram.
  std::vector<std::array<internal::Vector_2d, 3> > st_faces(mesh.triangles.size());
  double oriented_area = 0.;
  for(std::size_t f = 0; f < st_faces.size(); ++f)
  {
    auto h = halfedge(mesh.chart_faces[f], tm);
    for(int k = 0; k < 3; ++k, h = next(h, tm))
    {
      const auto& uv = get(uv_map, h);
      domain.coordinates(std::complex<double>(CGAL::to_double(uv.x()), CGAL::to_double(uv.y())),
                         st_faces[f][k][0], st_faces[f][k][1]);
      if(!std::isfinite(st_faces[f][k][0]) || !std::isfinite(st_faces[f][k][1]))
      {
        image.code = Error_code::ERROR_NON_FINITE_COORDINATE;
        image.message = "a corner of face " + std::to_string(mesh.face_index[f]) + " has a non-finite UV";
        return image;
      }
    }
    std::array<internal::Vector_2d, 3>& q = st_faces[f];
    if(domain.periodic)
      for(int c = 0; c < 2; ++c)
      {
        const double lo = (std::min)({q[0][c], q[1][c], q[2][c]}), hi = (std::max)({q[0][c], q[1][c], q[2][c]});
        if(hi - lo >= 1.)
        {
          image.code = Error_code::ERROR_WRONG_PARAMETER;
          image.message = "face " + std::to_string(mesh.face_index[f]) +
                          " spans a whole period of the domain: the domain's sides are not the chart's periods";
          return image;
        }
        const double shift = std::floor((q[0][c] + q[1][c] + q[2][c]) / 3.);
        for(internal::Vector_2d& corner : q)
          corner[c] -= shift;
      }
    oriented_area += (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[1][1] - q[0][1]) * (q[2][0] - q[0][0]);
  }
  image.reversed_orientation = oriented_area < 0.;

  const std::vector<internal::Pixel_hit> hits = internal::rasterize(st_faces, size, domain.periodic);
  image.size = size;
  image.positions.assign(size * size, internal::Vector_3d{{0., 0., 0.}});
  image.normals = image.positions;
  image.valid.assign(size * size, 0);
  image.faces.assign(size * size, Geometry_image::no_face);
  for(std::size_t p = 0; p < hits.size(); ++p)
  {
    if(hits[p].face == internal::no_pixel_face)
      continue;
    const internal::Index_triangle& t = mesh.triangles[hits[p].face];
    for(int k = 0; k < 3; ++k)
      for(int c = 0; c < 3; ++c)
      {
        image.positions[p][c] += hits[p].weights[k] * mesh.points[t[k]][c];
        image.normals[p][c] += hits[p].weights[k] * mesh.normals[t[k]][c];
      }
    const double length = internal::norm(image.normals[p]);
    if(length > 0.)
      for(double& c : image.normals[p])
        c /= length;
    image.valid[p] = 1;
    image.faces[p] = mesh.face_index[hits[p].face];
    ++image.number_of_valid_pixels;
  }
  return image;
}

/// \cond SKIP_IN_MANUAL
namespace internal {

inline std::vector<Index_triangle> grid_triangles(const Geometry_image& image)
{
  return grid_triangles(image.size, image.domain.periodic, image.reversed_orientation, image.valid,
                        image.positions);
}

inline bool is_well_formed(const Geometry_image& image)
{
  const std::size_t n2 = image.size * image.size;
  return image.code == Error_code::OK && image.size >= (image.domain.periodic ? 3u : 2u) &&
         image.size <= Geometry_image::max_size &&
         image.positions.size() == n2 && image.normals.size() == n2 && image.valid.size() == n2;
}

} // namespace internal
/// \endcond

/// \ingroup PkgGlobalConformalParameterizationAtlas
/// \brief rebuilds the regular mesh of a geometry image.
///
/// One vertex per valid pixel of a kept quad; a grid quad is kept when its four
/// pixels are valid, and split into two triangles along its shorter diagonal
/// in space. For a periodic domain the grid wraps around (quads between column
/// N - 1 and column 0, and between row N - 1 and row 0): a periodic chart whose
/// pixels are all valid gives a closed mesh of genus 1 with N^2 vertices and
/// 2 N^2 triangles. Without periodicity, a pixel where kept quads meet only at
/// a corner is duplicated, so that `out` is vertex-manifold. The triangles have
/// the orientation of the input's faces.
/// \tparam PolygonMesh a model of `MutableFaceGraph` with an internal vertex
///         point property map whose point type is a 3D point of a CGAL kernel.
/// \param image a geometry image with `code == Error_code::OK`.
/// \param out the output mesh (cleared first).
/// \return `Error_code::OK`; `Error_code::ERROR_WRONG_PARAMETER` if `image` is not a successful image;
///         `Error_code::ERROR_EMPTY_MESH` if no quad has four valid pixels.
template <class PolygonMesh>
Error_code geometry_image_to_mesh(const Geometry_image& image, PolygonMesh& out)
{
  CGAL::clear(out);
  if(!internal::is_well_formed(image))
    return Error_code::ERROR_WRONG_PARAMETER;
  const std::vector<internal::Index_triangle> triangles = internal::grid_triangles(image);
  if(triangles.empty())
    return Error_code::ERROR_EMPTY_MESH;
  // Renumber the pixels that the triangles use.
  std::vector<std::size_t> vertex_of_pixel(image.positions.size(), internal::no_pixel_face);
  std::vector<internal::Mesh_point<PolygonMesh> > points;
  std::vector<std::vector<std::size_t> > polygons;
  polygons.reserve(triangles.size());
  for(const internal::Index_triangle& t : triangles)
  {
    std::vector<std::size_t> polygon;
    for(std::size_t p : t)
    {
      if(vertex_of_pixel[p] == internal::no_pixel_face)
      {
        vertex_of_pixel[p] = points.size();
        points.push_back(internal::to_point<PolygonMesh>(image.positions[p]));
      }
      polygon.push_back(vertex_of_pixel[p]);
    }
    polygons.push_back(polygon);
  }
  // The soup is consistently oriented; this only duplicates pinched vertices.
  CGAL::Polygon_mesh_processing::orient_polygon_soup(points, polygons);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, out);
  return Error_code::OK;
}

/// \ingroup PkgGlobalConformalParameterizationAtlas
/// \brief measures how well the mesh rebuilt from a geometry image reproduces the chart.
///
/// See `Geometry_image_errors` for what is measured. Time:
/// O((V + F + N^2) log(F + N^2)) for a chart of V vertices and F faces.
/// \tparam TriangleMesh a model of `FaceListGraph`.
/// \tparam FaceChartMap a readable property map from faces to an integer type.
/// \param tm the input mesh the image was sampled from (not modified).
/// \param chart_map the chart of every face.
/// \param chart the sampled chart.
/// \param image the image, from `sample_geometry_image()` with the same mesh and chart.
/// \param np optional named parameter `vertex_point_map` (default `get(CGAL::vertex_point, tm)`).
/// \return the errors; `code` is `Error_code::ERROR_WRONG_PARAMETER` for an unsuccessful
///         image or a chart without faces, `Error_code::ERROR_EMPTY_MESH` if the rebuilt
///         mesh has no non-degenerate triangle, or a code of the input mesh's
///         checks (as in `sample_geometry_image()`).
template <class TriangleMesh, class FaceChartMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Geometry_image_errors geometry_image_errors(const TriangleMesh& tm, FaceChartMap chart_map, int chart,
                                            const Geometry_image& image,
                                            const NamedParameters& np = CGAL::parameters::default_values())
{
  Geometry_image_errors errors;
  if(!internal::is_well_formed(image))
  {
    errors.code = Error_code::ERROR_WRONG_PARAMETER;
    errors.message = "the geometry image is not a successful result of sample_geometry_image()";
    return errors;
  }
  const auto vpm = parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                                get_const_property_map(CGAL::vertex_point, tm));
  const internal::Chart_triangles<TriangleMesh> mesh = internal::extract_chart_triangles(tm, vpm, chart_map, chart);
  if(mesh.code != Error_code::OK)
  {
    errors.code = mesh.code;
    errors.message = mesh.message;
    return errors;
  }
  internal::Vector_3d lo = mesh.points.front(), hi = lo;
  for(const internal::Vector_3d& p : mesh.points)
    for(int c = 0; c < 3; ++c)
    {
      lo[c] = (std::min)(lo[c], p[c]);
      hi[c] = (std::max)(hi[c], p[c]);
    }
  errors.bounding_box_diagonal = internal::norm(internal::difference(hi, lo));

  const std::vector<internal::Index_triangle> triangles = internal::grid_triangles(image);
  const double forward = internal::one_sided_distance(image.positions, triangles, mesh.points, mesh.triangles);
  const double backward = internal::one_sided_distance(mesh.points, mesh.triangles, image.positions, triangles);
  if(forward < 0. || backward < 0.)
  {
    errors.code = Error_code::ERROR_EMPTY_MESH;
    errors.message = std::string(forward < 0. ? "the chart" : "the mesh rebuilt from the geometry image") +
                     " has no non-degenerate triangle";
    return errors;
  }
  errors.image_to_input = forward / errors.bounding_box_diagonal;
  errors.input_to_image = backward / errors.bounding_box_diagonal;
  errors.hausdorff = (std::max)(errors.image_to_input, errors.input_to_image);

  const double degrees = 180. / 3.14159265358979323846;
  const std::vector<internal::Vector_3d> rebuilt = internal::area_weighted_normals(image.positions, triangles);
  double angle_sum = 0.;
  for(std::size_t p = 0; p < rebuilt.size(); ++p)
  {
    const internal::Vector_3d& n = rebuilt[p];
    if(!(internal::norm(n) > 0.))
      continue;
    const double angle =
      degrees * std::atan2(internal::norm(internal::cross(n, image.normals[p])), internal::dot(n, image.normals[p]));
    angle_sum += angle;
    errors.max_normal_angle = (std::max)(errors.max_normal_angle, angle);
    ++errors.rebuilt_vertices;
  }
  errors.mean_normal_angle = errors.rebuilt_vertices > 0 ? angle_sum / double(errors.rebuilt_vertices) : 0.;
  errors.valid_pixels = image.number_of_valid_pixels;
  errors.rebuilt_faces = triangles.size();
  return errors;
}

/// \ingroup PkgGlobalConformalParameterizationAtlas
/// \brief writes one channel of a geometry image as a Portable Float Map.
///
/// The file is a PFM image: the header "PF" (three channels) or "Pf" (one),
/// the width and height N, and the scale -1 (negative: little-endian), each on
/// its own line, then N x N pixels of 32-bit IEEE floats, little-endian on
/// every platform. PFM stores its rows from bottom to top: the first row of
/// the file is row j = 0 of the image, so with i to the right and j upwards the
/// picture shows the domain as it lies in the plane. Invalid pixels are written
/// as 0 (see the `MASK` channel).
/// \param filename the output file.
/// \param image a geometry image with `code == Error_code::OK`.
/// \param channel positions, normals or the validity mask.
/// \return `true` if the file was written; `false` for an unsuccessful image or an I/O error.
inline bool write_pfm(const std::string& filename, const Geometry_image& image, Geometry_image_channel channel)
{
  if(!internal::is_well_formed(image))
    return false;
  std::ofstream out(filename, std::ios::binary);
  if(!out)
    return false;
  const bool grey = channel == Geometry_image_channel::MASK;
  out << (grey ? "Pf" : "PF") << '\n' << image.size << ' ' << image.size << "\n-1.0\n";
  const auto write_float = [&out](double value) {
    const float f = float(value);
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    const char bytes[4] = {char(bits & 0xff), char((bits >> 8) & 0xff), char((bits >> 16) & 0xff),
                           char((bits >> 24) & 0xff)};
    out.write(bytes, 4);
  };
  const std::vector<std::array<double, 3> >& values =
    channel == Geometry_image_channel::NORMALS ? image.normals : image.positions;
  for(std::size_t p = 0; p < image.valid.size(); ++p)
  {
    if(grey)
      write_float(image.valid[p] ? 1. : 0.);
    else
      for(double c : values[p])
        write_float(image.valid[p] ? c : 0.);
  }
  return bool(out);
}

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_GEOMETRY_IMAGE_H
