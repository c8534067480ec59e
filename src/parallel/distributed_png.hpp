// A frame's PNG encoded by every rank: the root's image is cut into bands of rows
// (io::kPngBandRows), each rank filters and deflates its share of the bands (TERRA's way:
// "each processor compresses its band of the image"), and the root joins the bands.
// On P ranks of one thread each, the root's encoding time falls to about 1/P, for two
// messages of the image's size over all ranks; the bytes are those io::encode_png makes.
#pragma once

#include <cstdint>
#include <vector>

#include "io/png_writer.hpp"
#include "parallel/communicator.hpp"

namespace strata::parallel {

/// The PNG file of the root's width x height RGBA8 image (`rgba`, read on the root only),
/// on the root; empty elsewhere. width and height must be the same on every rank.
/// Collective; an error on any rank (out of memory, say) is thrown on every rank.
std::vector<std::uint8_t> encode_png_distributed(const Communicator& comm, const std::uint8_t* rgba, int width,
                                                 int height, const io::PngOptions& options = {});

}  // namespace strata::parallel
