# Scene/plan files, the core scene and plan checkers, rendering and namosim
# import. The checkers' own tests are portable (no files); the file readers'
# tests are host only (nlohmann, cairo, tinyxml2, data/).
namo_add_test(planner_check_test
  SOURCES scene_check_test.cpp plan_check_test.cpp
  LIBS namo_planner)

namo_add_test(planner_io_test HOST_ONLY
  SOURCES scene_io_test.cpp plan_io_test.cpp suite_test.cpp checker_agreement_test.cpp
          render_test.cpp namosim_import_test.cpp
  LIBS namo_port_host)
