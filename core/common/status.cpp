#include "core/common/status.hpp"

namespace namo::common {

const char* toString(Status status) {
  switch (status) {
    case Status::kOk: return "ok";
    case Status::kInvalidArgument: return "invalid_argument";
    case Status::kCapacityExceeded: return "capacity_exceeded";
    case Status::kNotFound: return "not_found";
    case Status::kDegenerate: return "degenerate";
    case Status::kNotConverged: return "not_converged";
    case Status::kBudgetExhausted: return "budget_exhausted";
    case Status::kNoSolution: return "no_solution";
    case Status::kTimeout: return "timeout";
    case Status::kParseError: return "parse_error";
    case Status::kOutOfRange: return "out_of_range";
    case Status::kNotSeen: return "not_seen";
    case Status::kCollision: return "collision";
    case Status::kInternal: return "internal";
    case Status::kJointLimit: return "joint_limit";
    case Status::kWedged: return "wedged";
  }
  return "unknown";
}

}  // namespace namo::common
