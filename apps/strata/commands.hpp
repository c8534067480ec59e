// Subcommands of the strata program. Each registers itself on the CLI11 app; its callback
// does the work and throws strata::Error on bad input (main turns that into exit code 2).
#pragma once

#include <CLI/CLI.hpp>

#include "filters/plane.hpp"

namespace strata::cli {

void add_info_command(CLI::App& app);
void add_generate_command(CLI::App& app);
void add_convert_command(CLI::App& app);
void add_contour_command(CLI::App& app);
void add_slice_command(CLI::App& app);
void add_boundary_command(CLI::App& app);
void add_clip_command(CLI::App& app);
void add_threshold_command(CLI::App& app);
void add_shrink_command(CLI::App& app);
void add_edges_command(CLI::App& app);
void add_quality_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_partition_command(CLI::App& app);
/// cell-to-point, point-to-cell, warp, calculator and glyph.
void add_derive_commands(CLI::App& app);

/// Parses "ox,oy,oz,nx,ny,nz" into a plane with a unit normal.
filters::Plane parse_plane(const std::string& text);

}  // namespace strata::cli
