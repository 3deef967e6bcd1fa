"""The committed sample meshes are exactly what scripts/make-meshes writes."""
import filecmp
import os
import subprocess
import sys
import tempfile

generator, committed = sys.argv[1], sys.argv[2]
with tempfile.TemporaryDirectory() as out:
    subprocess.run([sys.executable, generator, out], check=True)
    names = sorted(os.listdir(out))
    assert names, "the generator wrote nothing"
    for name in names:
        if not filecmp.cmp(os.path.join(out, name), os.path.join(committed, name), shallow=False):
            sys.exit("samples/meshes/%s differs from what scripts/make-meshes writes" % name)
print("meshes reproducible:", ", ".join(names))
