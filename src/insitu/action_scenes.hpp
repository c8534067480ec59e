// Action scenes: Ascent's scenes, pipelines and extracts (actions.hpp) as the SceneSpecs and
// filter chains that the one pipeline runs (scene_builder.hpp), so that a Session draws
// with exactly the code the CLI and scene files draw with.
//
//   pseudocolor plot   an object coloured by `field` through the color table (its range:
//                      the plot's min/max, else the field's over every rank)
//   mesh plot          the cell edges of the result, as wireframe
//   strata_scene plot  the objects of a strata scene (docs/scene.md) whose inputs name
//                      sources (a published topology) or files
//   a plot's pipeline  the chain of filters (and the chains it starts from) before drawing
//   each render        one SceneSpec: its size, camera, background and annotations
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "insitu/actions.hpp"
#include "insitu/scene_spec.hpp"

namespace strata::insitu {

/// One image to make: the scene to build and where rank 0 writes it.
struct PlannedRender {
  std::string name;  ///< "actions[1]/scenes/s1/renders/r1", for messages
  std::string key;   ///< "s1/r1": the scene's and the render's names (Session::redraw)
  std::string file;  ///< the PNG path (default_dir joined with the render's image name)
  SceneSpec spec;
};

/// One of Ascent's filters as a step of an object's pipeline (`pipeline` names it in messages).
PipelineStep pipeline_step(const FilterStep& filter, const std::string& pipeline);

/// The filter chain of pipeline `name` (with the pipelines it starts from, first), as
/// PipelineSteps; "" is the empty chain. A cycle of pipelines is a strata::Error.
std::vector<PipelineStep> pipeline_steps(const Actions& actions, const std::string& name);

/// Every render of every scene at `cycle`. `source` names the published mesh plots draw by
/// default (a plot's topology, when given, names another); relative image names are taken
/// from `default_dir`.
std::vector<PlannedRender> plan_renders(const Actions& actions, const std::string& source, std::int64_t cycle,
                                        const std::string& default_dir);

/// strata's name for an Ascent color table name ("cool to warm" -> "cool-warm"); a name
/// strata does not have is a strata::Error listing those it has.
std::string colormap_for_table(const std::string& table, const std::string& path);

}  // namespace strata::insitu
