// Port: where tracker frames come from (file replay, simulated tracker, a live
// driver later).
#pragma once

#include "core/common/status.hpp"
#include "core/perception/marker_frame.hpp"

namespace namo::port {

class TrackerSource {
 public:
  // Fills *frame with the next frame whose time has come at nowUs [us].
  // kNotFound: no new frame yet (or the stream ended: see finished()).
  // kParseError / kInvalidArgument: the source is broken; details via LogSink.
  [[nodiscard]] virtual common::Status poll(std::int64_t nowUs, perception::MarkerFrame* frame) = 0;
  [[nodiscard]] virtual bool finished() const = 0;

 protected:
  ~TrackerSource() = default;
};

// A source that never delivers (firmware without a tracker, tests).
class NullTrackerSource final : public TrackerSource {
 public:
  [[nodiscard]] common::Status poll(std::int64_t, perception::MarkerFrame*) override {
    return common::Status::kNotFound;
  }
  [[nodiscard]] bool finished() const override { return true; }
};

}  // namespace namo::port
