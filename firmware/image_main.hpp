// What every firmware image does at boot (firmware/host/main.cpp,
// firmware/cortex_m7/main.cpp): the self test, then the built-in run, one
// result line each on stdout; the exit status is 0 only when the self-test
// hash is kSelfTestHash, the built-in run reached the goal and its hash is
// kBuiltinRunHash.
#pragma once

#include <cinttypes>
#include <cstdio>

#include "firmware/selftest.hpp"
#include "sim_host/plant/builtin_run.hpp"

namespace namo::firmware {

// storage: the image's static instance; log: where the run's events go
// (nullptr: only the result lines).
inline int runImage(sim_host::EmbeddedBuiltinRunStorage& storage, port::LogSink* log) {
  const std::uint64_t selfTest = selfTestHash();
  std::printf("selftest hash=0x%016" PRIx64 " expected=0x%016" PRIx64 "\n", selfTest, kSelfTestHash);
  sim_host::BuiltinRunResult r;
  const common::Status setup = sim_host::runBuiltinScene(storage.memory(), log, &r);
  std::printf("builtin goal=%s status=%s phase=%s replans=%d time=%.3f s ticks=%" PRId64
              " collisions=%" PRId64 "/%" PRId64 " hash=0x%016" PRIx64 " expected=0x%016" PRIx64 "\n",
              r.goalReached ? "reached" : "missed", common::toString(setup != common::Status::kOk ? setup : r.status),
              exec::toString(r.phase), static_cast<int>(r.replans), 1e-6 * static_cast<double>(r.execTimeUs),
              r.ticks, r.collisions.robotTicks, r.collisions.objectTicks, r.hash, sim_host::kBuiltinRunHash);
  const bool ok = selfTest == kSelfTestHash && setup == common::Status::kOk && r.goalReached &&
                  r.hash == sim_host::kBuiltinRunHash;
  return ok ? 0 : 1;
}

}  // namespace namo::firmware
