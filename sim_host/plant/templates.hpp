// Marker templates for a simulated run: five markers on top of every movable
// object (in its model frame: the world at the scene start) and five on the
// robot's upper torso, each template unlike the others so the labeller can
// tell them apart (core/perception/marker_labeler.hpp):
//   - no four markers of two templates congruent within 1.5 cm (the labeller
//     refuses three-marker matches on shared triangles already);
//   - no two triangles or distances of one template alike;
//   - the heading observable within the rigid fit's gate with all markers
//     and with any one hidden;
//   - on a small object, a marker frame at least 0.3 m wide (as tracker
//     rigid bodies are mounted).
// Deterministic for the seed; portable (no heap).
#pragma once

#include <cstdint>

#include "core/common/status.hpp"
#include "core/exec/world_estimate.hpp"
#include "core/planner/scene.hpp"

namespace namo::sim_host {

// kNotFound when no distinct template could be drawn; kCapacityExceeded
// beyond limits::kMaxObjects.
[[nodiscard]] common::Status generateTemplates(const planner::Scene& scene, std::uint64_t seed,
                                               exec::TrackingTemplates* templates);

}  // namespace namo::sim_host
