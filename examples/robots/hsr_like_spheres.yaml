# Body spheres of examples/robots/hsr_like.urdf: the 22 spheres of the authors' HSR model
# (reference §1.4), in the same order as rhap::robot::hsr(). Centres in the link frame, metres.
name: hsr_like
base:
  type: planar
  joint_names: [odom_x, odom_y, odom_t]
  velocity_max: [0.17, 0.17, 0.5]
joints: [arm_lift_joint, arm_flex_joint, arm_roll_joint, wrist_flex_joint, wrist_roll_joint]
spheres:
  # base (link 0 of hsr())
  - {link: base_link, centre: [0.14, 0, 0.13], radius: 0.22}
  - {link: base_link, centre: [-0.14, 0, 0.13], radius: 0.22}
  - {link: base_link, centre: [0, 0.14, 0.13], radius: 0.22}
  - {link: base_link, centre: [0, -0.14, 0.13], radius: 0.22}
  - {link: base_link, centre: [-0.07, 0.07, 0.35], radius: 0.27}
  - {link: base_link, centre: [-0.07, -0.07, 0.35], radius: 0.27}
  - {link: base_link, centre: [-0.07, 0.07, 0.62], radius: 0.27}
  - {link: base_link, centre: [-0.07, -0.07, 0.62], radius: 0.27}
  # torso after the lift, and the head (link 1)
  - {link: torso_link, centre: [0, 0, 0.1], radius: 0.11}
  - {link: torso_link, centre: [0, 0, 0.2], radius: 0.11}
  - {link: torso_link, centre: [0, 0, 0.3], radius: 0.11}
  - {link: torso_link, centre: [-0.04, 0, 0.53], radius: 0.27}
  # arm_flex (link 2)
  - {link: arm_flex_link, centre: [0, 0, 0], radius: 0.11}
  - {link: arm_flex_link, centre: [0, 0, 0.12], radius: 0.11}
  - {link: arm_flex_link, centre: [0, 0, 0.22], radius: 0.11}
  # arm_roll (link 3)
  - {link: arm_roll_link, centre: [0.01, 0, 0], radius: 0.10}
  - {link: arm_roll_link, centre: [0.01, -0.07, 0], radius: 0.10}
  # wrist_flex (link 4): none; wrist_roll / gripper (link 5)
  - {link: wrist_roll_link, centre: [-0.01, 0, 0.10], radius: 0.09}
  - {link: wrist_roll_link, centre: [0, 0.04, 0.15], radius: 0.04}
  - {link: wrist_roll_link, centre: [0, -0.04, 0.15], radius: 0.04}
  - {link: wrist_roll_link, centre: [0, 0.04, 0.19], radius: 0.04}
  - {link: wrist_roll_link, centre: [0, -0.04, 0.19], radius: 0.04}
