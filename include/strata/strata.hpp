// strata.hpp — strata's public C++ API: the in-situ Session a solver links, and the Node
// tree it describes its mesh and actions with (Conduit's Mesh Blueprint and Ascent's
// actions). docs/insitu.md walks through instrumenting a code; the C API is strata.h.
//
//   #include <strata/strata.hpp>
//
//   strata::SessionOptions options;
//   options.comm = solver_comm;                 // duplicated; none: serial
//   strata::Session session(options);
//   strata::Node mesh;                          // this rank's part, arrays by reference
//   mesh["coordsets/coords/type"].set("explicit");
//   mesh["coordsets/coords/values/x"].set_external(x.data(), x.size());
//   ...
//   for (...) { step(); session.publish(mesh); session.execute(actions); }
//   session.close();
#pragma once

#include "insitu/blueprint.hpp"
#include "insitu/node.hpp"
#include "insitu/session.hpp"
#include "strata/strata.h"

namespace strata {

using insitu::Node;
using insitu::RunState;
using insitu::Session;
using insitu::SessionOptions;
using insitu::Status;
using insitu::SteeringCommand;
using insitu::StepReport;

}  // namespace strata
