"""The register of unknowns: it parses, names real world keys, holds today's values, and its
mapping and draws behave."""

import os
import subprocess
from pathlib import Path

import pytest
import yaml

from zumotwin import register
from zumotwin.common import InputError

ROOT = Path(__file__).resolve().parents[2]
REGISTER = ROOT / "worlds" / "calibration" / "unknowns.yaml"


def list_defaults():
    out = subprocess.run([os.environ["ZUMOTWIN_BIN"], "list"], check=True, capture_output=True,
                         text=True).stdout.splitlines()[1:]
    return {line.split()[0]: line.split()[3] for line in out if len(line.split()) > 3}


def flatten(prefix, node, out):
    if isinstance(node, dict):
        for k, v in node.items():
            flatten(f"{prefix}.{k}" if prefix else k, v, out)
    else:
        out[prefix] = node
    return out


def todays_world():
    """worlds/line.yaml with worlds/experiments/hardware.yaml's set: the Table I world."""
    world = flatten("", yaml.safe_load((ROOT / "worlds" / "line.yaml").read_text()), {})
    exp = yaml.safe_load((ROOT / "worlds" / "experiments" / "hardware.yaml").read_text())
    world.update(exp["set"])
    return world


def same(a, b):
    if isinstance(a, bool) or isinstance(b, bool):
        return str(a).lower() == str(b).lower()
    try:
        return abs(float(a) - float(b)) <= 1e-9 * max(1.0, abs(float(b)))
    except (TypeError, ValueError):
        return str(a) == str(b)


def test_the_shipped_register_parses_and_names_only_world_keys():
    keys = register.world_keys(os.environ["ZUMOTWIN_BIN"])
    entries = register.load(REGISTER, keys)
    assert len(entries) >= 20
    assert {e["group"] for e in entries} == set(register.GROUPS)


def test_every_value_in_the_register_is_todays_value_of_the_table_i_world():
    defaults, world = list_defaults(), todays_world()
    for e in register.load(REGISTER):
        today = world.get(e["key"], defaults[e["key"]])
        assert same(e["value"], today), (e["key"], e["value"], today)
        if e.get("mirror"):
            assert same(-e["value"], world.get(e["mirror"], defaults[e["mirror"]])), e["mirror"]


def write(tmp_path, entries):
    p = tmp_path / "reg.yaml"
    p.write_text(yaml.safe_dump({"unknowns": entries}))
    return p


GOOD = {"key": "camera.latency", "unit": "s", "kind": "real", "range": [0.02, 0.06],
        "value": 0.03, "source": "estimate", "group": "camera"}


def test_a_range_without_todays_value_is_an_error_naming_file_and_entry(tmp_path):
    p = write(tmp_path, [dict(GOOD, range=[0.04, 0.06])])
    with pytest.raises(InputError) as e:
        register.load(p)
    assert str(e.value).startswith(f"zumotwin: {p}: unknowns[0] (camera.latency).range: ")
    assert "0.03" in str(e.value)


def test_a_key_that_is_no_world_key_is_an_error(tmp_path):
    p = write(tmp_path, [dict(GOOD, key="camera.latencyy")])
    with pytest.raises(InputError) as e:
        register.load(p, register.world_keys(os.environ["ZUMOTWIN_BIN"]))
    assert "is not a world key" in str(e.value)


@pytest.mark.parametrize("field,bad", [("kind", "float"), ("group", "optics"),
                                       ("range", [0.06, 0.02]), ("range", [0.0]),
                                       ("value", "fast")])
def test_malformed_entries_are_errors(tmp_path, field, bad):
    with pytest.raises(InputError):
        register.load(write(tmp_path, [dict(GOOD, **{field: bad})]))


def test_sample_maps_the_cube_onto_the_ranges_and_choices():
    entries = [GOOD,
               {"key": "robots.phototransistors.queue_length", "kind": "int", "range": [0, 3]},
               {"key": "pucks.urdf", "kind": "choice", "choices": ["a", "b", "c"]}]
    assert register.sample(entries, [0, 0, 0]) == {"camera.latency": 0.02,
                                                   "robots.phototransistors.queue_length": 0,
                                                   "pucks.urdf": "a"}
    top = register.sample(entries, [1, 1, 1])
    assert top["camera.latency"] == pytest.approx(0.06) and top["pucks.urdf"] == "c"
    assert top["robots.phototransistors.queue_length"] == 3
    # equal bins: each integer and each choice gets a quarter / a third of the unit interval
    assert [register.value_at(entries[1], u) for u in (0.24, 0.26, 0.74, 0.76)] == [0, 1, 2, 3]
    assert [register.value_at(entries[2], u) for u in (0.3, 0.4, 0.7)] == ["a", "b", "c"]


