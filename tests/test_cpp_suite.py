"""Builds the C++ tests with plain CMake (the no-pip path of the README) and runs them."""

from __future__ import annotations

import shutil
import subprocess
import sys

import pytest

from conftest import REPO

BUILD = REPO / "build" / "cpp-tests"


@pytest.fixture(scope="module")
def cpp_build():
    if shutil.which("cmake") is None:
        pytest.fail("cmake is required to build the C++ tests")
    generator = ["-G", "Ninja"] if shutil.which("ninja") else []
    configure = ["cmake", "-S", str(REPO), "-B", str(BUILD), f"-DPython_EXECUTABLE={sys.executable}", *generator]
    for cmd in (configure, ["cmake", "--build", str(BUILD), "--parallel", "2"]):
        done = subprocess.run(cmd, capture_output=True, text=True)
        assert done.returncode == 0, f"{' '.join(cmd)} failed:\n{done.stdout[-4000:]}\n{done.stderr[-4000:]}"
    return BUILD


def test_cpp_unit_tests_pass(cpp_build):
    done = subprocess.run([str(cpp_build / "mlcbs_tests")], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    assert " 0 failures" in done.stdout


def test_plain_cmake_builds_the_standalone_executable(cpp_build, maps):
    exe = cpp_build / "mlcbs"
    done = subprocess.run([str(exe), "-m", str(maps / "empty-16-16.map"), "-a", str(maps / "empty-16-16-random-1.scen"),
                           "-k", "5", "-t", "10"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("optimal cost=")
