// ReadOptions: what io::read_mesh reads of a file that holds more than one mesh state (time
// steps), and where the reader's warnings go.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace strata::io {

struct ReadOptions {
  /// The time step to read, 0-based (ParaView's time index). Unset: the first step, as
  /// ParaView opens a file. A file without time steps has only step 0.
  std::optional<std::size_t> step;
  /// Read the step whose time is nearest this value (ties: the earlier step). Exclusive
  /// with `step`.
  std::optional<double> time;
  /// ParaView's nonlinear subdivision level: how finely cells that strata cannot hold as they
  /// are (quadratic and Lagrange cells, 5- and 6-sided prisms, polyhedra) are tessellated
  /// into linear ones. 0: a quadratic cell becomes its corner cell; 1 (the default, as
  /// ParaView's): the linear cells between its nodes; each level above halves those again,
  /// up to 4, ParaView's highest (mesh/nonlinear_cells.hpp; higher levels read as 4).
  /// Prisms and polyhedra are split exactly at every level.
  int subdivision = 1;
  /// Exodus node sets and side sets read as cells of their own beside the element blocks, as
  /// ParaView's Exodus reader shows them (io/exodus_sets.hpp). Unset: none (ParaView's
  /// default); an empty list: every set; else the sets with these ids or names.
  std::optional<std::vector<std::string>> node_sets;
  std::optional<std::vector<std::string>> side_sets;
  /// Receives each warning (e.g. "curved edges drawn straight"), without a prefix. Unset:
  /// warnings are printed on stderr as "strata: warning: ...".
  std::function<void(const std::string&)> warn;
};

/// Sends `message` to options.warn, or prints it on stderr when that is unset.
void report_warning(const ReadOptions& options, const std::string& message);

/// The 0-based step of `times` (a file's steps in order) that `options` asks for: the
/// given step, the step nearest the given time (ties: the earlier), or the first. A file
/// without steps (`times` empty) has only step 0. Throws strata::Error naming `path` for a
/// step out of range, or both a step and a time.
std::size_t select_time_step(const std::string& path, const std::vector<double>& times, const ReadOptions& options);

}  // namespace strata::io
