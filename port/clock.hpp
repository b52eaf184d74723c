// Port: monotonic time. core/ never reads a clock; the firmware loop asks the
// port and passes time in. Host replay and simulation use a virtual clock so
// runs are reproducible.
#pragma once

#include <cstdint>

namespace namo::port {

class Clock {
 public:
  // Monotonic time [us] since an arbitrary epoch (the start of the run).
  [[nodiscard]] virtual std::int64_t nowUs() const = 0;
  // Blocks (real clock) or jumps (virtual clock) until nowUs() >= deadlineUs.
  virtual void sleepUntilUs(std::int64_t deadlineUs) = 0;

 protected:
  ~Clock() = default;
};

// A clock that only moves when told: replay, simulation and tests.
class VirtualClock final : public Clock {
 public:
  [[nodiscard]] std::int64_t nowUs() const override { return m_nowUs; }
  void sleepUntilUs(std::int64_t deadlineUs) override {
    if (deadlineUs > m_nowUs) m_nowUs = deadlineUs;
  }
  void advanceUs(std::int64_t deltaUs) {
    if (deltaUs > 0) m_nowUs += deltaUs;
  }

 private:
  std::int64_t m_nowUs = 0;
};

}  // namespace namo::port