def test_mirrored_keys_get_minus_the_value():
    e = [{"key": "robots.controller.recovery_omega_max", "mirror":
          "robots.controller.recovery_omega_min"}]
    assert register.overrides(e, {"robots.controller.recovery_omega_max": 2.0}) == {
        "robots.controller.recovery_omega_max": 2.0, "robots.controller.recovery_omega_min": -2.0}


def test_draws_are_deterministic_inside_the_ranges_and_keyed_by_key_not_order():
    entries = register.load(REGISTER)
    a = register.draw(entries, seed=7, trial=3)
    assert a == register.draw(entries, seed=7, trial=3)
    assert a != register.draw(entries, seed=7, trial=4)
    assert a != register.draw(entries, seed=8, trial=3)
    sub = register.draw(entries[::-3], seed=7, trial=3)
    assert all(a[k] == v for k, v in sub.items())
    for trial in range(40):
        for e in entries:
            v = register.draw([e], seed=1, trial=trial)[e["key"]]
            if e["kind"] == "choice":
                assert v in e["choices"]
            else:
                assert e["range"][0] <= v <= e["range"][1]


def test_select_takes_keys_and_groups_and_rejects_others():
    entries = register.load(REGISTER)
    cam = register.select(entries, ["camera"])
    assert cam and all(e["group"] == "camera" for e in cam)
    assert [e["key"] for e in register.select(entries, ["camera.latency"])] == ["camera.latency"]
    with pytest.raises(InputError):
        register.select(entries, ["optics"])


def test_docs_unknowns_shows_the_register_as_it_is():
    table = register.markdown_table(register.load(REGISTER))
    assert table in (ROOT / "docs" / "unknowns.md").read_text()


def test_the_published_profile_holds_every_unknown_at_todays_value():
    profile = yaml.safe_load((ROOT / "worlds" / "profiles" / "published.yaml").read_text())
    for e in register.load(REGISTER):
        assert e["key"] in profile, e["key"]
        assert same(profile[e["key"]], e["value"]), e["key"]
        if e.get("mirror"):
            assert same(profile[e["mirror"]], -e["value"]), e["mirror"]


def test_the_published_profile_gives_back_the_default_worlds_own_values(tmp_path):
    # worlds/line.yaml names the calibrated profile; without that line its keys are the published
    # defaults, and --profile published must give exactly them back.
    own = tmp_path / "line-own-values.yaml"
    text = (ROOT / "worlds" / "line.yaml").read_text()
    assert "\nprofile: worlds/profiles/calibrated.yaml\n" in text
    own.write_text(text.replace("\nprofile: worlds/profiles/calibrated.yaml\n", "\n"))
    tiny = ["--set", "trial.duration=0.5", "trial.record_rate=0"]
    hashes = []
    for name, world, extra in (
            ("own", own, []),
            ("published", ROOT / "worlds" / "line.yaml",
             ["--profile", ROOT / "worlds/profiles/published.yaml"]),
            ("calibrated", ROOT / "worlds" / "line.yaml", [])):
        out = tmp_path / name
        subprocess.run([os.environ["ZUMOTWIN_BIN"], "run", str(world), "--out", str(out),
                        *map(str, extra), *tiny], check=True, capture_output=True, cwd=ROOT)
        hashes.append(yaml.safe_load((out / "summary.json").read_text())["state_hash"])
    assert hashes[0] == hashes[1] != hashes[2]


def test_inside_takes_a_domains_choices_and_range_of_its_kind():
    real = {"kind": "real", "range": [0.1, 0.6]}
    whole = {"kind": "int", "range": [1, 5]}
    choice = {"kind": "choice", "choices": ["a.png", "b.png"]}
    assert register.inside(real, 0.1) and register.inside(real, 0.6)
    assert not register.inside(real, 0.61) and not register.inside(real, "0.3")
    assert not register.inside(real, True) and not register.inside(real, float("nan"))
    assert register.inside(whole, 3) and not register.inside(whole, 2.5)
    assert register.inside(choice, "b.png") and not register.inside(choice, "c.png")
