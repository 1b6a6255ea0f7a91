"""Bad input from Python: ScenarioError with the field path and the CLI's message."""
import json
import subprocess

import pytest

import stringnet
from conftest import BIN


def test_malformed_scenario_raises_with_field_path(paper, tmp_path):
    doc = json.load(open(paper))
    doc["attackers"]["u_max"] = -1.0
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(doc))
    with pytest.raises(stringnet.ScenarioError) as e:
        stringnet.load_scenario(str(bad))
    assert e.value.field == "attackers.u_max"
    assert e.value.file == str(bad)
    cli = subprocess.run([BIN, "validate", str(bad)], capture_output=True, text=True)
    assert cli.returncode == 2
    assert str(e.value) in cli.stderr  # the message the CLI prints

    with pytest.raises(stringnet.ScenarioError) as d:
        stringnet.load_scenario(doc)
    assert d.value.field == "attackers.u_max"


def test_override_of_unknown_key_and_bad_controller(paper):
    with pytest.raises(stringnet.ScenarioError) as e:
        stringnet.load_scenario(paper, overrides={"attackers.no_such_key": 1})
    assert "attackers.no_such_key" in str(e.value)
    with pytest.raises(stringnet.ScenarioError) as c:
        stringnet.Simulation(stringnet.load_scenario(paper), defenders="nobody")
    assert c.value.field == "controllers.defenders"
    assert isinstance(c.value, ValueError)
