# Experiment 1, change of places: the robot and a person swap ends of the arena head-on.
name: change_of_places
scene: ../scenes/ihm_hall.yaml
robot: hsr
# [x, y, yaw, arm_lift, arm_flex, arm_roll, wrist_flex, wrist_roll]
start: [-2.6, 0.0, 0.0, 0.0, 0.0, -1.57, -1.57, 0.0]
goal: [2.6, 0.0, 0.0, 0.0, 0.0, -1.57, -1.57, 0.0]
goal_kind: base
timeout_s: 90
person_goals: [[-3.0, 0.0], [3.0, 0.0]]
people:
  - start: [3.0, 0.0]
    route: [[-3.0, 0.0]]
    start_delay_s: [1.0, 4.0]
    speed_mps: [0.9, 1.3]
    start_jitter_m: 0.15
