"""The C++ tests, one pytest item per case (`test_options.cpp::validate_options_...`), built with plain CMake (the
no-pip path of the README) once per session, incrementally: a build that is up to date costs a second."""

from __future__ import annotations

import functools
import shutil
import subprocess
import sys

import pytest

from conftest import REPO

BUILD = REPO / "build" / "cpp-tests"


@functools.lru_cache(maxsize=1)
def cpp_build():
    """Configures and builds the C++ tests and the executable in BUILD (once; CMake rebuilds only what changed)."""
    if shutil.which("cmake") is None:
        pytest.fail("cmake is required to build the C++ tests")
    generator = ["-G", "Ninja"] if shutil.which("ninja") and not (BUILD / "Makefile").exists() else []
    configure = ["cmake", "-S", str(REPO), "-B", str(BUILD), f"-DPython_EXECUTABLE={sys.executable}", *generator]
    for cmd in (configure, ["cmake", "--build", str(BUILD), "--parallel", "2", "--target", "mlcbs_tests", "mlcbs_cli"]):
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode != 0:
            pytest.fail(f"{' '.join(cmd)} failed:\n{done.stdout[-4000:]}\n{done.stderr[-4000:]}", pytrace=False)
    return BUILD


def cases() -> list[str]:
    """Every C++ case as `file::name` (mlcbs_tests --list)."""
    done = subprocess.run([str(cpp_build() / "mlcbs_tests"), "--list"], capture_output=True, text=True, check=True)
    return done.stdout.split()


def pytest_generate_tests(metafunc):
    if "cpp_case" in metafunc.fixturenames:
        metafunc.parametrize("cpp_case", cases())


def test_cpp_case(cpp_case):
    name = cpp_case.split("::", 1)[1]
    done = subprocess.run([str(cpp_build() / "mlcbs_tests"), "--exact", name], capture_output=True, text=True)
    assert done.returncode == 0 and "1 cases, 0 failures" in done.stdout, done.stdout + done.stderr


def test_plain_cmake_builds_the_standalone_executable(maps):
    exe = cpp_build() / "mlcbs"
    done = subprocess.run([str(exe), "-m", str(maps / "empty-16-16.map"), "-a", str(maps / "empty-16-16-random-1.scen"),
                           "-k", "5", "-t", "10"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("optimal cost=")
