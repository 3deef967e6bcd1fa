"""somod print and somod fmt."""
import os
import shutil


def test_print_shows_every_feature_class(somod, samples):
    r = somod("print", os.path.join(samples, "objects", "door.smobj"))
    assert r.returncode == 0, r.stderr
    for heading in ("Parts (3)", "Actions (1)", "Commands (4)", "Positions (2)", "Gestures (2)",
                    "Variables (2)", "Behaviours (2)"):
        assert heading in r.stdout
    assert "behaviour open when state == closed and locked == false" in r.stdout
    assert "    play ajar  # the hand stays on the handle while the leaf turns" in r.stdout
    assert "rotates leaf about [0 0 -1] through [0, 1.5708] rad (0° to 90°)" in r.stdout


def test_print_bad_file(somod, tmp_path):
    assert somod("print", tmp_path / "none.smobj").returncode == 2
    bad = tmp_path / "bad.smobj"
    bad.write_text("{")
    r = somod("print", bad)
    assert r.returncode == 1
    assert "bad.smobj:1:2: error: invalid JSON" in r.stderr


def test_fmt_check_and_rewrite(somod, samples, tmp_path):
    source = os.path.join(samples, "objects", "printer.smobj")
    assert somod("fmt", "--check", source).returncode == 0
    target = tmp_path / "printer.smobj"
    messy = open(source).read().replace("\n", "\n\n").replace('"version": 2,', '"version": 2, "x-tool": {"b": 1, "a": [1,2]},')
    target.write_text(messy)
    r = somod("fmt", "--check", target)
    assert r.returncode == 1 and "would be reformatted" in r.stdout
    assert target.read_text() == messy, "--check must not write"
    r = somod("fmt", target)
    assert r.returncode == 0 and "reformatted" in r.stdout
    formatted = target.read_text()
    assert '"x-tool": {"a": [1, 2], "b": 1}' in formatted, "unknown members survive, sorted"
    assert somod("fmt", "--check", target).returncode == 0


def test_fmt_refuses_broken_files_and_keeps_them(somod, tmp_path):
    bad = tmp_path / "bad.smobj"
    bad.write_text('{"format": "somod-object", "version": 2, "parts": 3}')
    before = bad.read_text()
    r = somod("fmt", bad)
    assert r.returncode == 1
    assert "fix the errors first" in r.stderr
    assert bad.read_text() == before


def test_fmt_upgrades_old_versions(somod, tmp_path):
    old = os.path.join(os.environ["SOMOD_TESTS"], "formats", "migrate", "cone.v1.smobj")
    target = tmp_path / "cone.smobj"
    shutil.copy(old, target)
    assert somod("fmt", target).returncode == 0
    assert '"version": 2' in target.read_text()
    assert somod("validate", target).returncode == 0
