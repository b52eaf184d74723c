# The exit-code contract of the host program (sim_host/command.hpp, README
# "Exit codes"), pinned per subcommand by running the real binary: one CTest
# test per case (tests/cli/expect.sh checks the exit code and what was
# printed), plus shell tests for outputs (atomic files, run directories,
# stdout errors, long and non-UTF-8 values) and run directories. Host only:
# cross builds carry only `sim` and `replay`. Each case takes well under a
# second except the few short simulations.
if(NOT NAMO_TARGET STREQUAL "host" OR NOT TARGET namo)
  return()
endif()

set(_namo $<TARGET_FILE:namo>)
set(_scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
file(MAKE_DIRECTORY ${_scratch})
set(_fig1 data/scenes/figure1_chair.scene.json)
set(_plans tests/planner_io/plans)
set(_scenes tests/cli/scenes)
set(_urdf data/robots/jvrc1/jvrc1.urdf)

# namo_cli(NAME [CHECK...] CODES -- SUBCOMMAND ARGS...): see expect.sh.
function(namo_cli name)
  add_test(NAME namo_cli.${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh ${ARGN}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(namo_cli.${name} PROPERTIES LABELS host)
endfunction()

# --- every subcommand: the contract is in its --help ----------------------
foreach(sub check fk gains ik import-namosim limits plan render replay selftest sim track trc walk)
  namo_cli(help.${sub} --stdout "Exit codes: 0 success" 0 -- ${_namo} ${sub} --help)
endforeach()
namo_cli(app.unknown_subcommand --stderr "^namo: error: " --no-stdout 2 -- ${_namo} fly)
namo_cli(app.unknown_flag --stderr "^namo plan: error: .*--bogus" --no-stdout 2 -- ${_namo} plan ${_fig1} --bogus)

# --- check: 0 valid, 1 a rule broken, 2 not a plan or no file --------------
namo_cli(check.valid --stdout "^ok: " 0 -- ${_namo} check ${_fig1} ${_plans}/figure1_valid.plan.json)
namo_cli(check.rule_broken --stdout "^invalid: rule 3: " 1 -- ${_namo} check ${_fig1} ${_plans}/figure1_rule3_off_outline.plan.json)
namo_cli(check.no_steps --stdout "^invalid: format: .*no_steps|^invalid: format" 1 -- ${_namo} check ${_fig1} ${_plans}/figure1_format_no_steps.plan.json)
namo_cli(check.not_a_plan --stderr "^namo check: error: .*namo_plan: expected format version 1" --no-stdout 2
  -- ${_namo} check ${_fig1} ${_plans}/figure1_format_version.plan.json)
namo_cli(check.missing_file --stderr "^namo check: error: .*cannot open" --no-stdout 2 -- ${_namo} check ${_fig1} no/such.plan.json)

# --- plan: 0 solved, 3 no plan, 4 budget or capacity, 2 bad input ----------
namo_cli(plan.solved 0 -- ${_namo} plan ${_fig1} -o ${_scratch}/figure1.plan.json -q)
namo_cli(plan.no_plan 3 -- ${_namo} plan tests/planner/scenes/unsolvable_static_chair.scene.json -o ${_scratch}/none.plan.json -q)
namo_cli(plan.budget --stderr "work budget of 10 expansions exhausted" 4 -- ${_namo} plan ${_fig1} --budget 10 -o ${_scratch}/b.plan.json)
namo_cli(plan.capacity --stderr "capacity" 4
  -- ${_namo} plan data/scenes/gen100_000_m10.scene.json --resolution 0.005 -o ${_scratch}/c.plan.json)
namo_cli(plan.budget_negative --stderr "^namo plan: error: --budget: '-5' is not an integer in \\[1, 100000000\\]" --no-stdout 2
  -- ${_namo} plan ${_fig1} --budget -5)
namo_cli(plan.max_depth_negative --stderr "^namo plan: error: --max-depth: '-1' is not an integer in \\[0, 32\\]" 2
  -- ${_namo} plan ${_fig1} --max-depth -1)
namo_cli(plan.resolution_nan --stderr "^namo plan: error: --resolution: 'nan' is not a number" 2
  -- ${_namo} plan ${_fig1} --resolution nan)
namo_cli(plan.object_outside_bounds --stderr "^namo plan: error: .*objects\\[6\\] 'far_box' lies wholly outside the bounds" 2
  -- ${_namo} plan ${_scenes}/object_outside.scene.json)
namo_cli(plan.goal_in_static_object --stderr "^namo plan: error: .*goal: \\(3.5, 2.5\\) is inside static objects\\[0\\] 'pillar'" 2
  -- ${_namo} plan ${_scenes}/goal_in_static.scene.json)
namo_cli(plan.goal_outside_bounds --stderr "goal: \\(5.5, 2.5\\) is outside the bounds" 2 -- ${_namo} plan ${_scenes}/goal_outside.scene.json)
namo_cli(plan.goal_against_bounds --stderr "goal: \\(4.9, 2.5\\) is 0.1 m from the bounds: the robot .* cannot stand" 2
  -- ${_namo} plan ${_scenes}/goal_at_wall.scene.json)
namo_cli(plan.reach_below_radius --stderr "robot.reach: 0.2 m is below robot.radius 0.3 m" 2
  -- ${_namo} plan ${_scenes}/reach_below_radius.scene.json)
namo_cli(plan.missing_scene --stderr "^namo plan: error: no/such.json: cannot open" --no-stdout 2 -- ${_namo} plan no/such.json)

# --- render: 0, or 2 for any bad input or output ----------------------------
namo_cli(render.svg --stdout "^wrote " 0 -- ${_namo} render ${_fig1} ${_plans}/figure1_valid.plan.json -o ${_scratch}/f1.svg)
namo_cli(render.not_a_plan --stderr "^namo render: error: .*namo_plan" --no-stdout 2
  -- ${_namo} render ${_fig1} ${_plans}/figure1_format_version.plan.json -o ${_scratch}/x.svg)
namo_cli(render.scale_nan --stderr "--scale: 'nan' is not a number" 2 -- ${_namo} render ${_fig1} -o ${_scratch}/x.png --scale nan)
namo_cli(render.too_large --stderr "larger than 8192 px a side" 2
  -- ${_namo} render data/scenes/gen100_000_m10.scene.json -o ${_scratch}/x.png --scale 1000)
namo_cli(render.bad_extension --stderr "must end in .svg or .png" 2 -- ${_namo} render ${_fig1} -o ${_scratch}/x.jpg)

# --- sim: 0 goal, 2 bad input, 3 no plan, 4 --max-time, 5 execution failed --
namo_cli(sim.no_plan --stdout "goal NOT reached \\(no_solution" 3
  -- ${_namo} sim tests/planner/scenes/unsolvable_static_chair.scene.json -o ${_scratch}/sim_no_plan --force --plant kinematic -q --no-pictures)
namo_cli(sim.max_time --stdout "goal NOT reached \\(timeout" 4
  -- ${_namo} sim ${_fig1} -o ${_scratch}/sim_max_time --force --plant kinematic -q --no-pictures --max-time 2)
# A chair 5 cm tall: the plan moves it, but no hand reaches that low.
namo_cli(sim.execution_failed --stdout "goal NOT reached \\(not_converged" 5
  -- ${_namo} sim ${_scenes}/low_chair.scene.json -o ${_scratch}/sim_low_chair --force --plant kinematic -q --no-pictures --max-time 100)
namo_cli(sim.max_time_negative --stderr "^namo sim: error: --max-time: '-1' is not a number in \\[1, 7200\\]" --no-stdout 2
  -- ${_namo} sim ${_fig1} -o ${_scratch}/sim_never --max-time -1)
namo_cli(sim.seed_not_a_number --stderr "^namo sim: error: .*--seed = banana" --no-stdout 2
  -- ${_namo} sim ${_fig1} -o ${_scratch}/sim_never --seed banana)
namo_cli(sim.bad_scene --stderr "^namo sim: error: .*wholly outside the bounds" --no-stdout 2
  -- ${_namo} sim ${_scenes}/object_outside.scene.json -o ${_scratch}/sim_never)
namo_cli(sim.output_is_a_file --stderr "^namo sim: error: -o: .*exists and is not a directory" --no-stdout 2
  -- ${_namo} sim ${_fig1} -o ${_fig1})
if(NAMO_HAVE_MUJOCO)
  namo_cli(sim.mujoco_fault_not_modelled --stderr "^namo sim: error: .*--fault heavy: not modelled by the mujoco plant" --no-stdout 2
    -- ${_namo} sim ${_fig1} -o ${_scratch}/sim_never --plant mujoco --fault heavy)
  namo_cli(sim.mujoco_no_mjcf --stderr "^namo sim: error: .*no/such/robot: not a JVRC-1 MJCF folder" --no-stdout 2
    -- ${_namo} sim ${_fig1} -o ${_scratch}/sim_never --plant mujoco --mjcf no/such/robot)
  # namosim's scene is for a 7 cm disc: JVRC-1's shoulder starts in a wall.
  namo_cli(sim.mujoco_start_in_a_wall
    --stderr "^namo sim: error: .*JVRC-1 at the start pose: [A-Z_]+ touched wall_[a-z_0-9]+ \\(scene robot.radius 0.073 m\\)" --no-stdout 2
    -- ${_namo} sim data/scenes/namosim_minimal_stilman_2005.scene.json -o ${_scratch}/sim_never --plant mujoco)
endif()

# --- walk: checks its plan first ------------------------------------------
namo_cli(walk.ok --stdout "lattice plan check: ok" 0
  -- ${_namo} walk ${_fig1} ${_plans}/figure1_valid.plan.json -o ${_scratch}/walk_ok --force)
namo_cli(walk.contact_off_outline --stderr "^namo walk: error: .*does not check against the scene.*rule 3: .*contact" --no-stdout 2
  -- ${_namo} walk ${_fig1} ${_plans}/figure1_rule3_off_outline.plan.json -o ${_scratch}/walk_never)
namo_cli(walk.no_steps --stderr "^namo walk: error: .*does not check against the scene.*format" --no-stdout 2
  -- ${_namo} walk ${_fig1} ${_plans}/figure1_format_no_steps.plan.json -o ${_scratch}/walk_never)
namo_cli(walk.unknown_object --stderr "^namo walk: error: .*does not check against the scene" --no-stdout 2
  -- ${_namo} walk ${_fig1} ${_plans}/figure1_format_unknown_object.plan.json -o ${_scratch}/walk_never)
namo_cli(walk.not_solved --stderr "^namo walk: error: .*status is no_plan" --no-stdout 2
  -- ${_namo} walk ${_fig1} ${_plans}/figure1_no_plan.plan.json -o ${_scratch}/walk_never)
namo_cli(walk.weight_zero --stderr "^namo walk: error: --weight: '0' is not a number in \\[1, 100\\]" --no-stdout 2
  -- ${_namo} walk ${_fig1} ${_plans}/figure1_valid.plan.json -o ${_scratch}/walk_never --weight 0)
namo_cli(walk.budget --stderr "lattice budget_exhausted after 1 expansions" 4
  -- ${_namo} walk ${_fig1} ${_plans}/figure1_valid.plan.json -o ${_scratch}/walk_budget --force -q --budget 1)

# --- fk, ik, gains: ranges, no nan, bounded time --------------------------
set(_chain --urdf ${_urdf} --base PELVIS_S --tip R_WRIST_Y_S)
namo_cli(fk.ok --stdout "^0.000000000 -0.240000000 -0.022000000 1.000000000" 0 -- ${_namo} fk ${_chain} 0 0 0 0 0 0 0 0 0 0)
namo_cli(fk.huge_value --stderr "^namo fk: error: joint value 1 \\(WAIST_Y\\): '1e10' is not a number in \\[-10000, 10000\\]" --no-stdout 2
  -- ${_namo} fk ${_chain} 1e10 0 0 0 0 0 0 0 0 0)
namo_cli(fk.nan_value --stderr "'nan' is not a number" --no-stdout 2 -- ${_namo} fk ${_chain} 0 0 nan 0 0 0 0 0 0 0)
namo_cli(fk.wrong_count --stderr "has 10 joints, got 2 values" 2 -- ${_namo} fk ${_chain} 0 0)
namo_cli(fk.no_link --stderr "^namo fk: error: .*no link 'NOPE'" 2 -- ${_namo} fk --urdf ${_urdf} --base PELVIS_S --tip NOPE)
namo_cli(ik.converged --stdout "^status ok" 0 -- ${_namo} ik ${_chain} 0.2 -0.3 0.1)
namo_cli(ik.iteration_cap --stdout "^status not_converged" 4 -- ${_namo} ik ${_chain} 3 -0.3 0.1 --max-iterations 1000)
namo_cli(ik.max_iterations_too_large --stderr "--max-iterations: '2000000000' is not an integer in \\[1, 100000\\]" 2
  -- ${_namo} ik ${_chain} 0.2 -0.3 0.1 --max-iterations 2000000000)
namo_cli(ik.huge_target --stderr "target value 1 is not a number in" 2 -- ${_namo} ik ${_chain} 1e300 0 0)
namo_cli(gains.ok --stdout "^# dt=0.005" 0 -- ${_namo} gains)
namo_cli(gains.dt_zero --stderr "^namo gains: error: --dt: '0' is not a number in" --no-stdout 2 -- ${_namo} gains --dt 0)
namo_cli(gains.capacity --stderr "2000 preview samples exceed the capacity of 512" 4 -- ${_namo} gains --horizon 10)

# --- import-namosim, trc, track, replay, selftest --------------------------
namo_cli(import_namosim.ok 0 -- ${_namo} import-namosim data/namosim/minimal_stilman_2005.svg -o ${_scratch}/imported.scene.json -q)
namo_cli(import_namosim.name_too_long --stderr "^namo import-namosim: error: --name '.*' is longer than 31 bytes" 2
  -- ${_namo} import-namosim data/namosim/minimal_stilman_2005.svg --name abcdefghijabcdefghijabcdefghijabcdefghij)
namo_cli(import_namosim.output_is_input --stderr "is the input SVG" 2
  -- ${_namo} import-namosim data/namosim/minimal_stilman_2005.svg -o data/namosim/minimal_stilman_2005.svg)
# A number after Z used to loop for ever (found by namosim_fuzz).
namo_cli(import_namosim.number_after_z --stderr "^namo import-namosim: error: a number after the path command 'Z' \\(.*hang_number_after_z.svg\\)" 2
  -- ${_namo} import-namosim tests/fuzz_corpus/namosim/hang_number_after_z.svg -o ${_scratch}/z.scene.json)
set_tests_properties(namo_cli.import_namosim.number_after_z PROPERTIES TIMEOUT 20)
namo_cli(trc.ok --stdout "^markers: " 0 -- ${_namo} trc data/trc/markers_walk.trc)
namo_cli(trc.malformed --stderr "^namo trc: error: .*bad_number.trc:[0-9]+:[0-9]+: " --no-stdout 2
  -- ${_namo} trc tests/port_trc/fixtures/bad_number.trc)
namo_cli(track.bad_body --stderr "^namo track: error: --body 'nobody': expected NAME=MARKER" 2
  -- ${_namo} track data/trc/markers_walk.trc --body nobody)
namo_cli(track.min_markers_range --stderr "--min-markers: '99' is not an integer in \\[3, 8\\]" 2
  -- ${_namo} track data/trc/markers_walk.trc --body a=b,c,d --min-markers 99)
namo_cli(replay.missing_dir --stderr "^namo replay: error: no/such/run/scene.json: cannot open" --no-stdout 2 -- ${_namo} replay no/such/run)
namo_cli(selftest.ok --stdout "ok$" 0 -- ${_namo} selftest)

# --- outputs and messages: shell tests ------------------------------------
add_test(NAME namo_cli.outputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/outputs.sh ${_namo} ${_scratch}/outputs
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME namo_cli.messages COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/messages.sh ${_namo} ${_scratch}/messages
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Run directories made unreadable one file at a time, from the Figure 1 run
# of tests/exec (fixture namo_cli_figure1).
add_test(NAME namo_cli.replay_run_dirs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/replay_run_dirs.sh ${_namo} ${CMAKE_BINARY_DIR}/tests/exec/namo_cli_figure1
          ${_scratch}/replay
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(namo_cli.outputs namo_cli.messages namo_cli.replay_run_dirs PROPERTIES LABELS host)
set_tests_properties(namo_cli.replay_run_dirs PROPERTIES FIXTURES_REQUIRED namo_cli_figure1)

# The documented limits are the program's (tools/update_limits_doc.sh).
add_test(NAME namo_cli.limits_doc COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/limits_doc.sh ${_namo}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(namo_cli.limits_doc PROPERTIES LABELS host)

# The run-directory readers on their own (sim_host/sim/run_dir).
namo_add_test(run_dir_test HOST_ONLY SOURCES run_dir_test.cpp LIBS namo_sim)
# What plots.png shows and its ranges (sim_host/sim/plot_series), without pixels.
namo_add_test(plot_series_test HOST_ONLY SOURCES plot_series_test.cpp LIBS namo_sim)
# result.txt's figures (sim_host/sim/run_metrics) on constructed trajectories and plans.
namo_add_test(run_metrics_test HOST_ONLY SOURCES run_metrics_test.cpp LIBS namo_sim)
