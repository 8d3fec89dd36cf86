"""ilosa.GaussianProcess against scikit-learn 1.2's GaussianProcessRegressor on the LASA shapes
in data/lasa/: LML, its gradient and the predictions (mean, std, cov) to 1e-8 relative at the
same theta, and after fitting from the same start an LML at least scikit-learn's."""
import numpy as np
import pytest
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import RBF, ConstantKernel, Matern, WhiteKernel

import ilosa
from conftest import SANITIZED, lasa_training_set

RTOL = 1e-8
SHAPES = ["Angle", "CShape", "GShape", "Sshape", "WShape"]
# Under the sanitizers (tests/python/CMakeLists.txt) two shapes exercise the same code paths in
# a third of the time; the release build checks all five.
CHECKED_SHAPES = ["Angle", "Sshape"] if SANITIZED else SHAPES


def kernels(kind, c, ls, noise, bounds):
    (c_lo, c_hi), (l_lo, l_hi), (n_lo, n_hi) = bounds
    base = (RBF(ls, (l_lo, l_hi)) if kind == "rbf" else Matern(ls, (l_lo, l_hi), nu=1.5))
    theirs = ConstantKernel(c, (c_lo, c_hi)) * base + WhiteKernel(noise, (n_lo, n_hi))
    ours = (f"const(value={c!r},bounds=[{c_lo!r},{c_hi!r}])*{kind}(ard,length_scale=[{ls[0]!r},"
            f"{ls[1]!r}],bounds=[{l_lo!r},{l_hi!r}])+white(noise={noise!r},bounds=[{n_lo!r},{n_hi!r}])")
    return ours, theirs


WIDE = ((1e-6, 10.0), (1e-3, 10.0), (1e-8, 1.0))


def test_lml_gradient_and_predictions_at_the_same_theta():
    for shape in CHECKED_SHAPES:
        X, Y = lasa_training_set(shape)
        for kind, ls in (("matern32", [0.01, 0.02]), ("rbf", [0.015, 0.01])):
            ours_spec, theirs_kernel = kernels(kind, 1e-3, ls, 1e-6, WIDE)
            theirs = GaussianProcessRegressor(theirs_kernel, alpha=1e-10, optimizer=None).fit(X, Y)
            ours = ilosa.GaussianProcess(ours_spec, alpha=1e-10).fit(X, Y, optimizer=None)
            np.testing.assert_allclose(ours.kernel_.theta, theirs.kernel_.theta, rtol=1e-15)
            their_lml, their_gradient = theirs.log_marginal_likelihood(theirs.kernel_.theta, True)
            lml, gradient = ours.log_marginal_likelihood(eval_gradient=True)
            assert lml == pytest.approx(their_lml, rel=RTOL), (shape, kind)
            assert ours.log_marginal_likelihood_value_ == pytest.approx(
                theirs.log_marginal_likelihood_value_, rel=RTOL)
            np.testing.assert_allclose(gradient, their_gradient, rtol=RTOL,
                                       atol=RTOL * np.abs(their_gradient).max())
            # At another theta, through log_marginal_likelihood(theta).
            theta = theirs.kernel_.theta + 0.3
            their_lml, their_gradient = theirs.log_marginal_likelihood(theta, True)
            lml, gradient = ours.log_marginal_likelihood(theta, eval_gradient=True)
            assert lml == pytest.approx(their_lml, rel=RTOL)
            np.testing.assert_allclose(gradient, their_gradient, rtol=RTOL,
                                       atol=RTOL * np.abs(their_gradient).max())

            X_star = np.vstack([X[::7] + 0.003, X[::11] - 0.01])
            their_mean, their_std = theirs.predict(X_star, return_std=True)
            mean, std = ours.predict(X_star, return_std=True)
            scale = np.abs(their_mean).max()
            np.testing.assert_allclose(mean, their_mean, rtol=RTOL, atol=RTOL * scale)
            np.testing.assert_allclose(std, their_std, rtol=RTOL)
            _, their_cov = theirs.predict(X_star[:20], return_cov=True)
            _, cov = ours.predict(X_star[:20], return_cov=True)
            assert cov.shape == their_cov.shape
            np.testing.assert_allclose(cov, their_cov, rtol=RTOL, atol=RTOL * np.abs(their_cov).max())


def test_one_output_shapes_match_sklearn():
    X, Y = lasa_training_set("Angle")
    y = Y[:, 0]
    ours_spec, theirs_kernel = kernels("rbf", 1e-3, [0.015, 0.01], 1e-6, WIDE)
    theirs = GaussianProcessRegressor(theirs_kernel, alpha=1e-10, optimizer=None).fit(X, y)
    ours = ilosa.GaussianProcess(ours_spec).fit(X, y, optimizer=None)
    X_star = X[::5] + 0.001
    for kwargs in ({}, {"return_std": True}, {"return_cov": True}):
        a, b = ours.predict(X_star, **kwargs), theirs.predict(X_star, **kwargs)
        for mine, yours in zip(a if kwargs else [a], b if kwargs else [b]):
            assert mine.shape == yours.shape
            np.testing.assert_allclose(mine, yours, rtol=RTOL, atol=RTOL * np.abs(yours).max())
    mean, variance, gradient = ours.predict_point(X_star[0])
    assert isinstance(mean, float) and gradient.shape == (2,)
    assert mean == pytest.approx(theirs.predict(X_star[:1])[0], rel=RTOL)
    assert variance == pytest.approx(theirs.predict(X_star[:1], return_std=True)[1][0] ** 2, rel=RTOL)


@pytest.mark.parametrize("shape,optimizer", [(s, "nlopt-lbfgs") for s in CHECKED_SHAPES]
                         + [("Angle", "ceres-lbfgs")])
def test_fitted_lml_is_at_least_sklearns(shape, optimizer):
    X, Y = lasa_training_set(shape)
    # ILoSA's reference kernel, start and bounds, as tests/gp/make_sklearn_fixtures.py.
    ours_spec, theirs_kernel = kernels("rbf", 0.01, [0.1, 0.1], 2.5e-4,
                                       ((5e-4, 0.04), (0.025, 0.2), (1e-4, 5e-4)))
    restarts = 3
    theirs = GaussianProcessRegressor(theirs_kernel, alpha=1e-10, n_restarts_optimizer=restarts,
                                      random_state=0).fit(X, Y)
    ours = ilosa.GaussianProcess(ours_spec).fit(X, Y, optimizer=optimizer, restarts=restarts, seed=0)
    their_lml = theirs.log_marginal_likelihood_value_
    assert ours.log_marginal_likelihood_value_ >= their_lml - 1e-9 * abs(their_lml), (
        ours.kernel_, theirs.kernel_)
    assert ours.training_["status"] != "failure"
