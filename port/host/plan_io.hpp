// Plan files (*.plan.json, ../shared/spec/scene-plan.md version 1) to and
// from planner::Plan. Object names are resolved against the scene the plan
// belongs to. Host only; nothing throws out of these functions.
#pragma once

#include <string>
#include <string_view>

#include "core/planner/plan.hpp"
#include "core/planner/plan_check.hpp"
#include "core/planner/scene.hpp"

namespace namo::port::host {

// Why reading a plan failed: kUnreadable is bad input (no file, malformed
// JSON, capacity); kFormat is a well-formed JSON document that breaks the
// plan format (the checkers call such a plan invalid, not unreadable).
enum class PlanReadError { kNone, kUnreadable, kFormat };

struct PlanReadInfo {
  PlanReadError kind = PlanReadError::kNone;
  // The file's "status": kOk solved, kNoSolution no_plan, else the error
  // code (kInternal for a code this build does not know).
  common::Status outcome = common::Status::kOk;
  std::string sceneName;       // "scene" field
  std::string errorCode;       // status "error": error.code as written
  std::string errorMessage;    // status "error": error.message
  std::string unknownObject;   // first manipulate step naming an object the scene lacks
};

// Plan to JSON. `outcome` is what planNamo returned: kOk writes status
// solved, kNoSolution no_plan, anything else error with that code (and no
// steps); `errorMessage` fills error.message (default: the code's name).
[[nodiscard]] std::string planToJson(const planner::Scene& scene, const planner::Plan& plan,
                                     common::Status outcome, std::string_view errorMessage = "");
[[nodiscard]] bool savePlanFile(const std::string& path, const planner::Scene& scene,
                                const planner::Plan& plan, common::Status outcome, std::string& error,
                                std::string_view errorMessage = "");

// JSON text to `plan`. A manipulate step naming an unknown object gets
// object == -1 (and info.unknownObject) so that the checker reports it in
// order; every other format problem fails here with a message naming the
// field ("steps[2].path[0]: expected [x, y, yaw] numbers").
[[nodiscard]] bool parsePlan(std::string_view text, const planner::Scene& scene, planner::Plan& plan,
                             std::string& error, PlanReadInfo* info = nullptr, std::string_view source = "");
[[nodiscard]] bool loadPlanFile(const std::string& path, const planner::Scene& scene, planner::Plan& plan,
                                std::string& error, PlanReadInfo* info = nullptr);

// One line in namo_check.py's style: "rule 2: step 1 (navigate): torso at
// (1.200, 2.500) is 0.150 m from 'chair' (needs 0.290)"; "ok: ..." if valid.
[[nodiscard]] std::string describePlanCheck(const planner::Scene& scene, const planner::Plan& plan,
                                            const planner::PlanCheckResult& result);

// `namo check` as a function: loads both files, runs planner::checkPlan.
// exitCode 0 valid, 1 invalid (the checker's verdict: a rule broken, or
// "format" for a parsed plan without steps or naming an unknown object),
// 2 unreadable or not a plan document (rule "format" when the JSON parses
// but breaks the plan schema); rule is "ok", "format", "1".."6" or
// "unreadable"; message is one line.
struct PlanFileCheck {
  int exitCode = 2;
  std::string rule;
  std::string message;
};
[[nodiscard]] PlanFileCheck checkPlanFiles(const std::string& scenePath, const std::string& planPath);

// A plan file's status for planNamo's outcome: "solved" (kOk), "no_plan"
// (kNoSolution), "error" (anything else).
[[nodiscard]] const char* outcomeName(common::Status outcome);

}  // namespace namo::port::host
