// The torso's clearance rule of spec/scene-plan.md (rule 2), shared by
// every planner, the executive's walks and the plan checker: the torso
// centre keeps at least radius - kClearanceSlack_m from every footprint not
// held and from the bounds. Planners keep their own margins inside it; the
// checkers default to it. [m]
#pragma once

namespace namo::geometry {

inline constexpr double kClearanceSlack_m = 0.01;

}  // namespace namo::geometry
