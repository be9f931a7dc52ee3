// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The compiled core (internal/library_mode.h): the maps of genus-0 surfaces
// to the sphere and the disk, and their injective optimization.

#include <CGAL/Global_conformal_parameterization/internal/genus_zero_impl.h>
#include <CGAL/Global_conformal_parameterization/internal/injective_conformal_optimization_impl.h>
#include <CGAL/Global_conformal_parameterization/internal/image_orientation_impl.h>
