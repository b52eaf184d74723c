// filmstrip.png: frames of a physics run at its key moments (start, each
// grasp, each release, goal; the paper's Figure 1 a-c), rendered with
// MuJoCo's renderer off screen (Mesa's OSMesa, no display) and laid out in
// rows with their captions (cairo). The run captures the simulation state
// at each moment; the frames are rendered once the run is over. Host only.
#pragma once

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace namo::sim_host::mujoco {

class Filmstrip {
 public:
  // Keeps the state of `d` (joint positions) with its caption.
  void capture(const mjModel* m, const mjData* d, const std::string& caption);
  [[nodiscard]] std::size_t frames() const { return m_frames.size(); }
  // Renders every frame (camera behind and above the robot's pelvis) and
  // writes the strip; false with *error (no OSMesa context, a write failure).
  [[nodiscard]] bool write(const mjModel* m, const std::string& path, std::string* error) const;

 private:
  struct Frame {
    std::vector<double> qpos;
    std::string caption;
  };
  std::vector<Frame> m_frames;
};

}  // namespace namo::sim_host::mujoco
