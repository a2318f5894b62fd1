"""`cmake --install` puts the module where the interpreter finds it: installed into a staging root (DESTDIR),
it is in a directory that the same interpreter has on sys.path once the root is taken away, and it imports
from there and computes.

    check_install.py BUILD_DIR INSTALL_PREFIX RELATIVE_DIR STAGING_DIR
"""
import os
import pathlib
import shutil
import subprocess
import sys

build, prefix, relative, staging = sys.argv[1], sys.argv[2], sys.argv[3], pathlib.Path(sys.argv[4])
shutil.rmtree(staging, ignore_errors=True)
subprocess.run(["cmake", "--install", build], env=dict(os.environ, DESTDIR=str(staging)), check=True,
               stdout=subprocess.DEVNULL)
target = os.path.join(prefix, relative)
modules = list((staging / target.lstrip("/")).glob("helicoseir*.so"))
assert len(modules) == 1, modules
search = subprocess.run([sys.executable, "-c", "import sys; print('\\n'.join(sys.path))"], capture_output=True,
                        text=True, check=True, env={}).stdout.split()
assert target in search, f"{target} is not on {sys.executable}'s path {search}"
check = ("import helicoseir, sys; assert helicoseir.__file__.startswith(sys.argv[1]), helicoseir.__file__; "
         "print(helicoseir.solve(alpha=20.0, mode=2).y_free)")
out = subprocess.run([sys.executable, "-c", check, str(modules[0].parent)], capture_output=True, text=True,
                     check=True, cwd="/", env={"PYTHONPATH": str(modules[0].parent)}).stdout
assert 0 < float(out) < 1, out
print(f"installed as {target}/{modules[0].name} (staged in {staging}); y_free = {out.strip()}")
