# Experiment 4, narrow passage: two walls leave a 1.5 m gap in the middle of the arena that the
# robot and the person must both pass.
name: narrow_passage
scene: ../scenes/ihm_hall.yaml
walls:
  - {from: [0.0, -2.1], to: [0.0, -0.75], thickness_m: 0.2, height_m: 1.6}
  - {from: [0.0, 0.75], to: [0.0, 2.1], thickness_m: 0.2, height_m: 1.6}
robot: hsr
start: [-2.6, 0.0, 0.0, 0.0, 0.0, -1.57, -1.57, 0.0]
goal: [2.6, 0.0, 0.0, 0.0, 0.0, -1.57, -1.57, 0.0]
goal_kind: base
timeout_s: 90
person_goals: [[-3.0, 0.2], [3.0, 0.2]]
people:
  - start: [3.0, 0.2]
    route: [[-3.0, 0.2]]
    start_delay_s: [1.0, 4.0]
    speed_mps: [0.9, 1.3]
    start_jitter_m: 0.15
