// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_ERROR_CODE_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_ERROR_CODE_H

#include <CGAL/Global_conformal_parameterization/version.h>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationEnums
///
/// Errors a caller can cause. Every function of the package that can fail on
/// its input returns one of these codes (never asserts on input), together
/// with a message that names the offending element.
///
/// A scoped enumeration (since 0.14): written `Error_code::OK`, its names
/// cannot clash with those of CGAL's Surface_mesh_parameterization
/// (`OK`, `ERROR_EMPTY_MESH`, ... with other values) under using directives.
enum class Error_code : int
{
  OK,                              ///< Success.
  ERROR_EMPTY_MESH,                ///< The input has no face.
  ERROR_NON_TRIANGLE_FACE,         ///< A face does not have exactly three vertices.
  ERROR_INVALID_VERTEX_INDEX,      ///< A polygon of a soup refers to a point that does not exist.
  ERROR_NON_FINITE_COORDINATE,     ///< A point has a NaN or infinite coordinate.
  ERROR_DEGENERATE_FACE,           ///< A face is collinear (zero area, decided with exact predicates), repeats a vertex, or is too small for double precision (an edge below 2^-200, an area below 2^-401).
  ERROR_NON_MANIFOLD_EDGE,         ///< An edge is shared by more than two faces.
  ERROR_NON_MANIFOLD_VERTEX,       ///< The faces around a vertex form more than one fan.
  ERROR_INCONSISTENT_ORIENTATION,  ///< Orientable, but two faces traverse a shared edge in the same direction.
  ERROR_NON_ORIENTABLE,            ///< The surface admits no consistent orientation (e.g. a Möbius strip).
  ERROR_DISCONNECTED,              ///< The mesh has more than one connected component (or an isolated vertex).
  ERROR_NO_HOLOMORPHIC_FORMS,      ///< The surface is a sphere or a disk: it has no holomorphic one-form (with horizontal boundary).
  ERROR_CANNOT_SOLVE_LINEAR_SYSTEM,///< The sparse solver failed to factor or solve.
  ERROR_TOPOLOGY_CHECK_FAILED,     ///< An exact topological identity failed on a validated mesh (a bug: please report the mesh).
  ERROR_WRONG_PARAMETER,           ///< A function received an argument outside its documented range.
  ERROR_ATLAS_FAILED,              ///< No conformal atlas for this form: a zero is not simple, or no handle separator was found.
  ERROR_FILE_NOT_FOUND,            ///< The file to read does not exist.
  ERROR_FILE_NOT_READABLE,         ///< The file exists but cannot be read (permissions, a directory, a read error).
  ERROR_UNKNOWN_FILE_FORMAT,       ///< The file's extension names no format that is read.
  ERROR_EMPTY_FILE,                ///< The file holds nothing but white space.
  ERROR_UNSUPPORTED_FILE_FEATURE,  ///< A valid file uses a feature of its format that is not read.
  ERROR_MALFORMED_FILE,            ///< A syntax error, a truncated file, or a header declaring more than the file holds.
  ERROR_MAP_NOT_BIJECTIVE,         ///< No one-to-one map was found: some face images would turn the wrong way (the map is still written, for inspection).
  ERROR_COORDINATE_OUT_OF_RANGE,   ///< The mesh is too small or too large for double precision (below 2^-200 across, or coordinates above 2^200).
  ERROR_FOLDED_MAP,                ///< The map of the form folds somewhere and no disk of faces around the fold could be mapped again without a fold.
  ERROR_WRONG_NUMBER_OF_COEFFICIENTS, ///< A form was given by a number of coefficients other than `Holomorphic_one_forms::number_of_forms()`.
  ERROR_INVALID_COEFFICIENTS       ///< The coefficients of a form are all zero, or one is NaN or infinite, or the form they give overflows.
};

/// \ingroup PkgGlobalConformalParameterizationEnums
/// \brief returns a short English description of an `Error_code`.
/// \param error_code a value of `Error_code`.
/// \return a static, null-terminated string ("Unknown error" for a value
///         that names no enumerator).
inline const char* get_error_message(Error_code error_code)
{
  switch(error_code)
  {
    case Error_code::OK: return "Success";
    case Error_code::ERROR_EMPTY_MESH: return "The input mesh is empty";
    case Error_code::ERROR_NON_TRIANGLE_FACE: return "The input has a face that is not a triangle";
    case Error_code::ERROR_INVALID_VERTEX_INDEX: return "A face refers to a vertex that does not exist";
    case Error_code::ERROR_NON_FINITE_COORDINATE: return "A vertex has a NaN or infinite coordinate";
    case Error_code::ERROR_DEGENERATE_FACE: return "A face is degenerate (collinear or repeated vertices)";
    case Error_code::ERROR_NON_MANIFOLD_EDGE: return "An edge is shared by more than two faces";
    case Error_code::ERROR_NON_MANIFOLD_VERTEX: return "A vertex is non-manifold (its faces form more than one fan)";
    case Error_code::ERROR_INCONSISTENT_ORIENTATION: return "The faces are not consistently oriented";
    case Error_code::ERROR_NON_ORIENTABLE: return "The surface is not orientable";
    case Error_code::ERROR_DISCONNECTED: return "The mesh has more than one connected component";
    case Error_code::ERROR_NO_HOLOMORPHIC_FORMS: return "A sphere or a disk has no holomorphic one-form";
    case Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM: return "The sparse linear solver failed";
    case Error_code::ERROR_TOPOLOGY_CHECK_FAILED: return "An exact topological check failed";
    case Error_code::ERROR_WRONG_PARAMETER: return "A parameter is out of range";
    case Error_code::ERROR_ATLAS_FAILED: return "No conformal atlas was found for this form";
    case Error_code::ERROR_FILE_NOT_FOUND: return "The file does not exist";
    case Error_code::ERROR_FILE_NOT_READABLE: return "The file cannot be read";
    case Error_code::ERROR_UNKNOWN_FILE_FORMAT: return "The file's format is not known";
    case Error_code::ERROR_EMPTY_FILE: return "The file is empty";
    case Error_code::ERROR_UNSUPPORTED_FILE_FEATURE: return "The file uses a feature that is not read";
    case Error_code::ERROR_MALFORMED_FILE: return "The file is malformed";
    case Error_code::ERROR_MAP_NOT_BIJECTIVE: return "No one-to-one map was found";
    case Error_code::ERROR_COORDINATE_OUT_OF_RANGE: return "The mesh's coordinates are out of range";
    case Error_code::ERROR_FOLDED_MAP: return "The map of the form folds and could not be mapped again without a fold";
    case Error_code::ERROR_WRONG_NUMBER_OF_COEFFICIENTS: return "The number of coefficients is not the number of basis forms";
    case Error_code::ERROR_INVALID_COEFFICIENTS: return "The coefficients are all zero, not finite, or give a form that overflows";
  }
  return "Unknown error";
}

/// \ingroup PkgGlobalConformalParameterizationEnums
/// \brief returns the description of an `Error_code` stored as an integer.
/// \param error_code any integer (one that names no enumerator gives "Unknown error").
/// \return a static, null-terminated string.
inline const char* get_error_message(int error_code)
{
  return get_error_message(static_cast<Error_code>(error_code));
}

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_ERROR_CODE_H
