// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The compiled core (internal/library_mode.h): the holomorphic basis and what
// works on its forms (the double cover of bordered meshes, the intrinsic
// Delaunay triangulation, the midpoint refinement, the lattice reduction, the
// most uniform form, the integration and the zeros).

#include <CGAL/Global_conformal_parameterization/internal/holomorphic_basis_impl.h>
#include <CGAL/Global_conformal_parameterization/internal/double_cover_impl.h>
#include <CGAL/Global_conformal_parameterization/internal/intrinsic_delaunay_impl.h>
#include <CGAL/Global_conformal_parameterization/internal/midpoint_refinement_impl.h>
#include <CGAL/Global_conformal_parameterization/internal/lattice_impl.h>
#include <CGAL/Global_conformal_parameterization/internal/uniformity_impl.h>
#include <CGAL/Global_conformal_parameterization/internal/uv_map_impl.h>
#include <CGAL/Global_conformal_parameterization/internal/zeros_impl.h>
