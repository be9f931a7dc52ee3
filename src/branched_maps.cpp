// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The compiled core (internal/library_mode.h): the zeros of a form as branch
// points of its map, and the conformal atlas.

#include <CGAL/Global_conformal_parameterization/internal/branch_points_impl.h>
#include <CGAL/Global_conformal_parameterization/internal/conformal_atlas_impl.h>
