"""ilosa.GaussianProcess beyond scikit-learn's reference: the control step, append, the sparse
and compact regressors, the GIL during fit, and bad input as ValueError naming the field."""
import numpy as np
import pytest

import ilosa
from conftest import lasa_training_set, run_without_the_gil


def fitted(regressor="exact", kernel="const*matern32(ard)+white", **kwargs):
    X, Y = lasa_training_set("Angle")
    gp = ilosa.GaussianProcess(kernel, regressor=regressor, **kwargs)
    return gp.fit(X, Y, restarts=1, seed=3), X, Y


def assert_gradient_matches_central_differences(gp, theta, gradient, h=1e-5):
    for i in range(len(theta)):
        e = np.zeros(len(theta))
        e[i] = h
        numeric = (gp.log_marginal_likelihood(theta + e) - gp.log_marginal_likelihood(theta - e)) / (2 * h)
        assert gradient[i] == pytest.approx(numeric, rel=1e-5, abs=1e-6 * np.abs(gradient).max()), i


def test_lml_gradient_matches_central_differences():
    gp, _, _ = fitted()
    theta = gp.kernel_.theta + 0.2
    _, gradient = gp.log_marginal_likelihood(theta, eval_gradient=True)
    assert_gradient_matches_central_differences(gp, theta, gradient)


def test_predict_point_is_predict_at_one_point():
    gp, X, _ = fitted()
    x = X[10] + np.array([0.002, -0.001])
    mean, variance, gradient = gp.predict_point(x)
    batch_mean, batch_std = gp.predict(x[None, :], return_std=True)
    np.testing.assert_allclose(mean, batch_mean[0], rtol=1e-10, atol=1e-14)
    assert variance == pytest.approx(batch_std[0, 0] ** 2, rel=1e-9)
    h = 1e-7
    for d in range(2):
        e = np.zeros(2)
        e[d] = h
        numeric = (gp.predict_point(x + e)[1] - gp.predict_point(x - e)[1]) / (2 * h)
        assert gradient[d] == pytest.approx(numeric, rel=1e-5, abs=1e-9 * abs(variance))
    # Any float64 1-D layout and lists give the same answer.
    np.testing.assert_allclose(gp.predict_point(list(x))[0], mean)
    np.testing.assert_allclose(gp.predict_point(np.array([x, x])[:, ::1][0])[0], mean)


def test_fortran_and_c_ordered_inputs_agree():
    X, Y = lasa_training_set("Sshape")
    a = ilosa.GaussianProcess("const*rbf(ard)+white").fit(np.asfortranarray(X), np.asfortranarray(Y),
                                                           optimizer=None)
    b = ilosa.GaussianProcess("const*rbf(ard)+white").fit(np.ascontiguousarray(X), Y.tolist(),
                                                           optimizer=None)
    assert a.log_marginal_likelihood() == b.log_marginal_likelihood()
    X_star = X[::9] + 1e-3
    np.testing.assert_array_equal(a.predict(np.asfortranarray(X_star)), b.predict(X_star))
    np.testing.assert_array_equal(a.predict(X_star.astype(np.float32)),
                                  b.predict(X_star.astype(np.float32).astype(np.float64)))


def test_append_equals_refitting_with_the_sample():
    gp, X, Y = fitted()
    x, y = np.array([-0.01, 0.002]), np.array([0.003, -0.001])
    gp.append(x, y)
    refit = ilosa.GaussianProcess(gp.kernel_).fit(np.vstack([X, x]), np.vstack([Y, y]), optimizer=None)
    X_star = X[::13] + 5e-4
    np.testing.assert_allclose(gp.predict(X_star), refit.predict(X_star), rtol=1e-7, atol=1e-12)
    assert gp.X_train_.shape == (len(X) + 1, 2)


@pytest.mark.parametrize("regressor", ["sparse-vfe", "sparse-fitc"])
def test_sparse_regressors_train_their_objective(regressor):
    # ILoSA's kernel and bounds: with the default wide bounds the optimum sits at the noise's
    # lower bound with length scales far beyond the data, where K_uu needs the jitter ladder and
    # the bound stops being smooth in theta.
    gp, X, Y = fitted(regressor, kernel="ilosa", inducing=40)
    assert gp.inducing_inputs_.shape == (40, 2)
    assert gp.log_marginal_likelihood(gp.kernel_.theta) == pytest.approx(
        gp.log_marginal_likelihood_value_, rel=1e-10)
    theta = gp.kernel_.theta - 0.3
    _, gradient = gp.log_marginal_likelihood(theta, eval_gradient=True)
    assert_gradient_matches_central_differences(gp, theta, gradient)
    mean = gp.predict(X[::10])
    assert np.sqrt(np.mean((mean - Y[::10]) ** 2)) < 0.5 * np.sqrt(np.mean(Y ** 2))


