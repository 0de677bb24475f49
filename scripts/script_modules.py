"""Load one of scripts/' executables (no .py suffix) as a module, for the scripts and tests that reuse it."""
import importlib.machinery
import importlib.util
from pathlib import Path

SCRIPTS = Path(__file__).resolve().parent


def load(name):
    """scripts/<name> as a module named <name> with '-' turned into '_'."""
    module_name = name.replace("-", "_")
    loader = importlib.machinery.SourceFileLoader(module_name, str(SCRIPTS / name))
    spec = importlib.util.spec_from_loader(module_name, loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module
