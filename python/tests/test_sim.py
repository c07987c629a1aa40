# rhap.sim: one episode with its metrics and frames, reproducible from its seed.
import math

import numpy as np
import pytest

import rhap


def test_one_episode():
    assert "change_of_places" in rhap.scenario_names()
    r = rhap.sim("change_of_places", method="cvm", seed=0)
    m = r["metrics"]
    assert r["scenario"] == "change_of_places" and r["method"] == "cvm" and r["seed"] == 0
    for key in ("collisions", "forced_yields", "goal_reached", "time_to_goal_s", "path_length_m",
                "min_person_clearance_m", "cycles"):
        assert key in m
    assert m["goal_reached"] and m["path_length_m"] > 0
    assert isinstance(m["time_to_goal_s"], float) and math.isfinite(m["time_to_goal_s"])
    f = r["frames"]
    assert len(f) > 10 and r["frame_q"].shape == (len(f), 8) and r["frame_times"].shape == (len(f),)
    assert f[0]["spheres"].shape[1] == 3 and f[0]["people"].shape[1] == 2
    assert any(len(fr["people"]) > 0 for fr in f)
    # the same seed gives the same run
    again = rhap.sim("change_of_places", method="cvm", seed=0, record=False)
    assert again["frames"] == []
    for key in ("collisions", "forced_yields", "path_length_m", "time_to_goal_s", "replans"):
        assert again["metrics"][key] == m[key]


def test_sim_errors():
    with pytest.raises(rhap.Error, match="no-such-scenario"):
        rhap.sim("no-such-scenario")
    with pytest.raises(rhap.Error, match="oracle|none|cvm"):
        rhap.sim("change_of_places", method="psychic")
