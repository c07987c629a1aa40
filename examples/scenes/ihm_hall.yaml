# The Oxford-IHM arena as the paper's experiments used it: an open 7.1 x 4.2 m floor
# (|x| < 3.55, |y| < 2.1) with 0.1 m walls of full height, as a 3-D voxel map for the HSR.
# The scenarios in examples/scenarios/ add their obstacles to it.
name: ihm_hall
dimensions: 3
size: [160, 96, 32]
voxel_size_m: 0.05
origin_m: [-3.975, -2.375, 0.025]
walls:
  - {from: [-3.6, -2.15], to: [3.6, -2.15], thickness_m: 0.1, height_m: 1.6}
  - {from: [-3.6, 2.15], to: [3.6, 2.15], thickness_m: 0.1, height_m: 1.6}
  - {from: [-3.6, -2.15], to: [-3.6, 2.15], thickness_m: 0.1, height_m: 1.6}
  - {from: [3.6, -2.15], to: [3.6, 2.15], thickness_m: 0.1, height_m: 1.6}
