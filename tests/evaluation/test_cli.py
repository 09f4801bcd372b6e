"""``motionsynth evaluate``: one-line refusals of bad arguments, checkpoints and protocols."""

import pytest

from motionsynth.cli import main


def test_cli_refuses_bad_arguments(capsys, data_root, cmu_ckpt):
    assert main(["evaluate", "--protocol", "cmu-predict", "--max-windows", "0"]) == 2
    assert "--max-windows" in capsys.readouterr().err
    assert main(["evaluate", "--protocol", "cmu-predict", "--checkpoint", "/nonexistent/ckpt", "--quiet"]) == 2
    assert "nonexistent" in capsys.readouterr().err
    assert main(["evaluate", "--protocol", "bandai-inbetween", "--checkpoint", cmu_ckpt, "--data-root",
                 str(data_root), "--quiet"]) == 2
    assert "skeleton" in capsys.readouterr().err


def test_speed_is_a_benchmark_not_a_protocol(capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["evaluate", "--protocol", "speed"])
    assert exit_.value.code == 2
    assert "benchmarks/bench_speed.py" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["evaluate", "--help"])
    assert "benchmarks/bench_speed.py" in capsys.readouterr().out
