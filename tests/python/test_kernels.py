"""ilosa.kernels: spec strings, K(A, B) against scikit-learn, theta- and input-gradients against
central differences, names and bounds, errors."""
import copy
import pickle

import numpy as np
import pytest
from sklearn.gaussian_process.kernels import RBF, ConstantKernel, Matern, WhiteKernel

import ilosa
from conftest import lasa_training_set


def test_parse_presets_and_round_trip():
    assert "ilosa" in ilosa.kernels.presets()
    assert "rbf" in ilosa.kernels.names()
    kernel = ilosa.kernels.parse("ilosa")
    assert ilosa.kernels.parse(kernel.spec).spec == kernel.spec
    assert ilosa.kernels.preset_spec("ilosa").startswith("const(")
    assert pickle.loads(pickle.dumps(kernel)).spec == kernel.spec
    assert copy.deepcopy(kernel).spec == kernel.spec
    names = [p["name"] for p in kernel.hyperparameters]
    assert names == kernel.names and kernel.n_dims == len(names)


def test_bad_spec_is_a_value_error_naming_the_kernel():
    with pytest.raises(ValueError, match="nosuchkernel"):
        ilosa.kernels.parse("const*nosuchkernel")


def test_gram_and_cross_agree_with_sklearn():
    X, _ = lasa_training_set("Angle")
    A, B = X[:40], X[40:70]
    ours = ilosa.kernels.parse(
        "const(value=0.002)*matern32(ard,length_scale=[0.01,0.03])+white(noise=1e-5)")
    theirs = (ConstantKernel(0.002) * Matern(length_scale=[0.01, 0.03], nu=1.5)
              + WhiteKernel(1e-5))
    np.testing.assert_allclose(ours(A), theirs(A), rtol=1e-12, atol=1e-18)
    np.testing.assert_allclose(ours(A, B), theirs(A, B), rtol=1e-12, atol=1e-18)
    np.testing.assert_allclose(ours.diag(A), theirs.diag(A), rtol=1e-12)
    np.testing.assert_allclose(ours.theta, theirs.theta, rtol=1e-14)
    K, dK = ours(A, eval_gradient=True)
    _, their_dK = theirs(A, eval_gradient=True)
    np.testing.assert_allclose(dK, their_dK, rtol=1e-10, atol=1e-16)


def test_theta_gradient_matches_central_differences():
    X, _ = lasa_training_set("Sshape")
    X = X[:25]
    kernel = ilosa.kernels.parse("const(value=0.5)*rbf(ard,length_scale=[0.02,0.05])+white(noise=1e-3)")
    K, dK = kernel(X, eval_gradient=True)
    theta = kernel.theta
    h = 1e-6
    for i in range(len(theta)):
        plus, minus = theta.copy(), theta.copy()
        plus[i] += h
        minus[i] -= h
        kernel.theta = plus
        K_plus = kernel(X)
        kernel.theta = minus
        K_minus = kernel(X)
        np.testing.assert_allclose(dK[:, :, i], (K_plus - K_minus) / (2 * h), rtol=1e-6, atol=1e-10)
    kernel.theta = theta
    np.testing.assert_allclose(kernel(X), K)


def test_input_gradient_matches_central_differences():
    X, _ = lasa_training_set("Angle")
    X = X[:30]
    kernel = ilosa.kernels.parse("const(value=0.5)*rbf(ard,length_scale=[0.02,0.05])+white(noise=1e-3)")
    x = X[3] + np.array([0.004, -0.002])
    k, dk_dx = kernel.gradient_x(x, X)
    np.testing.assert_allclose(k, kernel(x[None, :], X)[0], rtol=1e-13)
    h = 1e-7
    for d in range(2):
        e = np.zeros(2)
        e[d] = h
        numeric = (kernel(x[None, :] + e, X)[0] - kernel(x[None, :] - e, X)[0]) / (2 * h)
        np.testing.assert_allclose(dk_dx[:, d], numeric, rtol=1e-6, atol=1e-9)


def test_bounds_and_errors_name_the_field():
    kernel = ilosa.kernels.parse("const*rbf(ard)+white")
    kernel.bind_input_dimension(3)
    assert kernel.bounds.shape == (kernel.n_dims, 2)
    assert kernel.set_bounds("rbf.length_scale", 0.01, 1.0) == 3
    np.testing.assert_allclose(kernel.bounds[1:4], np.log([[0.01, 1.0]] * 3))
    with pytest.raises(ValueError, match="no parameter group 'rbf.nosuch'"):
        kernel.set_bounds("rbf.nosuch", 0.1, 1.0)
    with pytest.raises(ValueError, match="theta: expected 5 entries, got 2"):
        kernel.theta = [0.0, 1.0]
    with pytest.raises(ValueError, match="X: expected a 2-D array"):
        kernel(np.zeros(3))
    with pytest.raises(ValueError, match="eval_gradient"):
        kernel(np.zeros((2, 3)), np.zeros((2, 3)), eval_gradient=True)
    with pytest.raises(ValueError, match="Y: has 2 columns, X has 3"):
        kernel(np.zeros((2, 3)), np.zeros((2, 2)))
