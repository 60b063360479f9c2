"""What the tests of the project's Python scripts share: loading a script (its file name has
a dash, so it cannot be imported by name) and collecting failed checks."""
import importlib.util
import os

failures = []


def load_script(scripts_dir, file_name, module_name):
    spec = importlib.util.spec_from_file_location(module_name, os.path.join(scripts_dir, file_name))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)
