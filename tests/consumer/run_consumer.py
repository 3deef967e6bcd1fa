"""Installs a somod build into a fresh prefix and uses it from outside, the three ways
other programs do: a CMake project (find_package(somod): C++ and C), pkg-config (a C
program compiled by hand), and Python (the installed module, running the Python suite
and the examples). Also builds the numbered examples against the install, and checks the
installed layout (headers, SONAMEs, tools, resources, package files).

    run_consumer.py --build BUILD --source SOURCE --work WORKDIR

The work folder is emptied first. Exits non-zero, saying what failed, on the first failure.
"""
import argparse
import glob
import re
import os
import shutil
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--build", required=True, help="the somod build tree to install")
ap.add_argument("--source", required=True, help="the somod source tree")
ap.add_argument("--work", required=True, help="a scratch folder (emptied)")
args = ap.parse_args()

work = os.path.abspath(args.work)
prefix = os.path.join(work, "prefix")
samples = os.path.join(args.source, "samples")
cache = open(os.path.join(args.build, "CMakeCache.txt"), encoding="utf-8").read()
shared = re.search(r"^SOMOD_SHARED:BOOL=(ON|TRUE|1)$", cache, re.M | re.I) is not None
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
# Nothing of the build or source tree may leak in through the environment.
env = {k: v for k, v in os.environ.items()
       if k not in ("SOMOD_RESOURCE_DIR", "SOMOD_POSTURES", "PYTHONPATH", "LD_LIBRARY_PATH")}


def run(cmd, **kw):
    print("+ " + " ".join(cmd), flush=True)
    result = subprocess.run(cmd, env=kw.pop("env", env), **kw)
    if result.returncode != 0:
        sys.exit("run_consumer: failed (exit %d): %s" % (result.returncode, " ".join(cmd)))
    return result


def output(cmd, **kw):
    return subprocess.run(cmd, env=kw.pop("env", env), check=True, capture_output=True,
                          text=True, **kw).stdout


def expect(condition, message):
    if not condition:
        sys.exit("run_consumer: " + message)


# A static library is part of the program that links it, so it cannot tell from where it
# is which prefix it came from: programs built against a static install say where the
# resources are (docs/using.md).
consumer_env = env if shared else dict(env, SOMOD_RESOURCE_DIR=os.path.join(prefix, "share",
                                                                            "somod"))


def cmake_project(source, build, *options):
    configure = ["cmake", "-S", source, "-B", build, "-G", "Ninja",
                 "-DCMAKE_PREFIX_PATH=" + prefix, "-DPython3_EXECUTABLE=" + sys.executable]
    configure += list(options)
    if shutil.which("ccache"):
        configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
    run(configure)
    run(["cmake", "--build", build, "-j2"])
    run(["ctest", "--test-dir", build, "--output-on-failure"], env=consumer_env)


# 1. Install.
run(["cmake", "--install", args.build, "--prefix", prefix])

# 2. The layout.
libdir = next(d for d in ("lib", os.path.join("lib", "x86_64-linux-gnu"))
              if glob.glob(os.path.join(prefix, d, "libsomod_formats*")))
for path in ["include/somod/formats/object.h", "include/somod/formats/export.h",
             "include/somod/runtime/model.h", "include/somod/runtime/export.h",
             "include/somod/somod_c.h", "include/somod/c_export.h", "bin/somod",
             "share/somod/schema/smobj.schema.json", "share/somod/gestures/postures.json",
             "share/somod/bodies/humanoid.json",
             libdir + "/cmake/somod/somodConfig.cmake",
             libdir + "/cmake/somod/somodConfigVersion.cmake",
             libdir + "/pkgconfig/somod-formats.pc", libdir + "/pkgconfig/somod-runtime.pc",
             libdir + "/pkgconfig/somod-c.pc"]:
    expect(os.path.exists(os.path.join(prefix, path)), "not installed: " + path)
for lib, soname in [("libsomod_formats", "libsomod_formats.so.0"),
                    ("libsomod_runtime", "libsomod_runtime.so.0"), ("libsomod_c", "libsomod_c.so.1")]:
    if not shared:
        expect(os.path.exists(os.path.join(prefix, libdir, lib + ".a")), "no %s.a" % lib)
        continue
    real = os.path.realpath(os.path.join(prefix, libdir, lib + ".so"))
    dynamic = output(["objdump", "-p", real])
    expect("SONAME               %s" % soname in dynamic, "%s: SONAME is not %s" % (real, soname))
    expect(os.path.exists(os.path.join(prefix, libdir, soname)), "no %s link" % soname)

# 3. The installed command line finds its libraries and resources wherever the prefix is.
objects = sorted(glob.glob(os.path.join(samples, "objects", "*.smobj")))
run([os.path.join(prefix, "bin", "somod"), "validate"] + objects, stdout=subprocess.DEVNULL)

# 4. A CMake consumer (C++ formats only, C++ runtime, C), then the examples on their own.
cmake_project(os.path.join(args.source, "tests", "consumer"), os.path.join(work, "consumer"),
              "-DSOMOD_SAMPLES=" + samples, "-DSOMOD_EXPECTED_PREFIX=" + prefix)
cmake_project(os.path.join(samples, "examples"), os.path.join(work, "examples"))

# 5. pkg-config: a C program compiled and linked by hand.
pc_env = dict(env, PKG_CONFIG_PATH=os.path.join(prefix, libdir, "pkgconfig"))
flags = output(["pkg-config", "--cflags", "--libs"] + ([] if shared else ["--static"]) +
               ["somod-c"], env=pc_env).split()
program = os.path.join(work, "t02_validate_pkgconfig")
run(["cc", "-std=c11", "-Wall", "-Werror", "-o", program,
     os.path.join(samples, "examples", "t02_validate.c")] + flags)
run([program] + objects, stdout=subprocess.DEVNULL,
    env=dict(env, LD_LIBRARY_PATH=os.path.join(prefix, libdir)))
for module in ("somod-formats", "somod-runtime"):
    run(["pkg-config", "--exists", "--print-errors", module], env=pc_env)

# 6. Python: the installed package, the whole Python suite against it, and the examples.
python_dir = os.path.join(prefix, "lib", "python3", "dist-packages")
expect(os.path.exists(os.path.join(python_dir, "somod", "__init__.py")), "no installed somod package")
expect(glob.glob(os.path.join(python_dir, "somod", "*.pyi")), "no type stubs installed")
py_env = dict(env, PYTHONPATH=python_dir, SOMOD_PYTHON_DIR=python_dir, SOMOD_SAMPLES=samples)
resources = output([sys.executable, "-c", "import somod; print(somod.resource_dir())"],
                   env=py_env).strip()
expect(os.path.realpath(resources) == os.path.realpath(os.path.join(prefix, "share", "somod")),
       "the installed Python module uses resources from %s" % resources)
run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
     os.path.join(args.source, "tests", "python")], env=py_env)
print("run_consumer: the install at %s works from CMake, pkg-config and Python" % prefix)
