# The open-loop comparison of planners (notebooks_cpp/open_loop_planners.cpp): SC-Explorer
# is recorded once per world and seed (the record stage); the notebook then replays each recording,
# pausing at its replanning times, and lets every planner variant choose from exactly that map and
# state. The followers (sc_explorer replaying its own recording) only check that the recording
# replays. 180-s missions: the stretch where coverage grows (SC-Explorer's T_C80 is 60-90 s here).
#   full:  build/bin/notebook_open_loop_planners --run --jobs 2 --in out/open_loop --out experiments/results/open_loop_planners
#   smoke: ... --run --smoke (tests): the first world and seed, 10-second missions in a small world
name: open_loop_planners
record:
  scenario: ../configs/sc_explorer.yaml
scenarios: [../configs/sc_explorer.yaml]
worlds:
  w0: ["world.seed=0"]
  w1: ["world.seed=1"]
  w2: ["world.seed=2"]
seed_count: 3
common: ["mission.budget_s=180"]
