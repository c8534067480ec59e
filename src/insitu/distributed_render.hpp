// render_distributed: one scene rendered by every rank of the job into one image — the
// parallel pipeline of `mpiexec -n P strata render`.
//
//   sources distributed (sources.hpp) -> build_scene on this rank's cells, with
//   ranges, bounds and seam normals agreed over the ranks -> per frame: the cost model picks
//   sort-last (render locally, composite.hpp) or sort-middle (sort_middle.hpp) -> rank 0
//   resolves supersampling and draws the annotations.
//
// Every stage that can fail on one rank only runs inside `collectively`, so an error anywhere
// ends the run on every rank with that error (RemoteError), never a hang. With one rank this
// is exactly build_scene + Renderer::render.
#pragma once
#include <string>
#include <vector>

#include "insitu/scene_builder.hpp"
#include "insitu/sources.hpp"
#include "parallel/communicator.hpp"
#include "parallel/composite.hpp"
#include "parallel/cost_model.hpp"

namespace strata::insitu {

struct ParallelRenderOptions {
  parallel::FrameMode mode = parallel::FrameMode::Auto;  ///< sort-last, sort-middle, or the cost model's choice
  /// Forces a sort-last strategy; unset: the cost model's cheapest.
  std::optional<parallel::CompositeStrategy> strategy{};
  int radix_k = 4;
  bool rle = true;
  DistributeOptions distribute{};
  int frames = 1;      ///< render this many frames (timing: the median after the first)
  bool depth = false;  ///< rank 0 needs the depth buffer too (--depth)
  /// A renderer the caller keeps across frames (a Session keeps one per render), so that its
  /// framebuffers and bins are reused; none: one for this call.
  render::Renderer* renderer = nullptr;
};

/// Seconds of one frame on this rank (the command reports rank 0's, and the maxima).
struct FrameTimes {
  double render_s = 0;     ///< local rasterization (sort-last) or the band's (sort-middle)
  double composite_s = 0;  ///< compositing (sort-last) or geometry exchange (sort-middle)
  double gather_s = 0;     ///< final image to rank 0
  double resolve_s = 0;    ///< supersampling resolve and annotations, rank 0
  double seconds = 0;      ///< the whole frame
};

struct ParallelFrame {
  render::Framebuffer image;     ///< rank 0: the finished image
  BuiltScene built;              ///< this rank's scene
  parallel::FrameChoice choice;  ///< how the frames were put together, and why
  FrameTimes last, median;       ///< the last frame's stages; the median frame (after the first)
  DistributeTimes inputs;        ///< reading and distributing the inputs, this rank
  std::size_t triangles = 0;     ///< over all ranks
  double filter_s = 0;           ///< the slowest rank's time in the filters
  std::size_t transparent_fragments = 0;
  render::RenderStats stats;           ///< this rank's last local render
  parallel::CompositeStats composite;  ///< this rank's last composite
  parallel::Partition partition;       ///< the partition computed (root), if any
};

/// The options a scene's "parallel" settings ask for (frames: 1).
ParallelRenderOptions parallel_render_options(const ParallelSpec& spec);

/// Renders `spec` on every rank of `sources`' communicator (collective) from those sources;
/// rank 0's image is the frame.
ParallelFrame render_distributed(Sources& sources, const SceneSpec& spec, const ParallelRenderOptions& options = {});

/// The two halves of render_distributed, for a caller that draws a built scene again (at
/// another camera, say) without running the filters again: build_distributed fills
/// `frame`'s scene (and its filter and input figures), render_built_frames its image.
/// Both collective.
void build_distributed(Sources& sources, const SceneSpec& spec, ParallelFrame& frame);
void render_built_frames(const parallel::Communicator& comm, ParallelFrame& frame,
                         const ParallelRenderOptions& options = {});

/// As above, with sources made for this frame from `comm` and options.distribute (the CLI:
/// every source is a file).
ParallelFrame render_distributed(const parallel::Communicator& comm, const SceneSpec& spec,
                                 const ParallelRenderOptions& options = {});

}  // namespace strata::insitu
