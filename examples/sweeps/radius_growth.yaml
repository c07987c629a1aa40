# How fast the person cylinder the planner keeps out of should grow with prediction time, for
# people who brake late for the robot and for people who ignore it (the five experiments, rhap).
#   rhap sweep examples/sweeps/radius_growth.yaml            # lists the 16 tasks
#   tools/slurm/submit.sh sweep out/radius examples/sweeps/radius_growth.yaml
scenarios: [change_of_places, change_of_places_obstacle, multi_goal, narrow_passage, half_wall]
methods: [rhap]
seeds: 6
shards_per_point: 2
grid:
  episode.people: [yield-late, ignore]
  episode.radius_growth_mps: [0, 0.05, 0.1, 0.2]
