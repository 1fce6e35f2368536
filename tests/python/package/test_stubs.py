"""What editors and help() show: the stubs' and the signature's options are the library's, with its
defaults, and every public function has a docstring."""
import ast
import inspect
from pathlib import Path

import mlei

PACKAGE = Path(mlei.__file__).parent


def stub_options():
    tree = ast.parse((PACKAGE / "optimizer.pyi").read_text())
    init = next(n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef) and n.name == "__init__")
    return {a.arg: ast.literal_eval(d) for a, d in zip(init.args.kwonlyargs, init.args.kw_defaults)}


def test_the_stub_lists_every_option_with_its_default():
    defaults = mlei.default_options()
    stub = stub_options()
    assert list(stub) == list(defaults)
    for k, v in defaults.items():
        assert stub[k] == (tuple(v) if isinstance(v, list) else v), k


def test_the_stub_is_what_the_generator_writes():
    from mlei import _stubgen
    # If this fails after adding an option: python3 -m mlei._stubgen > python/mlei/optimizer.pyi
    assert (PACKAGE / "optimizer.pyi").read_text() == _stubgen.optimizer_stub()


def test_the_kinds_cover_every_option():
    kinds = dict(mlei._mlei.option_kinds())
    assert list(kinds) == mlei.option_keys()
    defaults = mlei.default_options()
    expected = {bool: ("bool",), int: ("int", "unsigned"), float: ("number",), str: ("text",), list: ("ints", "numbers")}
    for key, kind in kinds.items():
        assert kind in expected[type(defaults[key])], key
    assert set(mlei._mlei.rule_option_keys()) <= set(kinds)


def test_help_shows_every_option():
    sig = inspect.signature(mlei.Optimizer.__init__)
    assert [p for p in sig.parameters][:5] == ["self", "bounds", "priors", "candidates", "densities"]
    assert {k: p.default for k, p in list(sig.parameters.items())[5:]} == mlei.default_options()
    for key, text in mlei.option_help():
        assert f"{key} = " in mlei.Optimizer.__doc__ and text in mlei.Optimizer.__doc__


def test_public_names_are_documented():
    for name in mlei.__all__:
        obj = getattr(mlei, name)
        if callable(obj):
            assert (obj.__doc__ or "").strip(), name
    for f in (mlei.hexapod.simulate, mlei.hexapod.simulate_batch, mlei.MapElites.run, mlei.Optimizer.run):
        assert f.__doc__.strip()
