"""cv::epf from Python: shapes and dtypes, filter behaviour on analytic cases, the Algorithm, bad input."""
import numpy as np
import pytest

from backend import BACKEND, error, module

epf = module("epf")


def noisy_flat(sigma, shape=(64, 64), level=128.0, seed=1):
    rng = np.random.default_rng(seed)
    return np.clip(level + rng.normal(0.0, sigma, shape), 0, 255).astype(np.uint8)


def test_shape_and_dtype_follow_the_input():
    for img in (noisy_flat(5), noisy_flat(5, (40, 50, 3)), noisy_flat(5).astype(np.float32)):
        out = epf.edgePreservingFilter(img, 9, 20)
        assert out.shape == img.shape and out.dtype == img.dtype


def test_constant_image_is_unchanged():
    img = np.full((32, 48, 3), 77, np.uint8)
    assert np.array_equal(epf.edgePreservingFilter(img, 9, 20), img)


def test_zero_threshold_changes_nothing():
    img = noisy_flat(10)
    assert np.array_equal(epf.edgePreservingFilter(img, 9, 0), img)


def test_gaussian_noise_is_reduced_and_a_step_edge_kept():
    rng = np.random.default_rng(7)
    clean = np.zeros((64, 64), np.float32)
    clean[:, 32:] = 200.0
    noisy = clean + rng.normal(0.0, 5.0, clean.shape).astype(np.float32)
    out = epf.edgePreservingFilter(noisy, 9, 20)
    err_in = np.abs(noisy - clean)[:, 4:60].mean()
    err_out = np.abs(out - clean)[:, 4:60].mean()
    assert err_out < 0.6 * err_in
    # the edge stays sharp: the columns next to it keep their sides' levels
    assert out[:, 30].mean() < 20 and out[:, 33].mean() > 180


def test_strided_view_gives_the_same_result_as_a_copy():
    big = noisy_flat(8, (80, 120, 3))
    view = big[::2, 10:110:2, :]
    assert not view.flags.c_contiguous
    assert np.array_equal(epf.edgePreservingFilter(view, 5, 20),
                          epf.edgePreservingFilter(np.ascontiguousarray(view), 5, 20))
    assert np.array_equal(big, noisy_flat(8, (80, 120, 3)))  # input untouched


def test_params_overload_and_thesis_mode():
    img = noisy_flat(6)
    p = epf.EdgePreservingParams()
    assert p.mode == epf.EPF_MODE_DEFAULT and p.threshold == 20.0 and list(p.windowSize) == [9]
    assert np.array_equal(epf.edgePreservingFilter(img, p), epf.edgePreservingFilter(img, 9, 20))
    p.mode = epf.EPF_MODE_THESIS
    p.windowSize = [5]
    out = epf.edgePreservingFilter(img, p)
    assert out.shape == img.shape and float(np.std(out)) < float(np.std(img))


def test_algorithm_matches_the_function_and_keeps_buffers():
    img = noisy_flat(6, (48, 64, 3))
    p = epf.EdgePreservingParams()
    p.windowSize = [7]
    f = epf.createEdgePreservingFilter(p)
    assert list(f.getParams().windowSize) == [7]
    assert np.array_equal(f.apply(img), epf.edgePreservingFilter(img, p))
    assert f.bufferBytes() > 0


def test_one_dimensional_signal():
    rng = np.random.default_rng(3)
    clean = np.where(np.arange(400) < 200, 0.0, 10.0)
    noisy = clean + rng.normal(0.0, 0.5, clean.shape)
    out = np.asarray(epf.edgePreservingFilter1D(noisy, 15, 2.0)).ravel()
    assert out.size == noisy.size
    assert np.abs(out - clean).mean() < 0.6 * np.abs(noisy - clean).mean()


@pytest.mark.parametrize("call, words", [
    (lambda: epf.edgePreservingFilter(np.zeros((16, 16), np.uint8), 4, 20), ["4"]),
    (lambda: epf.edgePreservingFilter(np.zeros((16, 16), np.uint8), 9, -5), ["-5"]),  # -1 is EPF_THRESHOLD_AUTO
    (lambda: epf.edgePreservingFilter(np.full((16, 16), np.nan, np.float32), 9, 20), ["src", "NaN"]),
])
def test_bad_input_raises_with_the_cpp_message(call, words):
    with pytest.raises(error) as e:
        call()
    for w in words:
        assert w in str(e.value)


@pytest.mark.skipif(BACKEND != "robovision", reason="dtype and empty-array checks of the standalone package")
def test_standalone_rejects_unsupported_arrays():
    with pytest.raises(error, match="unsupported dtype"):
        epf.edgePreservingFilter(np.zeros((8, 8), np.complex64), 3, 20)
    with pytest.raises(error, match="empty"):
        epf.edgePreservingFilter(np.zeros((0, 8), np.uint8), 3, 20)


@pytest.mark.skipif(BACKEND != "robovision", reason="output ownership of the standalone package")
def test_standalone_output_shares_the_cpp_buffer():
    out = epf.edgePreservingFilter(noisy_flat(5), 9, 20)
    assert not out.flags.owndata  # a view of the cv::Mat's buffer, no copy
    out[0, 0] = 1  # writable


@pytest.mark.skipif(BACKEND != "robovision", reason="the standalone package next to Debian's python3-opencv")
def test_standalone_next_to_debian_cv2():
    cv2 = pytest.importorskip("cv2", reason="python3-opencv is not installed")
    from backend import data_path
    img = cv2.imread(data_path("epf/images/fruits.jpg"))
    assert img is not None
    out = epf.edgePreservingFilter(img, 9, 20)
    assert out.shape == img.shape and cv2.PSNR(img, out) > 25  # smoothed, not replaced
