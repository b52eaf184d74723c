// Host-side URDF reading (tinyxml2) and chain extraction between two links.
// One implementation shared by tools/urdf_chain_gen (which writes the
// constexpr chains of core/control/generated/) and the `namo fk` / `namo ik`
// commands, which read a URDF at run time. Throws std::runtime_error with a
// message naming the file and element on malformed input.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/control/chain_spec.hpp"
#include "core/control/kinematics.hpp"

namespace namo::port::host {

// One URDF <joint>, numbers exactly as written (parsed with from_chars).
struct UrdfJoint {
  std::string name;
  std::string type;    // revolute | continuous | prismatic | fixed (others rejected on chains)
  std::string parent;  // parent link
  std::string child;   // child link
  double xyz_m[3] = {0.0, 0.0, 0.0};
  double rpy_rad[3] = {0.0, 0.0, 0.0};
  double axis[3] = {1.0, 0.0, 0.0};
  double lower = 0.0;
  double upper = 0.0;
  double velocity = 0.0;
};

struct UrdfModel {
  std::string robotName;
  std::vector<std::string> links;
  std::vector<UrdfJoint> joints;
};

[[nodiscard]] UrdfModel parseUrdfText(const std::string& xml, const std::string& sourceName);
[[nodiscard]] UrdfModel loadUrdfFile(const std::string& path);

// The joints from base to tip: up the tree from base to the common ancestor
// (those segments reversed), then down to tip.
struct UrdfChainSegment {
  UrdfJoint joint;
  bool reversed = false;
};
struct UrdfChain {
  std::string name;
  std::string baseLink;
  std::string tipLink;
  std::vector<UrdfChainSegment> segments;
};

[[nodiscard]] UrdfChain extractChain(const UrdfModel& model, const std::string& baseLink,
                                     const std::string& tipLink, const std::string& name);

// A ChainSpec whose name pointers refer to `chain`'s strings (keep `chain`
// alive and unchanged while the spec or a Chain built from it is used).
// Throws when the chain exceeds limits::kMaxChainSegments.
[[nodiscard]] control::ChainSpec toChainSpec(const UrdfChain& chain);

// A URDF chain read at run time, with its spec and the built control::Chain
// (which point into `urdf`; hence not copyable or movable).
struct LoadedChain {
  UrdfChain urdf;
  control::ChainSpec spec;
  control::Chain chain;
  LoadedChain() = default;
  LoadedChain(const LoadedChain&) = delete;
  LoadedChain& operator=(const LoadedChain&) = delete;
};

// Reads the URDF, extracts base -> tip and builds the Chain; throws on any
// failure (including a Chain::build status).
[[nodiscard]] std::unique_ptr<LoadedChain> loadChain(const std::string& urdfPath, const std::string& baseLink,
                                                     const std::string& tipLink);

// C++ source of the generated header for the given chains (deterministic:
// numbers printed with 17 significant digits, which round-trip exactly).
// `urdfPath` and `chainListPath` are written into the header's comment as given.
[[nodiscard]] std::string generateChainHeader(const std::vector<UrdfChain>& chains,
                                              const std::string& urdfPath,
                                              const std::string& chainListPath);

}  // namespace namo::port::host
