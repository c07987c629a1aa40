# rhap.edt against scipy, signed fields and their gradients, composite fields, zero-copy arrays
# and rhap.Error.
import numpy as np
import pytest

import rhap

ndimage = pytest.importorskip("scipy.ndimage")


def random_occupancy(shape, p, seed):
    return np.random.default_rng(seed).random(shape) < p


@pytest.mark.parametrize("shape", [(1, 1), (7, 1), (31, 47), (12, 9, 17), (1, 5, 6)])
@pytest.mark.parametrize("dtype", [bool, np.uint8, np.int32, np.float64])
def test_edt_equals_scipy(shape, dtype):
    occ = random_occupancy(shape, 0.1, len(shape)).astype(dtype)
    occ.flat[0] = 1  # at least one occupied voxel
    d = rhap.edt(occ)
    assert d.dtype == np.float64 and d.shape == occ.shape
    np.testing.assert_array_equal(d, ndimage.distance_transform_edt(occ == 0))


def test_edt_voxel_sizes_as_scipy_sampling():
    occ = random_occupancy((10, 14, 9), 0.05, 3)
    occ[0, 0, 0] = True
    sampling = (0.5, 0.1, 0.2)  # per array axis, as scipy's
    np.testing.assert_allclose(rhap.edt(occ, voxel_size=sampling),
                               ndimage.distance_transform_edt(occ == 0, sampling=sampling),
                               rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(rhap.edt(occ, voxel_size=0.25),
                               ndimage.distance_transform_edt(occ == 0, sampling=0.25), rtol=1e-7)


def test_edt_without_obstacles_is_inf():
    assert np.isinf(rhap.edt(np.zeros((4, 5), bool))).all()


def test_signed_edt():
    occ = random_occupancy((40, 30), 0.2, 7)
    sdf = rhap.edt(occ, signed=True)
    assert sdf.dtype == np.float32  # the library's own buffer, handed over without a copy
    expected = ndimage.distance_transform_edt(occ == 0) - ndimage.distance_transform_edt(occ != 0)
    np.testing.assert_allclose(sdf, expected, rtol=1e-6)


def test_outputs_own_their_memory_without_copies():
    occ = random_occupancy((20, 20), 0.1, 1)
    d = rhap.edt(occ)
    assert not d.flags.owndata and d.base is not None  # a view of the grid rhap computed
    f = rhap.signed_field(occ, voxel_size=0.1)
    v = f.values
    assert v.base is f and not v.flags.writeable  # a read-only view of the field's memory
    assert np.shares_memory(v, f.values)
    del f
    assert np.isfinite(v).all()  # the view keeps the field alive


def test_signed_field_queries_and_gradients():
    occ = np.zeros((40, 60), bool)
    occ[10:20, 20:30] = True  # y 1.0 … 1.9 m, x 2.0 … 2.9 m
    f = rhap.signed_field(occ, voxel_size=0.1, origin=(0.0, 0.0))
    assert isinstance(f, rhap.GridField2) and f.ndim == 2
    d, g = f.distance([1.0, 1.0])
    assert d == pytest.approx(1.0, abs=1e-6)
    np.testing.assert_allclose(g, [-1.0, 0.0], atol=1e-6)
    # at voxel centres the query returns the stored values
    np.testing.assert_allclose(f.distance(np.array([[0.0, 0.0], [5.9, 3.9]]))[0],
                               [f.values[0, 0], f.values[39, 59]], rtol=1e-7)
    # gradients against central differences, away from the kinks
    pts = np.array([[0.73, 0.41], [4.37, 3.12], [2.46, 0.33], [1.21, 2.77]])
    d, g = f.distance(pts)
    h = 1e-5
    for k in range(2):
        e = np.zeros(2)
        e[k] = h
        num = (f.distance(pts + e)[0] - f.distance(pts - e)[0]) / (2 * h)
        np.testing.assert_allclose(g[:, k], num, atol=1e-3)
    # a field from stored values answers the same
    f2 = rhap.GridField2(f.values, voxel_size=0.1)
    np.testing.assert_array_equal(f2.distance(pts)[0], d)


def test_field_3d_and_outside():
    occ = np.zeros((10, 20, 20), np.uint8)
    occ[:5, 8:12, 8:12] = 1
    repel = rhap.GridField3.from_occupancy(occ, voxel_size=0.1)
    free = rhap.GridField3.from_occupancy(occ, voxel_size=0.1, outside="free")
    p = [-1.0, 1.0, 0.2]  # 1 m beyond the map's edge
    assert free.distance(p)[0] > repel.distance(p)[0]
    with pytest.raises(rhap.Error, match="outside"):
        rhap.GridField3.from_occupancy(occ, outside="maybe")


def test_composite_lazy_and_materialised():
    occ = np.zeros((20, 40, 40), np.uint8)
    occ[:10, 15:25, 15:25] = 1
    static = rhap.GridField3.from_occupancy(occ, voxel_size=0.1)
    person = [np.array([[0.5, 0.5], [1.0, 0.5], [1.5, 0.5]])]
    lazy = rhap.CompositeField(static, person, dt_s=0.5, num_steps=4)
    mat = rhap.CompositeField(static, person, dt_s=0.5, num_steps=4, kind="materialised")
    pts = np.array([[0.5, 0.5, 1.0], [1.5, 0.5, 1.0], [0.5, 3.5, 1.0]])
    for t in (0.0, 0.5, 1.0):
        dl, gl = lazy.distance(pts, t)
        dm, _ = mat.distance(pts, t)
        near = dl <= 1.0  # materialised fields are exact within truncation_m
        np.testing.assert_allclose(dm[near], dl[near], atol=1e-5)
        assert (dl <= static.distance(pts)[0] + 1e-9).all()
    d0, _ = lazy.distance([0.5, 0.5, 1.0], 0.0)
    assert d0 == pytest.approx(-0.3)  # at the person's axis: minus the radius
    assert mat.step_values(1).shape == occ.shape
    with pytest.raises(rhap.Error):
        lazy.step_values(0)


def test_errors_carry_the_library_message():
    assert issubclass(rhap.Error, ValueError)
    with pytest.raises(rhap.Error, match="rank 1; rhap.edt takes 2-D or 3-D arrays"):
        rhap.edt(np.zeros(5))
    f = rhap.signed_field(np.ones((3, 3)))
    with pytest.raises(ValueError):
        f.distance([np.nan, 0.0])
    with pytest.raises(rhap.Error, match="voxel"):
        rhap.edt(np.zeros((3, 3)), voxel_size=-1.0)
