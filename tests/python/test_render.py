"""render() against the PNG frames `stringnet run --render` writes at the same times."""
import numpy as np
import pytest

import stringnet
from conftest import cli_run

SIZE = {"render.width": 320, "render.height": 180, "render.fps": 10, "time.t_max": 6}


def read_png(path):
    image = pytest.importorskip("matplotlib.image", reason="needs python3-matplotlib")
    return np.rint(image.imread(str(path))[:, :, :3] * 255).astype(np.uint8)


@pytest.mark.skipif(not stringnet.render_available, reason="built without OSMesa")
def test_render_equals_png_frames(paper, tmp_path):
    sets = [a for k, v in SIZE.items() for a in ("--set", f"{k}={v}")]
    run = cli_run(tmp_path / "run", "--render", *sets)
    sc = stringnet.load_scenario(paper, overrides=SIZE)
    sim = stringnet.Simulation(sc)
    ticks_per_frame = round(1 / (sc.document["render"]["fps"] * sc.dt))
    for frame in (0, 10, 35):  # t = 0, 1 and 3.5 s: all in the gathering phase
        sim.step(frame * ticks_per_frame - round(sim.time / sc.dt))
        ours = sim.render()
        assert ours.dtype == np.uint8 and ours.shape == (180, 320, 3)
        png = read_png(run / "frames" / "1-gathering" / f"frame_{frame:05d}.png")
        assert np.array_equal(ours, png), f"frame {frame} differs"
    # Another size is drawn too (its own camera); odd sizes are refused.
    assert sim.render(width=64, height=48).shape == (48, 64, 3)
    with pytest.raises(ValueError):
        sim.render(width=63, height=48)
