// `namo sim SCENE.json -o RUN_DIR [--seed N] [--no-noise] [--fault slip|occlude|swap]`:
// the whole NAMO run (perceive, plan, walk, grasp, manipulate, walk to the
// goal) through the firmware loop against a simulated world (firmware/
// sim_plant). RUN_DIR receives:
//   scene.json, run.txt   the scene and the run's seed / fault (for replay)
//   plan.json             the last NAMO plan the executive made
//   run.trc               what the simulated tracker saw (30 Hz, metres)
//   sensors.log           the robot sensors per tick (hex floats, for replay)
//   events.log, events.csv  every executive transition
//   trajectory.csv        the commands per 5 ms tick; truth.csv the true torso
//   scene.png             scene, plan and executed traces (paper Figure 4b)
//   plots.png             lateral ZMP / COM, balancer, arm angles (Figure 6)
//                         (no pictures in builds without cairo: it says so)
//   hash.txt, result.txt  the determinism hash and the result line
// Exit 0 when the goal was reached, 1 when the run stopped short, 2 bad input.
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
    std::string fault = "none";
    double maxTime = 900.0;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("sim", "simulate the whole NAMO run of a scene through the firmware loop");
  cmd->add_option("scene", args->scene, "scene file (*.scene.json)")->required();
  cmd->add_option("-o,--out", args->out, "run directory")->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed of drift, noise and marker templates")->capture_default_str();
  cmd->add_flag("--no-noise", args->noNoise, "perfect odometry and tracker");
  cmd->add_flag("--no-pictures", args->noPictures, "skip scene.png and plots.png");
  cmd->add_flag("-q,--quiet", args->quiet, "no progress line");
  cmd->add_option("--fault", args->fault, "inject a fault: none, slip, occlude, swap")
      ->check(CLI::IsMember({"none", "slip", "occlude", "swap"}))
      ->capture_default_str();
  cmd->add_option("--max-time", args->maxTime, "simulated seconds before giving up")->capture_default_str();
  cmd->callback([args] {
    SimOptions o;
    o.scenePath = args->scene;
    o.runDir = args->out;
    o.seed = args->seed;
    o.noise = !args->noNoise;
    o.fault = parseFaultName(args->fault);
    o.pictures = !args->noPictures;
    o.progress = !args->quiet;
    o.maxSimTime = args->maxTime;
    setExitCode(runSimulation(o, nullptr));
  });
}

}  // namespace namo::sim_host
