// What the filter commands share: an input mesh, an output file, and a report printed as
// text or as one JSON object: "cells" and "points" of the output, with "triangles" and "area"
// for surfaces or "lines" and "length" for lines, "cells_visited", and the times "filter_s",
// "write_s" and "total_s" (docs/cli.md: every count is a plural noun, every time ends in _s).
// Warnings go to stderr.
#pragma once

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "apps/strata/read_options.hpp"
#include "apps/strata/write_options.hpp"
#include "core/timer.hpp"
#include "filters/filter_report.hpp"
#include "mesh/mesh.hpp"

namespace strata::cli {

struct FilterIo {
  std::string input, output;
  bool json = false;
  WriteOptions write;
  io::ReadOptions read;
  Stopwatch clock;  ///< from the start: total_s
};

/// Adds IN, -o OUT, --json and the read and write options to `cmd`.
void add_filter_io(CLI::App* cmd, FilterIo& io);

/// Adds --carry NAMES to a surface filter: the fields the output carries ('*', the default
/// as in ParaView: every point and cell field; 'none': only what the filter itself needs).
void add_carry_option(CLI::App* cmd, std::vector<std::string>& carry);

/// The names given to --carry as the filters take them ('none' is no name).
std::vector<std::string> carry_names(const std::vector<std::string>& given);

/// Parses "a,b,c" into numbers; `what` names the option in the error.
std::vector<double> parse_numbers(const std::string& text, const std::string& what);

/// Writes the output (if -o was given), prints warnings and the report.
void finish_filter(const FilterIo& io, const mesh::Mesh& output, const filters::FilterReport& report);

}  // namespace strata::cli
