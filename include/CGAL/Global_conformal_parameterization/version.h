// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_VERSION_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_VERSION_H

/// \file version.h
/// The version of the package. The CMake package reads it from here, so
/// `find_package(Global_conformal_parameterization 0.14)` and these macros
/// always agree; the manual's history names the same numbers.

/// \ingroup PkgGlobalConformalParameterizationRef
/// Major version number.
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_VERSION_MAJOR 0
/// \ingroup PkgGlobalConformalParameterizationRef
/// Minor version number.
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_VERSION_MINOR 14
/// \ingroup PkgGlobalConformalParameterizationRef
/// Patch version number.
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_VERSION_PATCH 0
/// \ingroup PkgGlobalConformalParameterizationRef
/// The version as one number, 10000 major + 100 minor + patch, for `#if`.
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_VERSION_NR                                                            \
  (10000 * CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_VERSION_MAJOR + 100 * CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_VERSION_MINOR + \
   CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_VERSION_PATCH)
/// \ingroup PkgGlobalConformalParameterizationRef
/// The version as a string, "major.minor.patch".
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_VERSION_STR "0.14.0"

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_VERSION_H
