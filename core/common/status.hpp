// Error status and result type shared by every core/ module.
// No exceptions in core/: every fallible call returns a Status or Result<T>.
#pragma once

#include <cstdint>

namespace namo::common {

// Why a call failed. Stable numeric values: they appear in logs and hashes.
enum class [[nodiscard]] Status : std::uint8_t {
  kOk = 0,
  kInvalidArgument = 1,   // NaN, infinite, out of range or inconsistent input
  kCapacityExceeded = 2,  // a compile-time capacity (core/common/limits.hpp) is too small
  kNotFound = 3,          // a looked-up item does not exist
  kDegenerate = 4,        // geometry without area / rank (collinear points, ...)
  kNotConverged = 5,      // an iterative solver hit its iteration cap
  kBudgetExhausted = 6,   // a search ran out of its expansion budget
  kNoSolution = 7,        // a search finished: no solution in its action space
  kTimeout = 8,           // a state machine exceeded its time limit
  kParseError = 9,        // malformed textual input
  kOutOfRange = 10,       // index or value outside the permitted range
  kNotSeen = 11,          // perception: object not observed in this frame
  kCollision = 12,        // a motion or placement collides
  kInternal = 13,         // an invariant broke (also reported via the assert hook)
  kJointLimit = 14,       // the answer needs a joint beyond its limit
  kWedged = 15,           // a start inside an obstacle's clearance margin that cannot be moved out
                          // (nothing touched: a collision is kCollision)
};
// The highest value above (toString names every one up to it).
inline constexpr Status kLastStatus = Status::kWedged;

// Short, stable snake_case name, e.g. "capacity_exceeded"; never null.
[[nodiscard]] const char* toString(Status status);

[[nodiscard]] constexpr bool isOk(Status status) { return status == Status::kOk; }

// A value or a failure status. T must be default-constructible: on failure
// the value is T{} so that reading it is defined, never garbage.
template <class T>
class [[nodiscard]] Result {
 public:
  constexpr Result(const T& value) : m_value(value), m_status(Status::kOk) {}  // NOLINT: implicit on purpose
  constexpr Result(Status status) : m_value(), m_status(status) {}             // NOLINT: implicit on purpose

  [[nodiscard]] constexpr bool ok() const { return m_status == Status::kOk; }
  [[nodiscard]] constexpr Status status() const { return m_status; }
  [[nodiscard]] constexpr const T& value() const { return m_value; }
  [[nodiscard]] constexpr T& value() { return m_value; }
  [[nodiscard]] constexpr const T& valueOr(const T& fallback) const {
    return ok() ? m_value : fallback;
  }

 private:
  T m_value;
  Status m_status;
};

}  // namespace namo::common

// Propagate a non-ok Status from an expression.
#define NAMO_TRY(expr)                                                  \
  do {                                                                  \
    const ::namo::common::Status namo_try_status_ = (expr);             \
    if (namo_try_status_ != ::namo::common::Status::kOk) return namo_try_status_; \
  } while (0)
