// Host-side URDF reading (tinyxml2) and chain extraction between two links.
// One implementation shared by tools/urdf_chain_gen (which writes the
// constexpr chains and the whole-robot model of core/control/generated/) and
// the `namo fk` / `namo ik` commands, which read a URDF at run time. Throws std::runtime_error with a
// message naming the file and element on malformed input.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/control/chain_spec.hpp"
#include "core/control/kinematics.hpp"

namespace namo::port::host {

// Lengths, angles, limits, masses and inertias of a robot beyond this are
// mistakes, and composing them over a chain would overflow to infinity: the
// reader refuses them, naming the element.
inline constexpr double kMaxUrdfValue = 1.0e6;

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
  double effort = 0.0;          // <limit effort>; 0 when not given
  std::string mimicJoint;       // <mimic joint>; empty when none
  double mimicMultiplier = 1.0;
  double mimicOffset = 0.0;
};

// <inertial>: mass, and the inertia tensor about the COM in the frame
// given by the origin (xyz = COM in the link frame).
struct UrdfInertial {
  double mass_kg = 0.0;
  double xyz_m[3] = {0.0, 0.0, 0.0};
  double rpy_rad[3] = {0.0, 0.0, 0.0};
  double inertia_kg_m2[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};  // ixx ixy ixz iyy iyz izz
};

// A <visual> or <collision> element: its origin in the link frame and, for
// mesh geometry, the file name as written (other shapes: empty).
struct UrdfGeometry {
  double xyz_m[3] = {0.0, 0.0, 0.0};
  double rpy_rad[3] = {0.0, 0.0, 0.0};
  std::string mesh;
};

struct UrdfLink {
  std::string name;
  UrdfInertial inertial;  // zero mass when the link has no <inertial>
  std::vector<UrdfGeometry> visuals;
  std::vector<UrdfGeometry> collisions;
};

struct UrdfModel {
  std::string robotName;
  std::vector<UrdfLink> links;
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

// A foot's sole, measured from the mesh of its ankle link: the OBJ's
// vertices are put in the link frame with the origin of the link's <visual>
// or <collision> whose mesh file has the same stem (e.g. R_ANKLE_P_S.dae in
// the URDF for R_ANKLE_P_S.obj); the vertices within 1e-6 m of the lowest z
// form the contact face. The sole origin is on that plane under the ankle
// link origin, (0, 0, z_min); the face's bounding rectangle is given in the
// sole frame. Throws when the link, a matching mesh or the file is missing.
struct UrdfSole {
  std::string ankleLink;
  std::string meshPath;  // as given (written into the header comment)
  double xyz_m[3] = {0.0, 0.0, 0.0};
  double xMin_m = 0.0;
  double xMax_m = 0.0;
  double yMin_m = 0.0;
  double yMax_m = 0.0;
  std::size_t faceVertices = 0;
};
[[nodiscard]] UrdfSole measureSole(const UrdfModel& model, const std::string& ankleLink,
                                   const std::string& objPath);

// C++ source of the generated whole-robot header (core/control/
// robot_model_spec.hpp types): every link and joint in URDF order and the
// two soles, as constexpr <cppName>Links, <cppName>Joints and
// <cppName>Model. Inertias given in a rotated <inertial> frame are rotated
// into the link frame. Numbers as in generateChainHeader.
[[nodiscard]] std::string generateModelHeader(const UrdfModel& model, const std::string& cppName,
                                              const UrdfSole& left, const UrdfSole& right,
                                              const std::string& urdfPath);

}  // namespace namo::port::host
