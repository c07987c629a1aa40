# Body spheres of examples/robots/planar_3link.urdf: 5 per link, radius 0.05 m, spaced
# 0.1 m with the last at the link's tip (the same bodies as rhap::robot::planar_arm(3)).
name: planar_3link
workspace_dim: 2
joints: [joint1, joint2, joint3]
spheres:
  - {link: link1, centre: [0.1, 0, 0], radius: 0.05}
  - {link: link1, centre: [0.2, 0, 0], radius: 0.05}
  - {link: link1, centre: [0.3, 0, 0], radius: 0.05}
  - {link: link1, centre: [0.4, 0, 0], radius: 0.05}
  - {link: link1, centre: [0.5, 0, 0], radius: 0.05}
  - {link: link2, centre: [0.1, 0, 0], radius: 0.05}
  - {link: link2, centre: [0.2, 0, 0], radius: 0.05}
  - {link: link2, centre: [0.3, 0, 0], radius: 0.05}
  - {link: link2, centre: [0.4, 0, 0], radius: 0.05}
  - {link: link2, centre: [0.5, 0, 0], radius: 0.05}
  - {link: link3, centre: [0.1, 0, 0], radius: 0.05}
  - {link: link3, centre: [0.2, 0, 0], radius: 0.05}
  - {link: link3, centre: [0.3, 0, 0], radius: 0.05}
  - {link: link3, centre: [0.4, 0, 0], radius: 0.05}
  - {link: link3, centre: [0.5, 0, 0], radius: 0.05}
