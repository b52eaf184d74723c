namo_add_test(geometry_test
  SOURCES predicates_test.cpp polygon_test.cpp hull_test.cpp minkowski_test.cpp
          intersect_test.cpp mesh_test.cpp determinism_test.cpp convex_view_test.cpp
  LIBS namo_geometry)

# Reference checks against Debian's Qhull: host only, test-only dependency.
find_library(NAMO_QHULL_R qhull_r)
if(NAMO_TARGET STREQUAL "host" AND NAMO_QHULL_R)
  namo_add_test(geometry_qhull_test HOST_ONLY
    SOURCES hull_qhull_test.cpp
    LIBS namo_geometry ${NAMO_QHULL_R})
elseif(NAMO_TARGET STREQUAL "host")
  message(WARNING "libqhull_r not found (Debian libqhull-dev): geometry_qhull_test skipped")
endif()

# tools/mesh_prep on a generated mesh (host tool, host test).
if(TARGET namo_mesh_prep_lib)
  namo_add_test(mesh_prep_test HOST_ONLY
    SOURCES mesh_prep_test.cpp
    LIBS namo_mesh_prep_lib)
endif()