def test_compact_regressor_with_a_compact_kernel():
    X, Y = lasa_training_set("Angle")
    gp = ilosa.GaussianProcess("const*wendland(length_scale=0.05)+white(noise=1e-5)", regressor="compact")
    gp.fit(X, Y, optimizer=None)
    exact = ilosa.GaussianProcess(gp.kernel_).fit(X, Y, optimizer=None)
    np.testing.assert_allclose(gp.predict(X[::7]), exact.predict(X[::7]), rtol=1e-6, atol=1e-9)
    with pytest.raises(ValueError, match="return_cov"):
        gp.predict(X[:3], return_cov=True)


def test_fit_releases_the_gil():
    X, Y = lasa_training_set("Angle", demos=(0, 1, 2, 3))
    gp = ilosa.GaussianProcess("ilosa")
    # Enough restarts that the fit lasts a while (about 0.2 s of CPU time; 4 restarts took 45 ms,
    # too short to tell on a loaded machine).
    run_without_the_gil(lambda: gp.fit(X, Y, restarts=80, seed=1), "fitting")
    assert gp.training_["optimized"]


def test_bad_input_is_a_value_error_naming_the_field():
    X, Y = lasa_training_set("Angle")
    with pytest.raises(ValueError, match="regressor"):
        ilosa.GaussianProcess("ilosa", regressor="nosuch")
    with pytest.raises(ValueError, match="inducing: must be >= 1, got 0"):
        ilosa.GaussianProcess("ilosa", inducing=0)
    with pytest.raises(ValueError, match="kernel: expected a spec string"):
        ilosa.GaussianProcess(42)
    gp = ilosa.GaussianProcess("ilosa")
    with pytest.raises(ValueError, match="not fitted"):
        gp.predict(X)
    with pytest.raises(ValueError, match="X: expected a 2-D array"):
        gp.fit(X[:, 0], Y)
    with pytest.raises(ValueError, match="y: has 5 samples, X has"):
        gp.fit(X, Y[:5])
    with pytest.raises(ValueError, match="optimizer"):
        gp.fit(X, Y, optimizer="nosuch")
    bad = X.copy()
    bad[3, 1] = np.nan
    with pytest.raises(ValueError, match=r"input \(3, 1\) is nan"):
        gp.fit(bad, Y, optimizer=None)
    with pytest.raises(ValueError, match="X: expected a numeric array"):
        gp.fit("not an array", Y)
    gp.fit(X, Y, optimizer=None)
    with pytest.raises(ValueError, match="x: expected 2 entries, got 3"):
        gp.predict_point([0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="X: has 3 columns, the GP was fitted on 2"):
        gp.predict(np.zeros((4, 3)))
    with pytest.raises(ValueError, match="theta: expected"):
        gp.log_marginal_likelihood([0.0])
    with pytest.raises(ValueError, match="y: expected 2 entries, got 1"):
        gp.append([0.0, 0.0], [1.0])
    with pytest.raises(ValueError, match="return_std, return_cov"):
        gp.predict(X, return_std=True, return_cov=True)


def test_float64_fortran_arrays_are_read_in_place():
    X, _ = lasa_training_set("Angle")
    assert ilosa._ilosa._maps_in_place(np.asfortranarray(X))
    assert ilosa._ilosa._maps_in_place(np.ascontiguousarray(X[:, 0]))
    assert ilosa._ilosa._maps_in_place(np.ascontiguousarray(X[:, :1]))  # one column: both orders
    # The core stores column-major matrices: C order, other dtypes and strided views are copied.
    assert not ilosa._ilosa._maps_in_place(np.ascontiguousarray(X))
    assert not ilosa._ilosa._maps_in_place(np.asfortranarray(X, dtype=np.float32))
    assert not ilosa._ilosa._maps_in_place(np.asfortranarray(X)[::2])
