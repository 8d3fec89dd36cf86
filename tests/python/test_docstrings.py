"""Every public function, method, property and class of the module has a docstring that help()
shows: more than the signature line pybind11 writes by itself."""
import pydoc

import ilosa

MODULES = [ilosa, ilosa.kernels, ilosa.experiments, ilosa.lasa]
CLASSES = [ilosa.GaussianProcess, ilosa.Learner, ilosa.Command, ilosa.kernels.Kernel, ilosa.lasa.ShapeFit]


def description(doc, name):
    """The docstring without pybind11's signature lines ('name(...) -> ...')."""
    lines = [line for line in (doc or "").splitlines()
             if not (line.startswith(name + "(") or line.startswith("Overloaded function"))]
    return "\n".join(lines).strip()


def public_members(owner):
    for name in sorted(vars(owner)):
        if name.startswith("_") and name not in ("__init__", "__call__"):
            continue
        yield name, vars(owner)[name]


def undocumented():
    missing, checked = [], 0
    for module in MODULES:
        checked += 1
        if not description(module.__doc__, module.__name__):
            missing.append(module.__name__)
        for name, member in public_members(module):
            if callable(member) and not isinstance(member, type):
                checked += 1
                if not description(member.__doc__, name):
                    missing.append(f"{module.__name__}.{name}")
    for cls in CLASSES:
        checked += 1
        if not description(cls.__doc__, cls.__name__):
            missing.append(cls.__name__)
        for name, member in public_members(cls):
            if name == "__init__" and type(member).__name__ == "wrapper_descriptor":
                continue  # not constructible from Python: the class's docstring says how to get one
            checked += 1
            doc = member.__doc__ if isinstance(member, property) else getattr(member, "__doc__", None)
            if not description(doc, name):
                missing.append(f"{cls.__name__}.{name}")
    return missing, checked


def test_every_public_callable_and_property_has_a_docstring():
    missing, checked = undocumented()
    assert checked > 80, f"only {checked} members found: the walk above is broken"
    assert not missing, f"no docstring: {missing}"


def test_help_shows_the_docstrings():
    text = pydoc.render_doc(ilosa.GaussianProcess, renderer=pydoc.plaintext)
    assert "Trains theta on (X, y)" in text and "The control step at one point" in text
    text = pydoc.render_doc(ilosa.Learner, renderer=pydoc.plaintext)
    assert "Writes the mod" in text
