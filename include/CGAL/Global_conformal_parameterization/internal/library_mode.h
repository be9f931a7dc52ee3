// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_LIBRARY_MODE_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_LIBRARY_MODE_H

// The package builds in two ways, with the same sources.
// - Header-only (the default): the core's non-template functions are defined
//   in the headers, as inline functions; their definitions are in the
//   internal *_impl.h files, which the headers include.
// - With the compiled core, the library of the CMake target
//   Global_conformal_parameterization::Core, which defines
//   CGAL_GCP_COMPILED_LIBRARY for its users: those functions are compiled
//   once into the library (src/), and the headers only declare them. That
//   saves a program most of its compile time (benchmark/RESULTS.md, "Compile
//   cost"), since most of the pipeline works on the package's own indexed
//   mesh, not on the user's types.
// Either way a program gets the same code: the templates (on the user's mesh
// and on the solver) stay in the headers.
#if defined(CGAL_GCP_COMPILED_LIBRARY)
#define CGAL_GCP_INLINE_FUNCTION
#else
#define CGAL_GCP_INLINE_FUNCTION inline
#endif

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_LIBRARY_MODE_H
