# Experiment 3, multi-goal: the person walks either to a goal behind the robot's start or to a
# hand-wash station on the far wall, across the robot's path (one of the two per seed).
name: multi_goal
scene: ../scenes/ihm_hall.yaml
boxes:
  - {min: [0.2, -2.1, 0.0], max: [0.8, -1.75, 0.9]}   # hand-wash station
robot: hsr
start: [-2.0, -0.6, 0.0, 0.0, 0.0, -1.57, -1.57, 0.0]
goal: [2.4, -0.6, 0.0, 0.0, 0.0, -1.57, -1.57, 0.0]
goal_kind: base
timeout_s: 90
person_goals: [[-3.1, -0.6], [0.5, -1.35]]
people:
  - start: [2.8, 1.4]
    route: [[-3.1, -0.6], [0.5, -1.35]]
    choose_one: true
    start_delay_s: [1.0, 4.0]
    speed_mps: [0.9, 1.3]
    start_jitter_m: 0.15
