# Experiment 2, change of places with a central obstacle: the person's path curves around it.
name: change_of_places_obstacle
scene: ../scenes/ihm_hall.yaml
boxes:
  - {min: [-0.35, -0.35, 0.0], max: [0.35, 0.35, 1.0]}
robot: hsr
start: [-2.6, 0.3, 0.0, 0.0, 0.0, -1.57, -1.57, 0.0]
goal: [2.6, 0.3, 0.0, 0.0, 0.0, -1.57, -1.57, 0.0]
goal_kind: base
timeout_s: 90
person_goals: [[-3.0, -0.3], [3.0, -0.3]]
people:
  - start: [3.0, -0.3]
    route: [[-3.0, -0.3]]
    start_delay_s: [1.0, 4.0]
    speed_mps: [0.9, 1.3]
    start_jitter_m: 0.15
