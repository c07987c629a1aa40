# rhap.predict (tracks -> predictions with probabilities), rhap.resample_track and the ATLAS
# evaluation on the synthetic ATLAS data in data/.
import numpy as np
import pytest

import rhap


def straight_tracks():
    return [np.array([[0.4 * k, 0.0] for k in range(8)]),
            np.array([[5.0, 0.3 * k] for k in range(8)])]


def test_cvm_extrapolates_a_straight_walk():
    p = rhap.predict(straight_tracks(), method="cvm", horizon_steps=5, dt_s=0.4, t_now_s=2.8)
    assert p["mean"].shape == (2, 5, 2)
    np.testing.assert_allclose(p["mean"][0, :, 0], 2.8 + 0.4 * np.arange(1, 6), atol=1e-9)
    np.testing.assert_allclose(p["times"], 2.8 + 0.4 * np.arange(1, 6))
    assert [list(q) for q in p["probabilities"]] == [[1.0], [1.0]]


def test_every_predictor_gives_probabilities_that_sum_to_one():
    goals = np.array([[4.0, 0.0], [5.0, 5.0], [0.0, 5.0]])
    for method in rhap.predictor_names():
        p = rhap.predict(straight_tracks(), method=method, horizon_steps=6, goals=goals)
        assert p["mean"].shape == (2, 6, 2), method
        assert np.isfinite(p["mean"]).all(), method
        for h, pr in zip(p["hypotheses"], p["probabilities"]):
            assert h.shape[1:] == (6, 2) and h.shape[0] == pr.shape[0]
            assert pr.sum() == pytest.approx(1.0)


def test_tracks_by_id_and_obstacles():
    occ = np.zeros((60, 60), bool)
    occ[:, 40:42] = True
    field = rhap.GridField2.from_occupancy(occ, voxel_size=0.1, outside="free")
    p = rhap.predict({7: straight_tracks()[0]}, method="rhap", horizon_steps=8, obstacles=field,
                     goals=np.array([[3.5, 5.0]]))
    assert p["ids"] == [7] and p["mean"].shape == (1, 8, 2)


def test_resample_track():
    t = np.array([0.0, 0.3, 0.9, 1.2])
    xy = np.column_stack([t, 2 * t])
    r = rhap.resample_track(t, xy, t_end_s=1.2, dt_s=0.4, count=4)
    np.testing.assert_allclose(r, [[0.0, 0.0], [0.4, 0.8], [0.8, 1.6], [1.2, 2.4]], atol=1e-12)
    with pytest.raises(rhap.Error):
        rhap.resample_track(t, xy, t_end_s=1.2, dt_s=0.4, count=10)


def test_prediction_errors():
    with pytest.raises(rhap.Error, match="unknown|allowed"):
        rhap.predict(straight_tracks(), method="oracle")
    with pytest.raises(rhap.Error, match=r"shape \(N, 2\)"):
        rhap.predict([np.zeros((3, 3))], method="cvm")


def test_atlas_evaluation(root):
    data = root / "data/atlas_synthetic/simulated_crossing.ndjson"
    cfg = root / "data/atlas_cfg/dataset_config_simulated_crossing.yaml"
    if not data.exists():
        pytest.skip("data/atlas_synthetic is missing")
    e = rhap.evaluate(str(data), ["cvm", "lvm", "sof"], config=str(cfg))
    cvm = e["methods"]["cvm"][0]
    assert cvm["horizon_steps"] == 12 and cvm["problems"] > 0
    assert 0 < cvm["ade_m"] < cvm["fde_m"]
    assert e["table"]["methods"][0]["method"] == "cvm"
    assert "cvm" in e["text"]
    # the point-obstacle data of ATLAS's unit tests, with its obstacles file
    pts = root / "data/atlas_synthetic/test_point_obstacles_test_point_obstacles.ndjson"
    e2 = rhap.evaluate(str(pts), ["cvm"], config=str(
        root / "data/atlas_cfg/dataset_config_test_point_obstacles.yaml"),
        obstacles=str(root / "data/atlas_synthetic/test_point_obstacles_obstacles.txt"))
    assert e2["methods"]["cvm"][0]["problems"] > 0
    with pytest.raises(rhap.Error):
        rhap.evaluate(str(root / "no-such-file.ndjson"), ["cvm"], frame_period_s=0.1)


def test_atlas_problems_reproduce_atlas_unit_tests(root):
    # data/atlas_synthetic/EXPECTED.md: ATLAS's CVM on test_traj scene 32 (observation 6,
    # prediction 3), compared to 2 decimals as ATLAS's own test does.
    data = root / "data/atlas_synthetic/test_traj_data_test_traj.ndjson"
    if not data.exists():
        pytest.skip("data/atlas_synthetic is missing")
    problems = rhap.problems(str(data), config=str(root / "data/atlas_cfg/dataset_config_test_traj.yaml"),
                             observation_steps=6, future_steps=3)
    scene = problems[32]
    assert scene["ids"] == [17, 18, 21] and scene["dt_s"] == pytest.approx(0.25)
    assert [t.shape for t in scene["tracks"]] == [(6, 2)] * 3
    assert [f.shape for f in scene["futures"]] == [(3, 2)] * 3
    p = rhap.predict(scene["tracks"], method="atlas-cvm", horizon_steps=3, dt_s=scene["dt_s"],
                     t_now_s=scene["t_now_s"])
    expected = np.array([[[6.25, 10.0], [6.00, 10.0], [5.75, 10.0]],
                         [[6.25, 8.0], [6.00, 8.0], [5.75, 8.0]],
                         [[3.56531754, 3.80870661], [3.47263509, 4.10541322],
                          [3.37995263, 4.40211984]]])
    assert np.abs(p["mean"] - expected).max() < 1.5e-2
