// `namo sim SCENE.json -o RUN_DIR [--seed N] [--no-noise] [--fault NAME]`:
// the whole NAMO run (perceive, plan, walk, grasp, manipulate, walk to the
// goal) through the firmware loop against a simulated world (firmware/
// sim_plant). RUN_DIR is built in a temporary sibling and appears only when
// complete; an existing one is replaced only with --force (and only if it
// holds a run.txt). It receives:
//   scene.json, run.txt   the scene and the run's seed / fault (for replay)
//   plan.json             the last NAMO plan the executive made
//   run.trc               what the simulated tracker saw (30 Hz, metres)
//   sensors.log           the robot sensors per tick (hex floats, for replay)
//   events.log, events.csv  every executive transition
//   trajectory.csv        the commands per 5 ms tick; truth.csv the true torso
//   scene.png             scene, plan and executed traces (paper Figure 4b)
//   plots.png             ZMP (reference, measured, support polygon) and COM
//                         forward and lateral, torso tilt and balancer, hand
//                         forces, arm angles against time (Figure 6)
//                         (no pictures in builds without cairo: it says so)
//   hash.txt, result.txt  the determinism hash and the result lines (the
//                         outcome, the posture check, the speed, the ZMP
//                         margin and error, torso tilt, each moved object's
//                         final pose against the plan: README)
// Exit codes: sim_host/sim/run.hpp (0 goal reached without collision, 2 bad
// input, 3 no plan, 4 budget or --max-time, 5 execution failed).
#include <unistd.h>

#include <memory>
#include <string>

#include "sim_host/command.hpp"
#include "sim_host/sim/run.hpp"

namespace namo::sim_host {

void registerCommand_sim(CLI::App& app) {
  struct Args {
    std::string scene;
    std::string out = "run";
    std::uint64_t seed = 1;
    bool noNoise = false;
    bool noPictures = false;
    bool quiet = false;
    bool force = false;
    std::string fault = "none";
    double maxTime = 900.0;
    std::string plant = toString(kDefaultPlant);
    std::string mjcf;
    bool noBalancer = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("sim", "simulate the whole NAMO run of a scene through the firmware loop");
  cmd->add_option("scene", args->scene, "scene file (*.scene.json)")->required();
  cmd->add_option("-o,--output,--out", args->out, "run directory (created whole once the run is complete)");
  cmd->add_flag("--force", args->force, "replace an existing run directory");
  cmd->add_option("--seed", args->seed, "seed of drift, noise and marker templates");
  cmd->add_flag("--no-noise", args->noNoise, "perfect odometry and tracker");
  cmd->add_flag("--no-pictures", args->noPictures, "skip scene.png, plots.png (and filmstrip.png of --plant mujoco)");
  cmd->add_flag("-q,--quiet", args->quiet, "no progress line (it is shown only when stderr is a terminal)");
  cmd->add_option("--fault", args->fault,
                  "inject a fault: slip (the held object slips 10 cm), occlude (an object unseen 2 s), swap (two "
                  "bodies trade a marker), heavy (objects 50 % heavier), grip-slip (the grip gives way for good), regrip "
                  "(it gives way once), bump (an object pushed 20 cm at 10 s)")
      ->check(CLI::IsMember({"none", "slip", "occlude", "swap", "heavy", "grip-slip", "bump", "regrip"}));
  cmd->add_option("--plant", args->plant,
                  std::string("the simulated world: mujoco (physics) or kinematic (joints followed exactly); default ") +
                      toString(kDefaultPlant))
      ->check(CLI::IsMember({"mujoco", "kinematic"}));
  cmd->add_option("--mjcf", args->mjcf, "the JVRC-1 MJCF folder for --plant mujoco (default: data/robots/jvrc1_mj)");
  cmd->add_flag("--no-balancer", args->noBalancer, "turn the executive's ZMP balancer off");
  cmd->add_option("--max-time", args->maxTime, "simulated seconds before giving up (exit 4)")
      ->check(finiteIn(1.0, kMaxSimTime));
  describeExitCodes(cmd);
  cmd->callback([args] {
    SimOptions o;
    o.scenePath = args->scene;
    o.runDir = args->out;
    o.seed = args->seed;
    o.noise = !args->noNoise;
    o.fault = parseFaultName(args->fault);
    o.pictures = !args->noPictures;
    o.progress = !args->quiet && ::isatty(STDERR_FILENO) == 1;
    o.force = args->force;
    o.maxSimTime = args->maxTime;
    o.plant = args->plant == "kinematic" ? PlantKind::kKinematic : PlantKind::kMujoco;
    if (o.plant == PlantKind::kMujoco && !NAMO_HAVE_MUJOCO) {
      fail("sim", kExitBadInput, "--plant mujoco: this build has no MuJoCo (use --plant kinematic)");
      return;
    }
    o.mjcfDir = args->mjcf;
    o.balancer = !args->noBalancer;
    setExitCode(runSimulation(o, nullptr));
  });
}

}  // namespace namo::sim_host
