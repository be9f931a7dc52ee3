// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The compiled core (internal/library_mode.h): the indexed mesh, the
// tree-cotree decomposition, the exact homology and the discrete exterior
// calculus.

#include <CGAL/Global_conformal_parameterization/internal/Indexed_mesh_impl.h>
#include <CGAL/Global_conformal_parameterization/internal/tree_cotree_impl.h>
#include <CGAL/Global_conformal_parameterization/internal/integer_topology_impl.h>
#include <CGAL/Global_conformal_parameterization/internal/Topology_data_impl.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus_impl.h>
