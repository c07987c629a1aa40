# GPMP2's 2-D point-robot example as measured against GPMP2 (issue 3): 100 x 100 cells of 0.05 m,
# cell (c, r) centred at (0.05 c, 0.05 r); three boxes; a point robot of radius 0.2 m from
# (0.5, 0.5) to (4.5, 4.5) in T = 10 s (planner: Qc = I, epsilon 0.2, sigma_obs 0.1).
name: point2d_boxes
dimensions: 2
size: [100, 100]
voxel_size_m: 0.05
origin_m: [0.0, 0.0]
boxes:
  - {min: [1.2, 0.8], max: [2.0, 1.6]}
  - {min: [1.9, 2.3], max: [2.7, 3.1]}
  - {min: [3.4, 3.0], max: [4.2, 3.8]}
robot: point
start: [0.5, 0.5]
goal: [4.5, 4.5]
total_time_s: 10.0
