// The memory of the executive's two planners: the NAMO planner's workspace
// (grid, components, MANIP-SEARCH) and the lattice's (search nodes, hash
// slots, open list, heuristic grid). The executive never needs both at once:
// planNamo writes its answer into ExecWorkspace::plan and keeps nothing in
// its workspace between calls, and each lattice query starts from scratch.
// So a board short of RAM can give both the same bytes (SharedPlanningMemory,
// the larger of the two instead of their sum), while the host keeps them
// apart (SeparatePlanningMemory). Results are the same
// either way: tests/exec/planning_memory_test.cpp checks it.
//
// A reference returned by namo() or nav() is valid until the next call of
// the other one (the shared memory then holds the other workspace).
#pragma once

#include <cstddef>
#include <new>
#include <type_traits>

#include "core/locomotion/nav_lattice.hpp"
#include "core/planner/namo_planner.hpp"

namespace namo::exec {

class PlanningMemory {
 public:
  PlanningMemory() = default;
  PlanningMemory(const PlanningMemory&) = delete;
  PlanningMemory& operator=(const PlanningMemory&) = delete;

  // The NAMO planner's workspace, ready for planNamo.
  [[nodiscard]] virtual planner::NamoWorkspaceBase& namo() = 0;
  // The lattice's workspace, ready for planNavigation.
  [[nodiscard]] virtual locomotion::NavWorkspaceBase& nav() = 0;
  // Grid cells the NAMO workspace holds (without switching to it).
  [[nodiscard]] virtual std::size_t namoCellCapacity() const = 0;

 protected:
  ~PlanningMemory() = default;
};

// Both workspaces, owned and kept apart (sizeof NamoWs + sizeof NavWs).
template <class NamoWs, class NavWs>
class SeparatePlanningMemory final : public PlanningMemory {
 public:
  [[nodiscard]] planner::NamoWorkspaceBase& namo() override { return m_namo; }
  [[nodiscard]] locomotion::NavWorkspaceBase& nav() override { return m_nav; }
  [[nodiscard]] std::size_t namoCellCapacity() const override { return NamoWs::kCellCapacity; }

 private:
  NamoWs m_namo;
  NavWs m_nav;
};

// Both workspaces in the same bytes (the larger sizeof): switching
// constructs the requested one in place, which ends the other's lifetime.
// Construction only sets up the workspace's internal pointers and clears its
// arrays (a few hundred KiB of stores), once per switch.
template <class NamoWs, class NavWs>
class SharedPlanningMemory final : public PlanningMemory {
  // Switching reuses the storage without running destructors.
  static_assert(std::is_trivially_destructible_v<NamoWs> && std::is_trivially_destructible_v<NavWs>,
                "shared planning workspaces must be trivially destructible");

 public:
  [[nodiscard]] planner::NamoWorkspaceBase& namo() override {
    if (m_namo == nullptr) {
      m_nav = nullptr;
      m_namo = new (m_bytes) NamoWs();  // placement into m_bytes, no heap
    }
    return *m_namo;
  }
  [[nodiscard]] locomotion::NavWorkspaceBase& nav() override {
    if (m_nav == nullptr) {
      m_namo = nullptr;
      m_nav = new (m_bytes) NavWs();  // placement into m_bytes, no heap
    }
    return *m_nav;
  }
  [[nodiscard]] std::size_t namoCellCapacity() const override { return NamoWs::kCellCapacity; }

  static constexpr std::size_t kBytes = sizeof(NamoWs) > sizeof(NavWs) ? sizeof(NamoWs) : sizeof(NavWs);

 private:
  alignas(NamoWs) alignas(NavWs) unsigned char m_bytes[kBytes];
  NamoWs* m_namo = nullptr;  // the live one, or neither
  NavWs* m_nav = nullptr;
};

}  // namespace namo::exec
