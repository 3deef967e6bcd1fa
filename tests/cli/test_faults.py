"""`somod fmt` under injected failures: a write that fails part way (a file size limit), a
full disk (a small tmpfs, where the machine lets us mount one), a read-only file and a
read-only folder. Each time the original file stays byte for byte as it was, nothing is left
beside it, the user is told which file and why, and the exit code is not zero."""
import json
import os
import resource
import shutil
import signal
import subprocess
import tempfile

import pytest


def unprivileged():
    """Run the child as nobody when we are root, so that permissions apply."""
    if os.geteuid() == 0:
        os.setgid(65534)
        os.setuid(65534)


def limited(nbytes):
    """A file size limit, as `ulimit -f` sets it (SIGXFSZ left as it is: somod must cope)."""
    def limit():
        signal.signal(signal.SIGXFSZ, signal.SIG_DFL)
        resource.setrlimit(resource.RLIMIT_FSIZE, (nbytes, nbytes))
    return limit


@pytest.fixture
def folder():
    """A folder anyone may enter (pytest's tmp_path is private to root)."""
    path = tempfile.mkdtemp(prefix="somod-faults-")
    os.chmod(path, 0o777)
    yield path
    subprocess.run(["umount", "-l", os.path.join(path, "disk")], capture_output=True)
    for root, dirs, _ in os.walk(path):
        for d in dirs:
            os.chmod(os.path.join(root, d), 0o777)
    shutil.rmtree(path, ignore_errors=True)


def uncanonical(samples, where):
    """The door sample re-indented, so that fmt wants to rewrite it."""
    with open(os.path.join(samples, "objects", "door.smobj")) as f:
        text = json.dumps(json.load(f), indent=7)
    path = os.path.join(where, "door.smobj")
    with open(path, "w") as f:
        f.write(text)
    os.chmod(path, 0o666)
    with open(path, "rb") as f:
        return path, f.read()


def fmt(path, preexec=None):
    return subprocess.run([os.environ["SOMOD"], "fmt", path], capture_output=True, text=True,
                          timeout=60, preexec_fn=preexec)


def assert_kept(result, path, before, why):
    assert result.returncode != 0, result.stdout
    assert os.path.basename(path) in result.stderr and why in result.stderr, result.stderr
    assert "left as it was" in result.stderr, result.stderr
    with open(path, "rb") as f:
        assert f.read() == before
    assert [n for n in os.listdir(os.path.dirname(path)) if ".tmp-" in n] == []


def test_a_write_failing_part_way_keeps_the_file(folder, samples):
    path, before = uncanonical(samples, folder)
    result = fmt(path, limited(4096))
    assert_kept(result, path, before, "writing failed after 4096 of")
    assert "File too large" in result.stderr
    assert fmt(path).returncode == 0  # and without the fault it formats


def test_a_full_disk_keeps_the_file(folder, samples):
    disk = os.path.join(folder, "disk")
    os.mkdir(disk)
    mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=256k", "tmpfs", disk],
                             capture_output=True)
    if mounted.returncode != 0:
        pytest.skip("cannot mount a tmpfs here: " + mounted.stderr.decode().strip())
    path, before = uncanonical(samples, disk)
    fd = os.open(os.path.join(disk, "filler"), os.O_WRONLY | os.O_CREAT)
    try:
        while os.write(fd, b"x" * 4096) > 0:
            pass
    except OSError:  # the disk is full
        pass
    os.close(fd)
    result = fmt(path)
    assert_kept(result, path, before, "No space left on device")
    os.remove(os.path.join(disk, "filler"))
    assert fmt(path).returncode == 0


def test_a_read_only_file_is_not_replaced(folder, samples):
    path, before = uncanonical(samples, folder)
    os.chmod(path, 0o444)
    assert_kept(fmt(path, unprivileged), path, before, "read-only")


def test_a_read_only_folder_keeps_the_file(folder, samples):
    locked = os.path.join(folder, "locked")
    os.mkdir(locked)
    path, before = uncanonical(samples, locked)
    os.chmod(locked, 0o555)
    assert_kept(fmt(path, unprivileged), path, before, "cannot create a temporary file beside it")
