"""pmvs.moments and pmvs.features against `pmvs moments` (the CLI's JSON) on the same image."""
import numpy as np
import pytest

from conftest import blob_image, cli_json, write_pgm

K = dict(fx=150.0, fy=140.0, cx=59.5, cy=44.5)


def close(a, b, rel):
    return abs(a - b) <= rel * max(abs(a), abs(b), 1e-300)


@pytest.mark.parametrize("order", [3, 5])
def test_moments_equal_the_cli_on_an_8bit_image(pmvs, tmp_path, order):
    img = blob_image()
    write_pgm(tmp_path / "img.pgm", img)
    want = cli_json("moments", tmp_path / "img.pgm", "--fx", K["fx"], "--fy", K["fy"], "--cx",
                    K["cx"], "--cy", K["cy"], "--order", order)["moments"]
    got = pmvs.moments(img, pmvs.Intrinsics(**K), order=order)
    assert sorted(got) == sorted(want)
    for key in want:  # the CLI reads the file as floats, the module takes the 8-bit kernel
        assert close(got[key], want[key], 1e-12), (key, got[key], want[key])


def test_float_images_in_unit_range_give_the_same_moments(pmvs):
    img = blob_image()
    m8 = pmvs.moments(img, **K, order=4)
    for dtype in (np.float32, np.float64):
        mf = pmvs.moments(img.astype(dtype) / 255, **K, order=4)
        for key in m8:
            assert close(mf[key], m8[key], 1e-6), (dtype, key)


def test_a_non_contiguous_array_gives_the_moments_of_the_same_pixels(pmvs):
    img = blob_image()
    fortran = np.asfortranarray(img)  # copied by the module; the C-contiguous one is read in place
    assert not fortran.flags.c_contiguous
    a = pmvs.moments(img, **K, order=5)
    b = pmvs.moments(fortran, **K, order=5)
    assert a == b
    strided = np.zeros((img.shape[0], 2 * img.shape[1]), np.uint8)
    strided[:, ::2] = img
    assert pmvs.moments(strided[:, ::2], **K, order=5) == a


def test_features_and_interaction_equal_the_cli(pmvs, tmp_path):
    img, des = blob_image(seed=3), blob_image(seed=4)
    write_pgm(tmp_path / "img.pgm", img)
    write_pgm(tmp_path / "des.pgm", des)
    k = pmvs.Intrinsics(**K)
    base = ["moments", tmp_path / "img.pgm", "--fx", K["fx"], "--fy", K["fy"], "--cx", K["cx"],
            "--cy", K["cy"]]
    cases = [
        ([], {}),
        (["--zstar", 0.8], dict(zstar=0.8)),
        (["--desired", tmp_path / "des.pgm", "--zstar", 0.8, "--plane", 0.1, -0.2, 1.3],
         dict(desired=des, zstar=0.8, plane=(0.1, -0.2, 1.3))),
    ]
    for args, kwargs in cases:
        want = cli_json(*base, *args)
        s, L, names = pmvs.features(img, k, **kwargs)
        assert names == want["interaction_rows"] == ["xn", "yn", "an", "sx", "sy", "alpha"]
        assert s.shape == (6,) and L.shape == (6, 6)
        for i, n in enumerate(names):
            assert close(s[i], want["features"][n], 1e-10), (args, n)
            for j in range(6):
                assert abs(L[i, j] - want["interaction"][i][j]) <= 1e-9 * (1 + abs(L[i, j])), (n, j)


def test_feature_defaults(pmvs):
    img, des = blob_image(seed=3), blob_image(seed=4)
    k = pmvs.Intrinsics(**K)
    # zstar defaults to 1/plane.C; plane to (0, 0, 1/zstar)
    a = pmvs.features(img, k, plane=(0, 0, 1.25))
    b = pmvs.features(img, k, zstar=0.8)
    np.testing.assert_allclose(a[0], b[0], rtol=1e-14)
    np.testing.assert_allclose(a[1], b[1], rtol=1e-14, atol=1e-14)
    # an = zstar sqrt(a*/a): with the desired image's area, or with its m00 given as a number
    m_img = pmvs.moments(img, **K)["00"]
    m_des = pmvs.moments(des, **K)["00"]
    s, _, names = pmvs.features(img, k, desired=des, zstar=0.8)
    assert close(s[names.index("an")], 0.8 * np.sqrt(m_des / m_img), 1e-12)
    s2, _, _ = pmvs.features(img, k, desired=m_des, zstar=0.8)
    np.testing.assert_array_equal(s, s2)
    # a subset, in the order asked
    s3, L3, n3 = pmvs.features(img, k, names=["alpha", "xn"])
    assert n3 == ["alpha", "xn"] and L3.shape == (2, 6)
    assert s3[1] == pmvs.features(img, k)[0][0]


def test_luminance_is_the_intensities_and_eq13_with_the_analytic_gradient(pmvs):
    # A smooth Gaussian, whose gradient is known in closed form: L_I = -(I_x L_x + I_y L_y)
    # (eq. 12-13) with I_x = fx dI/du, 1/Z = A x + B y + C.
    h, w, sig = 90, 120, 14.0
    v, u = np.mgrid[0:h, 0:w].astype(float)
    du, dv = u - 61.0, v - 42.0
    img = 0.8 * np.exp(-(du ** 2 + dv ** 2) / (2 * sig ** 2))
    k = pmvs.Intrinsics(**K)
    plane = (0.1, -0.2, 1.25)
    s, L = pmvs.luminance(img, k, plane, border=10)
    inner = (slice(10, h - 10), slice(10, w - 10))
    np.testing.assert_allclose(s, img[inner].ravel(), rtol=1e-6, atol=1e-7)
    Iu, Iv = -du / sig ** 2 * img, -dv / sig ** 2 * img
    Ix, Iy = (K["fx"] * Iu)[inner].ravel(), (K["fy"] * Iv)[inner].ravel()
    x, y = ((u - K["cx"]) / K["fx"])[inner].ravel(), ((v - K["cy"]) / K["fy"])[inner].ravel()
    iz = plane[0] * x + plane[1] * y + plane[2]
    Lx = np.stack([-iz, 0 * x, x * iz, x * y, -(1 + x * x), y], 1)
    Ly = np.stack([0 * x, -iz, y * iz, 1 + y * y, -x * y, -x], 1)
    want = -(Ix[:, None] * Lx + Iy[:, None] * Ly)
    assert L.shape == want.shape
    np.testing.assert_allclose(L, want, atol=0.01 * np.abs(want).max())
