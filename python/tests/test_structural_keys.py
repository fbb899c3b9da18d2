"""The register's structural alternatives and noise terms as world keys, each shown to act on a
tiny world: walls moved out (a bezel strip), the marker's size, Pixy drop-outs, a blemish in the
picture, a recovery that also reads the encoders."""

import csv
import os
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
LINE = ROOT / "worlds" / "line.yaml"
# The published values (the default world names the calibrated profile, whose walls stand 1 cm out).
PUBLISHED = ["--profile", str(ROOT / "worlds" / "profiles" / "published.yaml")]


def run(tmp_path, name, *sets):
    out = tmp_path / name
    r = subprocess.run([os.environ["ZUMOTWIN_BIN"], "run", str(LINE), "--out", str(out), *PUBLISHED,
                        "--set", "pucks.count=0", "trial.record_rate=50", *sets],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return out


def rows(path):
    return list(csv.DictReader(open(path, encoding="utf-8")))


def final_robot_x(out):
    return float([r for r in rows(out / "trace.csv") if r["kind"] == "robot"][-1]["x"])


def test_walls_moved_out_let_a_robot_drive_that_much_farther(tmp_path):
    drive = ["robots.count=1", "robots.poses=[[1.45, 0.46, 0.0]]",
             "robots.controller={type: constant, left: 250, right: 250}", "trial.duration=2"]
    on_edge = final_robot_x(run(tmp_path, "edge", *drive))
    moved = final_robot_x(run(tmp_path, "bezel", *drive, "arena.wall_offset=0.02"))
    assert abs((moved - on_edge) - 0.02) < 0.004, (on_edge, moved)


def facing_pair(tmp_path, name, *sets):
    """Two OC2 robots 0.26 m apart, facing each other, for 0.3 s: the control log's robot flags."""
    out = run(tmp_path, name, "robots.count=2", "robots.poses=[[0.6, 0.2, 0.0], [0.86, 0.2, 3.14159]]",
              "trial.duration=0.3", "trial.control_log=true", *sets)
    log = rows(out / "control.csv")
    return sum(int(r["robot_left"]) + int(r["robot_right"]) for r in log)


def test_a_marker_too_small_for_the_pixy_is_not_seen_and_dropouts_of_1_see_nothing(tmp_path):
    assert facing_pair(tmp_path, "default") > 0
    assert facing_pair(tmp_path, "tiny", "robots.marker.radius=0.001",
                       "robots.marker.length=0.002") == 0
    assert facing_pair(tmp_path, "dropout", "camera.dropout=1") == 0


def centre_readings(tmp_path, name, *sets):
    out = run(tmp_path, name, "robots.count=1", "robots.poses=[[0.4, 0.2, 0.0]]",
              "robots.controller={type: oc2, v_max: 0.0001, omega_max: 0.0001}",
              "trial.duration=0.2", "trial.control_log=true", *sets)
    return [float(r["centre"]) for r in rows(out / "control.csv")]


def test_a_black_blemish_under_the_sensors_reads_black(tmp_path):
    assert min(centre_readings(tmp_path, "plain")) > 0.3
    assert max(centre_readings(tmp_path, "blemish", "arena.blemish.x=0.445",
                               "arena.blemish.y=0.2", "arena.blemish.radius=0.06")) < 0.01


def recoveries(tmp_path, name, *sets):
    out = run(tmp_path, name, "robots.count=1", "robots.poses=[[0.3, 0.3, 0.5]]",
              "trial.duration=3", "trial.control_log=true", *sets)
    return sum(r["branch"] == "recovery" for r in rows(out / "control.csv"))


def test_the_encoder_recovery_fires_on_tracks_short_of_their_command_and_the_gate_holds_it(
        tmp_path):
    # driving across the open field: the field changes, so the paper's recovery never fires
    assert recoveries(tmp_path, "paper") == 0
    # every belt lags its command a little (motor time constant, slip): with a stall fraction of
    # 1 that counts as stalled, and the recovery starts once the window has been watched
    assert recoveries(tmp_path, "encoders", "robots.controller.recovery_stall_fraction=1") > 0
    # as a gate the encoders only hold a recovery back: the field still changes, none fires
    assert recoveries(tmp_path, "gate", "robots.controller.recovery_stall_fraction=1",
                      "robots.controller.recovery_encoders_gate=true") == 0
