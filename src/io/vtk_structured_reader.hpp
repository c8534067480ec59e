// Readers for VTK's XML structured datasets and their parallel forms:
//   .vti  ImageData        -> mesh::UniformGrid (implicit points and cells)
//   .vts  StructuredGrid   -> mesh::StructuredGrid (explicit points, implicit cells)
//   .vtr  RectilinearGrid  -> mesh::StructuredGrid (its axes expanded into points)
//   .pvti .pvts .pvtr      -> the pieces they name, placed by extent into one grid
// All the encodings read_vtu reads. An image that is flat on an axis (every 2D image), has
// a spacing that is not positive or a Direction that is not the identity becomes a
// StructuredGrid of its points. Extents that disagree with an array's size, pieces outside
// the whole extent or not covering it, and pieces whose arrays differ throw strata::Error
// naming the file, the piece and the array.
#pragma once

#include <memory>
#include <string>

#include "io/file_buffer.hpp"
#include "mesh/mesh.hpp"

namespace strata::io {

/// Which of the three datasets a file holds.
enum class StructuredKind { Image, Curvilinear, Rectilinear };

/// Reads a serial file (.vti, .vts, .vtr) of `kind`.
mesh::Mesh read_structured(const std::string& path, StructuredKind kind);
mesh::Mesh read_structured_buffer(std::shared_ptr<const FileBuffer> buffer, StructuredKind kind);

/// Reads a parallel index (.pvti, .pvts, .pvtr) of `kind` and the pieces it names (paths
/// relative to the index).
mesh::Mesh read_pstructured(const std::string& path, StructuredKind kind);

}  // namespace strata::io
