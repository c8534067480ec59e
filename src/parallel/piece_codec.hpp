// A LocalPiece as one byte buffer and back, for scatter and migration messages.
//
// Layout (native byte order: every rank of a job runs on the same kind of machine): a magic
// number, the mesh's arrays (points, shapes or the single shape, offsets, connectivity),
// the fields (name, association, element type, components, tuples), then the ids and the
// interface bits. Arrays travel packed whatever their layout was (a view with a stride is
// packed on the way). Decoding checks every length against the buffer and throws
// strata::Error on a short or corrupt message.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "parallel/distribute.hpp"

namespace strata::parallel {

std::vector<std::byte> encode_piece(const LocalPiece& piece);
LocalPiece decode_piece(std::span<const std::byte> bytes);

}  // namespace strata::parallel
