"""Builds libqtmesh's C sources (../src) into a shared library inside the package.

The binding loads it with ctypes, so the "extension" has no Python entry point: it is
the plain C library compiled with the interpreter's compiler settings. Building it here
(rather than requiring an installed libqtmesh) makes `pip install ./python` the one
step a user needs. Set QTMESH_LIBRARY at run time to use another build instead.
"""
import glob
import os

from setuptools import Extension, setup

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SRC = os.path.join(ROOT, "src")

if not os.path.isdir(SRC):
    raise SystemExit("qtmesh: build from the qtmesh source tree (../src not found next to python/)")

# setuptools wants source paths relative to this directory and inside it (a "../src"
# path would put object files outside its build directory), so the sources are reached
# through a link made here at build time (not kept in git).
LINK = os.path.join(HERE, "_csrc")
if not os.path.exists(LINK):
    os.symlink(os.path.join("..", "src"), LINK)
sources = sorted(os.path.relpath(p, HERE) for p in glob.glob(os.path.join(LINK, "**", "*.c"), recursive=True))

lib = Extension(
    "qtmesh._libqtmesh",
    sources=sources,
    include_dirs=[os.path.join(ROOT, "include"), SRC],
    define_macros=[("_POSIX_C_SOURCE", "200809L"), ("NDEBUG", None)],
    extra_compile_args=["-std=c11", "-O2"],
    libraries=["qhull_r", "m"],  # libqhull_r: Theorem 10 (Debian libqhull-dev)
)

setup(ext_modules=[lib], options={"build_ext": {"parallel": os.cpu_count() or 1}})
