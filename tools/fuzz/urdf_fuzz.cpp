// libFuzzer target for the URDF reader (port/host/urdf_chain): any bytes
// must give a model (joints, links with inertials, visuals and collisions)
// or a std::runtime_error naming the problem, never a crash, a hang or
// another exception. On a model, the chain between the
// first and the last link is extracted, built and evaluated at zero: a
// built chain must give a finite pose.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/control/kinematics.hpp"
#include "port/host/urdf_chain.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace namo;
  const std::string xml(reinterpret_cast<const char*>(data), size);
  port::host::UrdfModel model;
  try {
    model = port::host::parseUrdfText(xml, "fuzz.urdf");
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).empty()) __builtin_trap();
    return 0;
  }
  if (model.links.size() < 2) return 0;
  try {
    const port::host::UrdfChain chain =
        port::host::extractChain(model, model.links.front().name, model.links.back().name, "fuzz");
    const control::ChainSpec spec = port::host::toChainSpec(chain);
    control::Chain built;
    if (control::Chain::build(spec, built) != common::Status::kOk) return 0;
    control::Pose3 T;
    if (built.forward(control::JointVector::Zero(), T) != common::Status::kOk) return 0;
    if (!T.p.allFinite() || !T.R.allFinite()) __builtin_trap();
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).empty()) __builtin_trap();
  }
  return 0;
}
