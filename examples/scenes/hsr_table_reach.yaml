# The HSR reaching over a table (issue 3): 256 x 256 x 32 voxels of 0.05 m, origin (-6.4, -6.4, 0)
# (first voxel centre; cells are 0.05 m), 0.1 m full-height walls around the open arena
# |x| < 3.55, |y| < 2.1, a table x in [1.6, 2.4], y in [-0.6, 0.6], z in [0, 0.75], no floor.
# Start: base (-2, 0, 0), arm [lift 0, flex 0, roll 0, wrist_flex -1.57, wrist_roll 0];
# goal: base (1.2, 0, 0), arm [0.5, -1.0, 0, -0.57, 0]. Planner: original_release() settings.
# Duration: the original release's horizon estimate round(dist / 0.15 m/s / 0.5 s) * 0.5 s for the
# 3.2 m base move = 21.5 s (at the 0.17 m/s base limit the move needs at least 18.8 s).
name: hsr_table_reach
dimensions: 3
size: [256, 256, 32]
voxel_size_m: 0.05
origin_m: [-6.4, -6.4, 0.0]
boxes:
  - {min: [-3.65, -2.2, 0.0], max: [-3.55, 2.2, 1.6]}
  - {min: [3.55, -2.2, 0.0], max: [3.65, 2.2, 1.6]}
  - {min: [-3.65, -2.2, 0.0], max: [3.65, -2.1, 1.6]}
  - {min: [-3.65, 2.1, 0.0], max: [3.65, 2.2, 1.6]}
  - {min: [1.6, -0.6, 0.0], max: [2.4, 0.6, 0.75]}
robot: hsr
start: [-2.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.57, 0.0]
goal: [1.2, 0.0, 0.0, 0.5, -1.0, 0.0, -0.57, 0.0]
total_time_s: 21.5
