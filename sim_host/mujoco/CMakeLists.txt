# The MuJoCo plant (physics simulation of JVRC-1 and the scene) and its
# off-screen pictures: host only. core/ and firmware/ never see MuJoCo;
# namo_sim links this library when it is built (NAMO_HAVE_MUJOCO).
add_library(namo_mujoco STATIC mujoco_scene.cpp mujoco_plant.cpp filmstrip.cpp)
target_include_directories(namo_mujoco PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(namo_mujoco PUBLIC namo_sim_plant mujoco::mujoco
                      PRIVATE PkgConfig::OSMESA PkgConfig::CAIRO namo_warnings)
