// The per-frame cost model that chooses how a distributed frame is put together.
//
// A message of n bytes costs latency + n / bandwidth (the alpha-beta model); merging a pixel
// (depth test and copy) costs `merge_pixel_s`; a triangle sent to a band owner costs
// `triangle_bytes` on the wire and `triangle_setup_s` at the owner (unpacking and its second
// vertex pass). For P ranks, an image of N pixels of which a fraction `active` was drawn
// (run-length encoding sends only those), 8 bytes per pixel (RGBA8 + depth) and T triangles
// in all (T / P per rank), the critical path of each strategy is:
//
//   direct send  (P - 1) alpha + (P - 1)/P a N 8 beta + a N merge        (each owner receives
//                from every rank)  + gather
//   binary swap  ceil(log2 P) alpha + (1 - 1/P) a N 8 (beta + merge/8) + fold (P not a power
//                of two: one more message of a N 8 bytes) + gather
//   radix-k      rounds = ceil(log_k P), (k - 1) alpha per round + (1 - 1/P) a N 8 (beta + merge/8)
//                + gather
//   sort-middle  (P - 1) alpha + T/P (P - 1)/P triangle_bytes beta + T/P triangle_setup
//                + N 4 / P / deflate + (P - 1)/P N 4 / inflate + gather (no image exchange:
//                the owner's raster is the final image, compressed before it travels)
//   gather       (P - 1) alpha + (P - 1)/P N 4 beta   (colour to rank 0)
//
// Transparent layers add, sort-last, the fragment lists: (P - 1)/P F 12 beta + F / P fragment_s
// for F fragments, which sort-middle does not pay (every fragment of a pixel is made where it
// is resolved). The defaults are what bench/composite and bench/parallel measured on this
// machine's shared-memory MPI (docs/PERFORMANCE.md).
#pragma once

#include <cstdint>
#include <string>

#include "core/name_table.hpp"

#include "parallel/composite.hpp"

namespace strata::parallel {

struct NetworkModel {
  double latency_s = 20e-6;          ///< alpha
  double bytes_per_s = 2.0e9;        ///< 1 / beta
  double merge_pixel_s = 1.5e-9;     ///< depth-merge one pixel
  double triangle_bytes = 30;        ///< a triangle with its share of vertices on the wire
  double triangle_setup_s = 250e-9;  ///< packing, sending, unpacking and preparing a triangle
  double fragment_s = 30e-9;         ///< merging, sorting and blending one transparent fragment
  double deflate_bytes_per_s = 1e8;  ///< zlib level 1, compressing a sort-middle band
  double inflate_bytes_per_s = 3e8;  ///< and decompressing it on rank 0
};

/// What a frame holds, over all ranks.
struct FrameLoad {
  int ranks = 1;
  std::int64_t pixels = 0;      ///< raster pixels (with supersampling, 4 per image pixel)
  double active = 1;            ///< fraction of pixels drawn on a typical rank
  std::int64_t triangles = 0;   ///< over all ranks
  std::int64_t fragments = 0;   ///< transparent fragments over all ranks (0: opaque)
  bool texture_slices = false;  ///< cannot go sort-middle
};

struct Prediction {
  double direct_send = 0, binary_swap = 0, radix_k = 0, sort_middle = 0;  ///< seconds
};

Prediction predict(const FrameLoad& load, const NetworkModel& model = {}, int radix_k = 4);

enum class FrameMode { Auto, SortLast, SortMiddle };
inline constexpr NameTable<FrameMode, 3> kFrameModeNames{
    {{{FrameMode::Auto, "auto"}, {FrameMode::SortLast, "sort-last"}, {FrameMode::SortMiddle, "sort-middle"}}}};

struct FrameChoice {
  FrameMode mode = FrameMode::SortLast;
  CompositeStrategy strategy = CompositeStrategy::BinarySwap;
  Prediction predicted;
  std::string reason;  ///< one line for the log
};

/// The cheapest predicted way (sort-middle only where it can carry the scene), or the
/// forced mode with the cheapest compositing strategy for it.
FrameChoice choose_frame(const FrameLoad& load, FrameMode forced = FrameMode::Auto, const NetworkModel& model = {},
                         int radix_k = 4);

std::string_view mode_name(FrameMode mode);

}  // namespace strata::parallel
