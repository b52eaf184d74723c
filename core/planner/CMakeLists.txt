# namo_planner: scene and plan in fixed-capacity form, their checkers, and
# NAMO-PLAN. Add sources to this list (one per line).
set(NAMO_PLANNER_SOURCES
  heuristic.cpp
  manip_search.cpp
  namo_planner.cpp
  planner_context.cpp
  plan_check.cpp
  scene_check.cpp
)
namo_core_library(namo_planner SOURCES ${NAMO_PLANNER_SOURCES} DEPS namo_search namo_geometry namo_common)
