# rhap.plan on scene files, occupancy arrays and fields, for built-in and URDF robots.
import numpy as np
import pytest

import rhap


def test_point2d_scene(root):
    r = rhap.plan(str(root / "examples/scenes/point2d_boxes.yaml"))
    assert r["status"] == "collision_free" and r["collision_free"]
    assert r["q"].shape == (20, 2) and r["v"].shape == (20, 2) and r["times"].shape == (20,)
    assert r["check"]["collision_free"] and r["check"]["min_clearance_m"] > 0
    assert r["dense_q"].shape[1] == 2 and r["dense_times"][-1] == pytest.approx(r["times"][-1])


def test_hsr_table_reach(root):
    r = rhap.plan(str(root / "examples/scenes/hsr_table_reach.yaml"))
    assert r["robot"] == "hsr" and r["q"].shape[1] == 8 and len(r["joint_names"]) == 8
    assert r["collision_free"], r["message"]


def test_point_robot_on_an_occupancy_array():
    occ = np.zeros((50, 50), bool)
    occ[20:30, 20:30] = True  # a 1 m box in the middle of a 5 m square
    r = rhap.plan(occupancy=occ, voxel_size=0.1, robot="point", start=[0.5, 2.5],
                  goal=[4.5, 2.6], time_s=10.0, states=20, preset="point2d", check_inter=5)
    assert r["collision_free"], r["message"]
    f = rhap.signed_field(occ, voxel_size=0.1)
    d, _ = f.distance(r["dense_q"])
    assert (d > 0.2).all()  # the disc (radius 0.2 m) never touches the box
    # the same world as a field gives the same plan
    r2 = rhap.plan(field=f, robot="point", start=[0.5, 2.5], goal=[4.5, 2.6], time_s=10.0,
                   states=20, preset="point2d", check_inter=5)
    np.testing.assert_allclose(r2["q"], r["q"], atol=1e-9)


def test_urdf_robot_with_spheres(root):
    robots = root / "examples/robots"
    occ = np.zeros((40, 40), bool)
    occ[30:34, 0:4] = True
    r = rhap.plan(occupancy=occ, voxel_size=0.05, origin=(-1.0, -1.0),
                  robot=str(robots / "planar_3link.urdf"),
                  spheres=str(robots / "planar_3link_spheres.yaml"),
                  start=[0.0, 0.0, 0.0], goal=[1.2, 0.3, 0.2], time_s=5.0, states=10)
    assert r["q"].shape == (10, 3)
    assert r["status"] in ("collision_free", "over_velocity_limit", "in_collision")


def test_plan_errors():
    assert "hsr" in rhap.robot_names()
    with pytest.raises(rhap.Error, match="unknown|allowed|robot"):
        rhap.plan(occupancy=np.zeros((5, 5)), robot="no-such-robot", start=[0, 0], goal=[1, 1],
                  time_s=1.0)
    with pytest.raises(rhap.Error, match="exactly one"):
        rhap.plan()
    with pytest.raises(rhap.Error, match="planar|2-D"):
        rhap.plan(occupancy=np.zeros((5, 5, 5)), robot="point", start=[0, 0], goal=[1, 1],
                  time_s=1.0)


def test_robot_models(root):
    hsr = rhap.Robot("hsr")
    assert hsr.dof == 8 and len(hsr.joint_names) == 8 and hsr.workspace_dim == 3
    q = np.zeros(8)
    c, J = hsr.sphere_centres(q, jacobians=True)
    assert c.shape == (len(hsr.sphere_radii), 3) and J.shape == (c.shape[0], 3, 8)
    h = 1e-6  # the Jacobian against central differences
    for j in range(8):
        e = np.zeros(8)
        e[j] = h
        num = (hsr.sphere_centres(q + e) - hsr.sphere_centres(q - e)) / (2 * h)
        np.testing.assert_allclose(J[:, :, j], num, atol=1e-5)
    arm = rhap.Robot(str(root / "examples/robots/planar_3link.urdf"),
                     spheres=str(root / "examples/robots/planar_3link_spheres.yaml"))
    assert arm.dof == 3 and arm.workspace_dim == 2
    with pytest.raises(rhap.Error, match="spheres|YAML|yaml"):
        rhap.Robot(str(root / "examples/robots/planar_3link.urdf"))
    r = rhap.plan(occupancy=np.zeros((40, 40), bool), voxel_size=0.05, origin=(-1.0, -1.0),
                  robot=arm, start=[0.0, 0.0, 0.0], goal=[1.2, 0.3, 0.2], time_s=5.0, states=10)
    assert r["robot"] == arm.name and r["q"].shape == (10, 3)
