// `namo limits [--files]`: every capacity and range a user can run into,
// with what happens beyond it, as a Markdown table built from the constants
// themselves (core/common/limits.hpp, the scene checker's settings and the
// program's flag ranges in sim_host/command.hpp). README.md ("Limits") and
// spec/scene-plan.md (--files: the scene, plan and TRC file limits) carry
// this table between "<!-- namo limits -->" markers; tests/cli/limits_doc.sh
// fails when they differ, tools/update_limits_doc.sh rewrites them.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/common/limits.hpp"
#include "core/exec/executive.hpp"
#include "core/planner/namo_settings.hpp"
#include "core/planner/scene_check.hpp"
#include "port/host/render.hpp"
#include "port/host/urdf_chain.hpp"
#include "sim_host/command.hpp"
#include "sim_host/sim/run.hpp"

namespace namo::sim_host {

namespace {

struct LimitRow {
  bool file;  // a limit of the file formats (also in the spec)
  std::string what;
  std::string limit;
  std::string beyond;
};

std::string n(std::size_t v) {
  std::string s = std::to_string(v);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<std::size_t>(i), ",");
  return s;
}

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::vector<LimitRow> limitRows() {
  using namespace limits;
  const planner::SceneCheckSettings sc;
  const planner::NamoSettings ns;
  const std::string refused = "the file is refused when read (exit 2, naming the field and the limit)";
  const std::string grid = std::to_string(static_cast<int>(ns.resolution * 100)) + " cm";
  return {
      {true, "Objects in a scene (walls included)", n(kMaxObjects), refused},
      {true, "Object id, scene name", n(kMaxIdLength - 1) + " bytes", refused},
      {true, "Footprint points of one object", n(kMaxFootprintVertices), refused},
      {true, "Vertices of an object's OBJ mesh", n(kMaxMeshVertices), refused},
      {true, "Vertices of the footprint taken from a mesh (its hull)", n(kMaxFootprintVertices), refused},
      {true, "Any length or coordinate (scene: bounds, poses, footprints, heights, radius, reach, tolerance; plan: "
             "poses, contacts)",
       "\\|value\\| <= " + g(sc.maxCoordinate) + " m", refused},
      {true, "Object mass", n(static_cast<std::size_t>(sc.maxMass)) + " kg", refused},
      {true, "Steps of a plan", n(kMaxPlanSteps),
       refused + "; `plan` answers status error, capacity_exceeded (exit 4)"},
      {true, "Poses of a plan (all steps)", n(kMaxPlanPoses),
       refused + "; `plan` answers status error, capacity_exceeded (exit 4)"},
      {true, "Markers in one TRC frame", n(kMaxMarkersPerFrame), refused},
      {false, "Manipulations in a plan", n(kMaxPlanDepth) + " (`plan --max-depth`, default " +
                                               std::to_string(ns.maxDepth) + ")",
       "a plan needing more is not searched: no_plan (exit 3)"},
      {false, "Planning grid cells", n(kGridCells100) + " (100 m^2 at " + grid + ")",
       "without `--resolution`, the scene is planned on the finest coarser grid (5 mm steps) that fits, said on "
       "stderr; with it, status error, capacity_exceeded (exit 4)"},
      {false, "Planner work budget", n(static_cast<std::size_t>(ns.maxExpansions)) +
                                         " expansions (`plan --budget`, at most " +
                                         n(static_cast<std::size_t>(kMaxPlanBudget)) + ")",
       "status error, budget_exhausted (exit 4)"},
      {false, "Grasps of one object", n(kMaxGrasps), "status error, capacity_exceeded (exit 4)"},
      {false, "Objects avoided at one level of the search", n(kMaxAvoidEntries),
       "status error, capacity_exceeded (exit 4)"},
      {false, "Free-space components of one grid", n(kMaxComponents), "status error, capacity_exceeded (exit 4)"},
      {false, "Lattice search nodes of one walk", n(kMaxNavNodes),
       "`walk`: capacity_exceeded (exit 4); `sim`: the run fails (exit 5)"},
      {false, "Lattice work budget of one walk",
       "`walk --budget` (default " + n(static_cast<std::size_t>(kDefaultWalkBudget)) + ", at most " + n(static_cast<std::size_t>(kMaxWalkBudget)) + "); `sim` " +
           n(exec::ExecSettings::navDefaults().expansionBudget),
       "`walk`: budget_exhausted (exit 4); `sim`: the run fails (exit 5)"},
      {false, "Poses of one lattice path", n(kMaxNavPathPoses), "`walk`: exit 4; `sim`: the run fails (exit 5)"},
      {false, "Lattice heuristic grid cells", n(kNavHeuristicCells),
       "larger bounds get coarser heuristic cells, never a refusal"},
      {false, "Hand trajectory knots of one carry (one per 0.1 s)", n(kMaxHandKnots), "`walk`: exit 4"},
      {false, "Preview-control samples (horizon / dt)", n(kMaxPreviewSamples), "`gains`: exit 4"},
      {false, "Numbers in a URDF (origins, axes, limits, masses, inertias)",
       "\\|value\\| <= " + n(static_cast<std::size_t>(port::host::kMaxUrdfValue)), "`fk`, `ik`: exit 2, naming the element"},
      {false, "Segments of a kinematic chain (fixed joints included)", n(kMaxChainSegments), "`fk`, `ik`: exit 2"},
      {false, "Moving joints of a kinematic chain", n(kMaxChainDof), "`fk`, `ik`: exit 2"},
      {false, "`fk`, `ik` joint values and targets", "\\|value\\| <= " + g(kMaxJointValue) + " rad or m",
       "exit 2, naming the value"},
      {false, "`ik --max-iterations`", "1 to " + n(static_cast<std::size_t>(kMaxIkIterations)),
       "exit 2; reaching the cap without converging: exit 4"},
      {false, "Markers of one tracked body (`track --body`)",
       n(kMinMarkersPerObject) + " to " + n(kMaxMarkersPerObject), "exit 2"},
      {false, "Tracked bodies", n(kMaxTrackedObjects), "`track`: exit 2"},
      {false, "Simulated time (`sim --max-time`)", "at most " + g(kMaxSimTime) + " s (default " + g(SimOptions{}.maxSimTime) + ")",
       "exit 2; reaching it before the goal: exit 4"},
      {false, "PNG side (`render`)", n(static_cast<std::size_t>(port::host::kMaxPngSide)) + " px",
       "exit 2 (lower `--scale`, or write SVG)"},
  };
}

void printLimits(bool filesOnly) {
  std::printf("| what | limit | beyond it |\n|---|---|---|\n");
  for (const LimitRow& r : limitRows()) {
    if (filesOnly && !r.file) continue;
    std::printf("| %s | %s | %s |\n", r.what.c_str(), r.limit.c_str(), r.beyond.c_str());
  }
}

}  // namespace

void registerCommand_limits(CLI::App& app) {
  auto filesOnly = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("limits", "print every capacity and range, with what happens beyond it");
  cmd->add_flag("--files", *filesOnly, "only the limits of scene, plan and TRC files");
  describeExitCodes(cmd);
  cmd->callback([filesOnly] {
    printLimits(*filesOnly);
    setExitCode(kExitOk);
  });
}

}  // namespace namo::sim_host
