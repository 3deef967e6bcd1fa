"""A short run of service_abuse.py (the full one runs for 10 minutes: scripts/soak service)."""
import service_abuse


def test_the_service_survives_abuse_and_keeps_answering(capsys):
    code = service_abuse.main(["--seconds", "20", "--valid", "2", "--abusive", "4"])
    out = capsys.readouterr().out
    assert code == 0, out
    assert "valid queries answered" in out and "abuse: " in out, out
