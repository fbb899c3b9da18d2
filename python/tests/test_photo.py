import numpy as np
import pytest

from zumotwin import common, photo

W, H = 1.64, 0.92  # m


def test_homography_maps_the_four_corners_and_a_known_projective_point():
    truth = np.array([[1.2, 0.1, 40.0], [-0.05, 1.1, 30.0], [1e-4, 2e-4, 1.0]])
    arena = np.array([[0, 0], [W, 0], [W, H], [0, H], [0.4, 0.7], [1.3, 0.2]])
    pixels = photo.apply(np.linalg.inv(truth), arena)
    h = photo.homography(pixels[:4], arena[:4])
    np.testing.assert_allclose(photo.apply(h, pixels), arena, atol=1e-9)


def test_pixels_become_arena_metres_through_the_clicked_corners(tmp_path):
    # a photo taken from above with the TV upside down in it: row 0 at the arena's top edge
    corners = np.array([[100, 900], [1740, 900], [1740, 20], [100, 20]], float)
    f = tmp_path / "pucks.csv"
    f.write_text("u,v,label\n920,460,a\n100,900,b\n")
    rows = photo.to_arena(f, corners, W, H)
    assert [r["label"] for r in rows] == ["a", "b"]
    assert float(rows[0]["x"]) == pytest.approx(W / 2, abs=1e-4)
    assert float(rows[0]["y"]) == pytest.approx(H / 2, abs=1e-4)
    assert (float(rows[1]["x"]), float(rows[1]["y"])) == pytest.approx((0, 0), abs=1e-6)


def test_a_puck_outside_the_screen_corners_is_bad_input_naming_its_line(tmp_path):
    corners = np.array([[100, 900], [1740, 900], [1740, 20], [100, 20]], float)
    f = tmp_path / "pucks.csv"
    f.write_text("u,v\n920,460\n1900,460\n")
    with pytest.raises(common.InputError) as e:
        photo.to_arena(f, corners, W, H)
    assert e.value.field == "line 3" and "off the screen" in e.value.what


def test_corners_out_of_order_are_refused():
    with pytest.raises(common.InputError):
        photo.parse_corners("100,900,1740,20,1740,900,100,20")  # a bow tie
    with pytest.raises(common.InputError):
        photo.parse_corners("100,900,1740,900")
