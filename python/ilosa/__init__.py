"""ILoSA-C++ from Python: the C++ core at C++ speed, with scikit-learn's habits.

    import ilosa
    kernel = ilosa.kernels.parse("const*rbf(ard)+white")
    gp = ilosa.GaussianProcess(kernel).fit(X, y, restarts=5)
    mean, std = gp.predict(X_star, return_std=True)

    learner = ilosa.Learner(preset="reference")
    learner.train(["demo.csv"])
    command = learner.command([0.4, 0.0, 0.3])
    learner.save("model.json")               # the model files of `ilosa train`

    summary = ilosa.experiments.run("experiments/A-unplug.yaml", seed=1, quick=True)
    shape = ilosa.lasa.fit("data/lasa/Angle.csv")

Bad input raises ValueError with the message of the C++ core (naming the field and the value);
a numerical failure (a kernel matrix that cannot be factorised) raises ArithmeticError. Training,
experiments and LASA runs release the GIL.
"""
import sys as _sys

from . import _ilosa
from ._ilosa import Command, GaussianProcess, Learner, experiments, kernels, lasa

# `import ilosa.kernels` and `from ilosa.lasa import fit` work like real submodules.
for _name in ("kernels", "experiments", "lasa"):
    _sys.modules[__name__ + "." + _name] = getattr(_ilosa, _name)
del _name

__all__ = ["Command", "GaussianProcess", "Learner", "experiments", "kernels", "lasa"]
__version__ = "0.1.0"
