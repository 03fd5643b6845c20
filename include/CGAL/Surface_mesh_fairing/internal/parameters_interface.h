// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The list of the package's own named parameters, in the manner of CGAL's
// STL_Extension/internal/parameters_interface.h: each entry is expanded into
// a tag, a member of every Fairing_parameters pack and a free function.
// CGAL_SMF_add_named_parameter(tag type, tag value, function name)

CGAL_SMF_add_named_parameter(curvature_diffusion_rate_t, curvature_diffusion_rate, curvature_diffusion_rate)
CGAL_SMF_add_named_parameter(irregularity_diffusion_rate_t, irregularity_diffusion_rate, irregularity_diffusion_rate)
CGAL_SMF_add_named_parameter(minimal_average_move_t, minimal_average_move, minimal_average_move)
CGAL_SMF_add_named_parameter(relative_minimal_average_move_t, relative_minimal_average_move, relative_minimal_average_move)
CGAL_SMF_add_named_parameter(fairing_schedule_t, fairing_schedule, fairing_schedule)
CGAL_SMF_add_named_parameter(curvature_traits_t, curvature_traits, curvature_traits)
CGAL_SMF_add_named_parameter(irregularity_traits_t, irregularity_traits, irregularity_traits)
CGAL_SMF_add_named_parameter(fair_region_border_t, fair_region_border, fair_region_border)
CGAL_SMF_add_named_parameter(preserve_curve_area_t, preserve_curve_area, preserve_curve_area)
CGAL_SMF_add_named_parameter(minimal_move_decrease_t, minimal_move_decrease, minimal_move_decrease)
CGAL_SMF_add_named_parameter(move_filter_t, move_filter, move_filter)
CGAL_SMF_add_named_parameter(vertex_rigidity_map_t, vertex_rigidity_map, vertex_rigidity_map)
CGAL_SMF_add_named_parameter(measure_fairing_criteria_t, measure_fairing_criteria, measure_fairing_criteria)
