#include "port/host/plan_io.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "port/host/json_util.hpp"
#include "port/host/scene_io.hpp"
#include "port/host/text.hpp"

namespace namo::port::host {

using nlohmann::json;
using planner::Plan;
using planner::PlanStep;
using planner::Scene;
using planner::StepType;

const char* outcomeName(common::Status outcome) {
  if (outcome == common::Status::kOk) return "solved";
  if (outcome == common::Status::kNoSolution) return "no_plan";
  return "error";
}

namespace {

using json_util::fail;
using json_util::typeName;

// Raised for capacity problems: bad input rather than a broken format.
class Unreadable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string num(double v) { return json(v).dump(); }

std::string pose(const geometry::Pose2& p) {
  std::string s;
  s += '[';
  s += num(p.x);
  s += ", ";
  s += num(p.y);
  s += ", ";
  s += num(p.yaw);
  s += ']';
  return s;
}

common::Status statusFromCode(const std::string& code) {
  for (int i = 0; i <= 255; ++i) {
    const auto s = static_cast<common::Status>(i);
    const char* name = common::toString(s);
    if (code == name) return s;
    if (std::string(name) == "unknown") continue;
  }
  return common::Status::kInternal;
}

// Poses and contacts obey the scene's limit on lengths (|value| <= 1e4 m):
// beyond it no scene has room, and the checker's sampling would not end.
constexpr double kMaxCoordinate = planner::SceneCheckSettings{}.maxCoordinate;

double number(const json& v, const std::string& where, double limit = kMaxCoordinate) {
  if (!v.is_number()) fail(where + ": expected a number, got " + typeName(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(where + ": not a finite number");
  if (!(std::fabs(d) <= limit)) {
    std::ostringstream os;
    os << where << ": " << d << " is out of range (|value| <= " << limit << ")";
    fail(os.str());
  }
  return d;
}

// A statistic held as a 64-bit integer: values beyond what it holds are
// refused (a cast of 1e300 would be undefined), fractions truncated.
std::int64_t count(const json& v, const std::string& where) {
  return static_cast<std::int64_t>(number(v, where, 9.0e18));
}

void parsePlanJson(const json& j, const Scene& scene, Plan& plan, PlanReadInfo& info) {
  if (!j.is_object()) fail("expected a JSON object at the top level, got " + typeName(j));
  auto ver = j.find("namo_plan");
  if (ver == j.end() || !ver->is_number_integer() || ver->get<long long>() != 1) {
    fail("namo_plan: expected format version 1");
  }
  if (auto sc = j.find("scene"); sc != j.end()) {
    if (!sc->is_string()) fail("scene: expected a string, got " + typeName(*sc));
    info.sceneName = sc->get<std::string>();
  }
  auto st = j.find("status");
  if (st == j.end() || !st->is_string()) fail("status: expected \"solved\", \"no_plan\" or \"error\"");
  const std::string status = st->get<std::string>();
  if (status == "solved") {
    info.outcome = common::Status::kOk;
  } else if (status == "no_plan") {
    info.outcome = common::Status::kNoSolution;
  } else if (status != "error") {
    fail("status: unknown status \"" + printable(status) + "\"");
  }
  if (status == "error") {
    auto e = j.find("error");
    if (e == j.end() || !e->is_object()) fail("error: a plan with status error needs {\"code\", \"message\"}");
    auto code = e->find("code");
    auto msg = e->find("message");
    if (code == e->end() || !code->is_string()) fail("error.code: expected a string");
    if (msg == e->end() || !msg->is_string()) fail("error.message: expected a string");
    info.errorCode = code->get<std::string>();
    info.errorMessage = msg->get<std::string>();
    info.outcome = statusFromCode(info.errorCode);
    // An error is never "solved" or "no_plan", whatever its code says.
    if (info.outcome == common::Status::kOk || info.outcome == common::Status::kNoSolution) {
      info.outcome = common::Status::kInternal;
    }
  }

  if (auto s = j.find("stats"); s != j.end()) {
    if (!s->is_object()) fail("stats: expected an object, got " + typeName(*s));
    if (auto t = s->find("plan_time_us"); t != s->end()) {
      plan.stats.planTimeUs = count(*t, "stats.plan_time_us");
    }
    if (auto x = s->find("expansions"); x != s->end()) {
      plan.stats.expansions = count(*x, "stats.expansions");
    }
  }

  auto steps = j.find("steps");
  if (steps == j.end()) {
    if (info.outcome == common::Status::kOk) fail("steps: required field is missing");
    return;
  }
  if (!steps->is_array()) fail("steps: expected an array, got " + typeName(*steps));
  if (steps->size() > limits::kMaxPlanSteps) {
    throw Unreadable("steps: " + std::to_string(steps->size()) + " steps exceed the capacity of " +
                     std::to_string(limits::kMaxPlanSteps) + " (limits::kMaxPlanSteps)");
  }
  for (std::size_t i = 0; i < steps->size(); ++i) {
    const json& sj = (*steps)[i];
    const std::string where = "steps[" + std::to_string(i) + "]";
    if (!sj.is_object()) fail(where + ": expected an object, got " + typeName(sj));
    PlanStep step;
    auto type = sj.find("type");
    if (type == sj.end() || !type->is_string()) fail(where + ".type: expected \"navigate\" or \"manipulate\"");
    const std::string t = type->get<std::string>();
    if (t == "navigate") {
      step.type = StepType::kNavigate;
    } else if (t == "manipulate") {
      step.type = StepType::kManipulate;
    } else {
      fail(where + ".type: unknown step type \"" + printable(t) + "\"");
    }
    auto path = sj.find("path");
    if (path == sj.end() || !path->is_array() || path->empty()) {
      fail(where + ".path: expected a non-empty array of [x, y, yaw] poses");
    }
    step.firstPose = static_cast<std::uint32_t>(plan.poses.size());
    for (std::size_t k = 0; k < path->size(); ++k) {
      const json& p = (*path)[k];
      const std::string pw = where + ".path[" + std::to_string(k) + "]";
      if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number()) {
        fail(pw + ": expected [x, y, yaw] numbers");
      }
      const geometry::Pose2 q{number(p[0], pw + "[0]"), number(p[1], pw + "[1]"), number(p[2], pw + "[2]")};
      if (plan.poses.pushBack(q) != common::Status::kOk) {
        throw Unreadable(pw + ": more poses than the capacity of " + std::to_string(limits::kMaxPlanPoses) +
                         " (limits::kMaxPlanPoses)");
      }
    }
    step.poseCount = static_cast<std::uint32_t>(path->size());
    if (step.type == StepType::kManipulate) {
      auto obj = sj.find("object");
      if (obj == sj.end() || !obj->is_string()) fail(where + ".object: expected an object id");
      const std::string id = obj->get<std::string>();
      step.object = findObject(scene, id);
      if (step.object < 0 && info.unknownObject.empty()) info.unknownObject = id;
      auto contacts = sj.find("contacts");
      if (contacts != sj.end()) {
        if (!contacts->is_array()) fail(where + ".contacts: expected an array of [x, y, z] points");
        if (contacts->size() > 2) {
          fail(where + ".contacts: " + std::to_string(contacts->size()) + " contacts, at most 2 (two hands)");
        }
        for (std::size_t k = 0; k < contacts->size(); ++k) {
          const json& c = (*contacts)[k];
          const std::string cw = where + ".contacts[" + std::to_string(k) + "]";
          if (!c.is_array() || c.size() < 2 || c.size() > 3) fail(cw + ": expected [x, y, z] numbers");
          step.contacts[k].x = number(c[0], cw + "[0]");
          step.contacts[k].y = number(c[1], cw + "[1]");
          step.contacts[k].z = c.size() == 3 ? number(c[2], cw + "[2]") : 0.0;
        }
        step.contactCount = static_cast<std::uint8_t>(contacts->size());
      }
    }
    (void)plan.steps.pushBack(step);  // size checked above
  }
}

}  // namespace

std::string planToJson(const Scene& scene, const Plan& plan, common::Status outcome, std::string_view errorMessage) {
  std::ostringstream os;
  os << "{\n  \"namo_plan\": 1,\n";
  os << "  \"scene\": " << jsonString(scene.name.text) << ",\n";
  const bool isError = outcome != common::Status::kOk && outcome != common::Status::kNoSolution;
  os << "  \"status\": \"" << outcomeName(outcome) << "\",\n";
  if (isError) {
    const std::string code = common::toString(outcome);
    const std::string message = errorMessage.empty() ? code : std::string(errorMessage);
    os << "  \"error\": { \"code\": " << jsonString(code) << ", \"message\": " << jsonString(message) << " },\n";
  }
  os << "  \"steps\": [";
  const bool writeSteps = !isError;
  for (std::size_t i = 0; writeSteps && i < plan.steps.size(); ++i) {
    const PlanStep& s = plan.steps[i];
    os << (i == 0 ? "\n" : ",\n");
    if (s.type == StepType::kNavigate) {
      os << "    { \"type\": \"navigate\", ";
    } else {
      const std::string id = s.object >= 0 && static_cast<std::size_t>(s.object) < scene.objects.size()
                                 ? scene.objects[static_cast<std::size_t>(s.object)].id.text
                                 : "";
      os << "    { \"type\": \"manipulate\", \"object\": " << jsonString(id) << ", \"contacts\": [";
      for (std::size_t k = 0; k < s.contactCount && k < 2; ++k) {
        os << (k ? ", " : "") << "[" << num(s.contacts[k].x) << ", " << num(s.contacts[k].y) << ", "
           << num(s.contacts[k].z) << "]";
      }
      os << "],\n      ";
    }
    os << "\"path\": [";
    for (std::uint32_t k = 0; k < s.poseCount; ++k) {
      const std::size_t idx = s.firstPose + k;
      if (idx >= plan.poses.size()) break;
      os << (k ? ", " : "") << pose(plan.poses[idx]);
    }
    os << "] }";
  }
  os << (writeSteps && !plan.steps.empty() ? "\n  ],\n" : "],\n");
  os << "  \"stats\": { \"plan_time_us\": " << plan.stats.planTimeUs << ", \"expansions\": " << plan.stats.expansions
     << " }\n}\n";
  return os.str();
}

bool savePlanFile(const std::string& path, const Scene& scene, const Plan& plan, common::Status outcome,
                  std::string& error, std::string_view errorMessage) {
  return json_util::writeFile(path, planToJson(scene, plan, outcome, errorMessage), error);
}

bool parsePlan(std::string_view text, const Scene& scene, Plan& plan, std::string& error, PlanReadInfo* infoOut,
               std::string_view source) {
  PlanReadInfo local;
  PlanReadInfo& info = infoOut ? *infoOut : local;
  info = PlanReadInfo{};
  const std::string prefix = source.empty() ? std::string() : std::string(source) + ": ";
  plan = Plan{};
  try {
    json j;
    std::string perr;
    if (!json_util::parseText(text, j, perr)) {
      info.kind = PlanReadError::kUnreadable;
      error = prefix + perr;
      return false;
    }
    parsePlanJson(j, scene, plan, info);
  } catch (const Unreadable& e) {
    info.kind = PlanReadError::kUnreadable;
    error = prefix + e.what();
    return false;
  } catch (const json_util::Failure& e) {
    info.kind = PlanReadError::kFormat;
    error = prefix + e.what();
    return false;
  } catch (const std::exception& e) {
    info.kind = PlanReadError::kUnreadable;
    error = prefix + "unexpected error: " + e.what();
    return false;
  }
  return true;
}

std::string describePlanCheck(const Scene& scene, const Plan& plan, const planner::PlanCheckResult& r) {
  using planner::PlanRule;
  using planner::PlanViolation;
  char buf[512];
  auto id = [&](std::int32_t i) -> std::string {
    if (i < 0 || static_cast<std::size_t>(i) >= scene.objects.size()) return "?";
    return scene.objects[static_cast<std::size_t>(i)].id.text;
  };
  if (r.valid()) {
    std::snprintf(buf, sizeof buf, "ok: %d steps, %d objects moved", r.steps, r.moved);
    return buf;
  }
  std::string where;
  if (r.step >= 0 && static_cast<std::size_t>(r.step) < plan.steps.size()) {
    where = "step " + std::to_string(r.step) +
            (plan.steps[static_cast<std::size_t>(r.step)].type == StepType::kNavigate ? " (navigate)" : " (manipulate)");
    if (r.atGrasp) where += " grasp";
    where += ": ";
  }
  const PlanRule rule = r.rule();
  const std::string head =
      rule == PlanRule::kFormat ? std::string("format: ") : "rule " + std::to_string(static_cast<int>(rule)) + ": ";
  const double x = r.where.x;
  const double y = r.where.y;
  switch (r.violation) {
    case PlanViolation::kDiscontinuous:
      std::snprintf(buf, sizeof buf, "starts at (%.3f, %.3f), %.4f m from where the previous step ended", x, y,
                    r.value);
      break;
    case PlanViolation::kTooCloseToBounds:
      std::snprintf(buf, sizeof buf, "torso at (%.3f, %.3f) is within %.3f m of the bounds", x, y, r.limit);
      break;
    case PlanViolation::kTooCloseToObject:
      std::snprintf(buf, sizeof buf, "torso at (%.3f, %.3f) is %.3f m from '%s' (needs %.3f)", x, y, r.value,
                    id(r.object).c_str(), r.limit);
      break;
    case PlanViolation::kContactOffOutline:
      std::snprintf(buf, sizeof buf, "contact %d (%.3f, %.3f) is %.3f m from the outline of '%s'", r.contact, x, y,
                    r.value, id(r.object).c_str());
      break;
    case PlanViolation::kContactOutOfReach:
      std::snprintf(buf, sizeof buf, "contact %d is %.3f m from the torso, reach is %g", r.contact, r.value, r.limit);
      break;
    case PlanViolation::kContactOffMesh:
      std::snprintf(buf, sizeof buf,
                    "contact %d (%.3f, %.3f) is %.3f m from every vertex 0.5 to 1.0 m high of the mesh of '%s'", r.contact,
                    x, y, r.value, id(r.object).c_str());
      break;
    case PlanViolation::kStaticObject:
      std::snprintf(buf, sizeof buf, "'%s' is static", id(r.object).c_str());
      break;
    case PlanViolation::kObjectLeavesBounds:
      std::snprintf(buf, sizeof buf, "'%s' leaves the bounds at torso (%.3f, %.3f)", id(r.object).c_str(), x, y);
      break;
    case PlanViolation::kObjectCollides:
      std::snprintf(buf, sizeof buf, "'%s' runs into '%s' at torso (%.3f, %.3f)", id(r.object).c_str(),
                    id(r.other).c_str(), x, y);
      break;
    case PlanViolation::kWrongContactCount:
      std::snprintf(buf, sizeof buf, "'%s' takes %g contact(s), got %g", id(r.object).c_str(), r.limit, r.value);
      break;
    case PlanViolation::kSmallHeadingNotOf8:
      std::snprintf(buf, sizeof buf, "heading %.2f deg is not one of the 8 directions", r.value * 57.29577951308232);
      break;
    case PlanViolation::kGoalMissed:
      std::snprintf(buf, sizeof buf, "the plan ends %.3f m from the goal (tolerance %g)", r.value, r.limit);
      break;
    case PlanViolation::kNoSteps:
    case PlanViolation::kEmptyPath:
    case PlanViolation::kBadPoseRange:
    case PlanViolation::kUnknownObject:
    case PlanViolation::kNoMotion:
      std::snprintf(buf, sizeof buf, "%s", planner::toString(r.violation));
      break;
    default:
      std::snprintf(buf, sizeof buf, "%s (%.4g, limit %.4g) at (%.3f, %.3f)", planner::toString(r.violation),
                    r.value, r.limit, x, y);
      break;
  }
  return head + where + buf;
}

PlanFileCheck checkPlanFiles(const std::string& scenePath, const std::string& planPath) {
  PlanFileCheck out;
  auto scene = std::make_unique<Scene>();
  std::string error;
  std::vector<ObjectExtras> extras;
  if (!loadSceneFile(scenePath, *scene, error, {}, &extras)) {
    out = {2, "unreadable", error};
    return out;
  }
  const std::vector<planner::MeshView> meshes = meshViews(extras);
  scene->meshes = meshes.data();
  auto plan = std::make_unique<Plan>();
  PlanReadInfo info;
  if (!loadPlanFile(planPath, *scene, *plan, error, &info)) {
    if (info.kind == PlanReadError::kFormat) {
      // Not a plan document (wrong version, missing or mistyped fields):
      // bad input, as for every reader; a plan that parses and breaks a
      // rule is the checker's "invalid" (1).
      out = {2, "format", error + " (not a version 1 plan document)"};
    } else {
      out = {2, "unreadable", error};
    }
    return out;
  }
  if (info.outcome != common::Status::kOk) {
    out = {0, "ok", std::string("ok: status ") + outcomeName(info.outcome)};
    return out;
  }
  auto ws = std::make_unique<planner::PlanCheckWorkspace>();
  const planner::PlanCheckResult r = planner::checkPlan(*scene, *plan, *ws);
  std::string message = describePlanCheck(*scene, *plan, r);
  if (r.violation == planner::PlanViolation::kUnknownObject && !info.unknownObject.empty()) {
    message += " " + inQuotes(info.unknownObject);
  }
  if (r.valid()) {
    out = {0, "ok", message};
  } else {
    const planner::PlanRule rule = r.rule();
    out = {1, rule == planner::PlanRule::kFormat ? std::string("format") : std::to_string(static_cast<int>(rule)),
           "invalid: " + message};
  }
  return out;
}

bool loadPlanFile(const std::string& path, const Scene& scene, Plan& plan, std::string& error, PlanReadInfo* info) {
  std::string text;
  if (!json_util::readFile(path, text, error)) {
    if (info) info->kind = PlanReadError::kUnreadable;
    return false;
  }
  return parsePlan(text, scene, plan, error, info, path);
}

}  // namespace namo::port::host
