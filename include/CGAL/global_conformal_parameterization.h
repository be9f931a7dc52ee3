// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_H

/// \file global_conformal_parameterization.h
/// Umbrella header of the core: reading, validation, topology, one-forms,
/// maps, the atlas, genus-0 maps and topology modification. The parts few
/// programs use are left out, to be included where needed:
/// `geometry_image.h` (geometry images), `draw_parameterization.h` and
/// `IO/write_png.h` (pictures; the latter needs libpng) and `make_surfaces.h`
/// (surface generators). Compile costs: the manual's sections "Header-Only or
/// with the Compiled Core" and "Performance".

#include <CGAL/Global_conformal_parameterization/version.h>
#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/parameters.h>
#include <CGAL/Global_conformal_parameterization/validate.h>
#include <CGAL/Global_conformal_parameterization/IO/read_polygon_soup_file.h>
#include <CGAL/Global_conformal_parameterization/prepare_polygon_soup.h>
#include <CGAL/Global_conformal_parameterization/Surface_topology.h>
#include <CGAL/Global_conformal_parameterization/seam_mesh.h>
#include <CGAL/Global_conformal_parameterization/IO/write_textured_obj.h>
#include <CGAL/Global_conformal_parameterization/quality_measures.h>
#include <CGAL/Global_conformal_parameterization/sparse_solvers.h>
#include <CGAL/Global_conformal_parameterization/Sequential_scope.h>
#include <CGAL/Global_conformal_parameterization/Chart_domain.h>
#include <CGAL/Global_conformal_parameterization/Branched_map.h>
#include <CGAL/Global_conformal_parameterization/Conformal_atlas.h>
#include <CGAL/Global_conformal_parameterization/Holomorphic_one_forms.h>
#include <CGAL/Global_conformal_parameterization/global_conformal_map.h>
#include <CGAL/Global_conformal_parameterization/genus_zero_maps.h>
#include <CGAL/Global_conformal_parameterization/punch_holes.h>
#include <CGAL/Global_conformal_parameterization/modify_topology.h>

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_H
