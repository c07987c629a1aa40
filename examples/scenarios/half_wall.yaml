# Experiment 5 (the paper's Fig. 1), change of places with a half wall: a whole-body goal — place
# an object on a table at the far end — while a person walks to a goal behind the robot.
name: half_wall
scene: ../scenes/ihm_hall.yaml
walls:
  - {from: [0.2, -2.1], to: [0.2, 0.2], thickness_m: 0.1, height_m: 1.6}
boxes:
  - {min: [2.7, -1.6, 0.0], max: [3.45, -0.6, 0.72]}   # table
robot: hsr
start: [-2.6, 0.9, 0.0, 0.0, 0.0, -1.57, -1.57, 0.0]
goal: [2.0, -1.1, 0.0, 0.3, -1.0, 0.0, -0.57, 0.0]
goal_kind: whole_body
timeout_s: 120
person_goals: [[-3.0, 1.2], [3.0, 1.2]]
people:
  - start: [3.0, 1.2]
    route: [[-3.0, 1.2]]
    start_delay_s: [2.0, 6.0]
    speed_mps: [0.9, 1.3]
    start_jitter_m: 0.15
