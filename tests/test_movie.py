"""Movie 3 (a cut through the middle of the cell during one pulse): the per-frame hook of run_pulse leaves
the pulse's bits alone, the slab holds exactly the grains inside it at each recorded frame, the movie is
an H.264 MP4 with one video frame per recorded frame, the movie section of the config is checked, and the
target `movie` plans its jobs (and the default target none of them). The pulses run on a 120-grain pile
(about 3 s with the numba cache warm)."""

import numpy as np
import pytest
import xarray as xr

from grains import config as grains_config
from grains import resources, stages
from grains.analysis import fluidized
from grains.dem.integrate import Simulation
from grains.dem.packing import rainfall
from grains.dem.params import DEMParams, RainParams, RestCriterion
from grains.dem.state import GrainState
from grains.errors import ConfigError
from grains.figures import movie3
from grains.pulses.movie import movie_pulse
from grains.pulses.protocol import PulseProtocol, run_pulse
from tests.test_cf import cf_check, offline  # noqa: F401 (the fixture)
from tests.workflow.test_configs import dry_run
from tests.workflow.tiny import ROOT, copy_repo, planned

DEM = {"grains": {"n": 120}, "box": {"L_x": 5.0, "L_y": 5.0, "L_z": 12.0}}
PULSES = {"T_on": 1.0, "min_off": 0.3, "rest": {"max_speed": 5.0e-2, "ke_per_grain": 1.0e-5, "max_time": 30.0}}
P_DEM, STRIDE, HALF_WIDTH = 5.0, 3, 0.6     # T_on = 50 frames: switch-off is not a multiple of the stride
TINY = ROOT / "tests" / "tiny" / "config" / "config.yaml"


@pytest.fixture(scope="module")
def packing():
    """120 grains rained into a 5 x 5 x 12 box and settled (as tests/pulses/test_pulses.py)."""
    sim = rainfall(DEMParams.from_dict(DEM), RainParams(layer=4.0),
                   RestCriterion(max_speed=1.0e-2, ke_per_grain=1.0e-6), seed=3, threads=1)
    return sim.state().to_dataset()


def _pulse(packing, keep: dict | None = None):
    """run_pulse (P_DEM = 5 unjams this pile) with the focal-plane field and the trace, and with ``keep``
    a hook that keeps every frame there, {k: (force_on, positions of all grains)}; (result, sim, field)."""
    params = DEMParams.from_dict(DEM)
    sim = Simulation(params, GrainState.from_dataset(packing), threads=1)
    proto = PulseProtocol.from_dict(PULSES)
    field = fluidized.PlaneField(params.box.lower, params.box.upper, proto.cell, proto.half_width)

    def hook(k, force_on):
        keep[k] = (force_on, sim.x.copy())

    out = run_pulse(sim, P_DEM, proto, field=field, trace=True, on_frame=None if keep is None else hook)
    return out, sim, field


@pytest.fixture(scope="module")
def every_frame(packing):
    """The pulse with the hook that keeps every frame: (result, sim, field, {k: (force_on, x)})."""
    seen = {}
    return (*_pulse(packing, seen), seen)


@pytest.fixture(scope="module")
def slab(packing):
    return movie_pulse(packing, DEM, PULSES, P_DEM, STRIDE, HALF_WIDTH)


def test_run_pulse_is_the_same_bits_with_and_without_the_frame_hook(packing, every_frame):
    """A hook that reads the state changes nothing: outcome, trace, final state, clock and focal-plane field
    bit for bit as without one; it runs once per frame, k = 1, 2, ..., the force on for the T_on frames.
    Against the code before the hook, four pulses (P_DEM 2 and 5, rest_on off and on) were compared by
    hand: every output, state and field array bit for bit."""
    plain_out, plain_sim, plain_field = _pulse(packing)
    out, sim, field, seen = every_frame
    assert out.keys() == plain_out.keys()
    for key in out:
        np.testing.assert_array_equal(out[key], plain_out[key], err_msg=key)
    for name in ("x", "v", "w", "f", "tq"):
        np.testing.assert_array_equal(getattr(sim, name), getattr(plain_sim, name), err_msg=name)
    assert (sim.t, sim.step) == (plain_sim.t, plain_sim.step)
    for name in ("sum_v", "count", "fluid"):
        np.testing.assert_array_equal(getattr(field, name), getattr(plain_field, name), err_msg=name)
    on_frames = PulseProtocol.from_dict(PULSES).on_frames
    assert sorted(seen) == list(range(1, out["t"].size + 1))
    assert [seen[k][0] for k in sorted(seen)] == [k <= on_frames for k in sorted(seen)]
    assert out["unjammed"]


def test_the_slab_holds_exactly_the_grains_inside_it_at_each_frame(packing, slab, every_frame):
    """Frame 0 is the packing at rest (displacement 0, force off), then every STRIDE-th frame, switch-off
    and the last frame; at each, the grains with finite values are exactly those with |x| < HALF_WIDTH in
    the same pulse run with a hook that keeps every frame, at their positions there, and the displacement
    is the distance from frame 0."""
    out, _, _, seen = every_frame
    on_frames, n = PulseProtocol.from_dict(PULSES).on_frames, out["t"].size
    expected = sorted({0, on_frames, n} | set(range(STRIDE, n + 1, STRIDE)))
    assert slab.frame.values.tolist() == expected
    x_rest = packing.x.values
    grain = slab.grain.values
    for i, k in enumerate(expected):
        force_on, x = (False, x_rest) if k == 0 else seen[k]
        inside = np.flatnonzero(np.abs(x[:, 0]) < HALF_WIDTH)
        here = grain[np.isfinite(slab.y.values[i])]
        np.testing.assert_array_equal(here, inside, err_msg=f"frame {k}")
        cols = np.searchsorted(grain, inside)
        for axis, name in enumerate("xyz"):
            np.testing.assert_array_equal(slab[name].values[i, cols], x[inside, axis])
        np.testing.assert_allclose(slab.displacement.values[i, cols],
                                   np.linalg.norm(x[inside] - x_rest[inside], axis=1), rtol=0, atol=1e-12)
        assert slab.force_on.values[i] == force_on
        assert slab.time.values[i] == (0.0 if k == 0 else out["t"][k - 1])
    first = slab.displacement.values[0]
    assert np.all(first[np.isfinite(first)] == 0.0)
    assert np.isnan(slab.displacement.values).any()      # some grain crossed the slab's faces
    assert slab.unjammed.values == 1 and float(slab.P_DEM) == P_DEM


def test_the_slab_file_passes_the_cf_checker(slab, tmp_path, offline):  # noqa: F811
    from grains import io

    path = io.write(slab, tmp_path / "movies" / "slab.nc")
    failures, _ = cf_check(path, tmp_path)
    assert not failures, "\n".join(failures)


def synthetic_slab(n_frames: int = 6, n_grains: int = 12) -> xr.Dataset:
    """A slab in the layout of grains.pulses.movie: grains rising, one in three outside the slab at odd
    frames, the force on for the first half."""
    rng = np.random.default_rng(1)
    y0, z0 = rng.uniform(-2.0, 2.0, n_grains), rng.uniform(0.5, 5.0, n_grains)
    t = np.arange(n_frames) * 0.06
    y = np.tile(y0, (n_frames, 1))
    z = z0 + 0.3 * t[:, None]
    y[1::2, ::3] = np.nan
    z[np.isnan(y)] = np.nan
    dims = ("frame", "grain")
    return xr.Dataset(
        {"y": (dims, y), "z": (dims, z), "displacement": (dims, z - z0), "speed": (dims, 0.3 + 0.0 * z),
         "force_on": ("frame", (np.arange(n_frames) < n_frames // 2).astype("i1")),
         "radius": ("grain", rng.uniform(0.4, 0.6, n_grains))},
        coords={"frame": ("frame", 3 * np.arange(n_frames)), "time": ("frame", t), "L_y": 5.0, "L_z": 12.0,
                "sigma_y": 1.0, "sigma_z": 2.5, "z0": 0.0, "P_DEM": 5.0, "slab_half_width": 0.6})


@pytest.mark.parametrize("colour", ["displacement", "speed"])
def test_the_movie_is_an_h264_mp4_with_one_video_frame_per_recorded_frame(tmp_path, colour):
    """An MP4 (ftyp box, H.264, yuv420p, sides multiples of 16) that decodes to as many frames as the slab
    has, the still a PNG; nothing else is left in the folder (temporary names renamed)."""
    import imageio_ffmpeg

    slab = synthetic_slab()
    movie, still = tmp_path / "movie3.mp4", tmp_path / "movie3_frame.png"
    assert movie3.render(slab, movie, still, colour, fps=10) == slab.sizes["frame"]
    head = movie.read_bytes()[:12]
    assert head[4:8] == b"ftyp"
    frames = imageio_ffmpeg.read_frames(str(movie))
    meta = next(frames)
    assert meta["codec"] == "h264" and meta["pix_fmt"].startswith("yuv420p") and meta["fps"] == 10
    assert all(side % 16 == 0 for side in meta["size"])
    assert sum(1 for _ in frames) == slab.sizes["frame"]
    assert still.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["movie3.mp4", "movie3_frame.png"]


def test_the_still_is_the_frame_at_switch_off():
    slab = synthetic_slab(n_frames=6)
    assert movie3.still_frame(slab) == 2
    assert movie3.still_frame(slab.assign(force_on=slab.force_on * 0)) == 5


def _tiny_with(tmp_path, text: str) -> dict:
    (tmp_path / "my.yaml").write_text(text)
    return grains_config.load(TINY, tmp_path / "my.yaml")


def test_the_movie_section_defaults_to_the_strongest_single_case_and_is_checked(tmp_path):
    """Left out, the movie shows the single.cases entry of largest P_DEM (tiny: strong, paper.yaml: P150 =
    15, the analog of the paper's Movie 3 at 11); a case that is no single.cases entry, a colour, a stride
    or a width out of range is refused naming the key and what is allowed."""
    cfg = grains_config.load(TINY)
    assert cfg["movie"] == {"case": "strong", "stride": 2, "half_width": 0.5, "colour": "displacement", "fps": 25}
    assert grains_config.load(ROOT / "config" / "paper.yaml")["movie"]["case"] == "P150"
    assert _tiny_with(tmp_path, "movie: {case: weak}\n")["movie"]["case"] == "weak"
    with pytest.raises(ConfigError) as info:
        _tiny_with(tmp_path, "movie: {case: nope}\n")
    assert "movie.case = 'nope': must be one of single.cases = ['strong', 'weak']" in str(info.value)
    with pytest.raises(ConfigError) as info:
        _tiny_with(tmp_path, "movie: {colour: red, stride: 0, half_width: 0.0}\n")
    text = str(info.value)
    assert "3 errors" in text and "movie.colour = 'red'" in text and "'displacement', 'speed'" in text
    assert "movie.stride = 0" in text and "movie.half_width = 0.0" in text


def test_the_stages_split_the_pulse_from_its_drawing():
    """The pulse's params hold the case, its amplitude, the stride and the slab, not how it is drawn, so
    a new colour or frame rate redraws the movie without rerunning the pulse; both stages are subcommands."""
    cfg = grains_config.load(TINY)
    pulse = stages.stage("movie-pulse").params(cfg, seed=1)
    assert pulse["movie"] == {"case": "strong", "P_DEM": 3.0, "stride": 2, "half_width": 0.5}
    assert stages.stage("movie").params(cfg) == {"movie": {"colour": "displacement", "fps": 25}}
    from tests.test_docs import cli_subcommands

    assert {"movie-pulse", "movie"} <= cli_subcommands()
    # frame 0, (T_on 0.5 + rest.max_time 30) / frame 0.02 / stride 2 = 763 frames, switch-off and the last
    assert resources.movie_frames(cfg) == 766


@pytest.mark.slow
def test_the_target_movie_plans_its_jobs_and_the_default_target_only_where_it_publishes(tmp_path):
    """`movie` plans the pulse and the drawing; the default target makes them only where the config
    publishes (the movie's frame is a committed picture): the tiny config does, without its publish
    section it does not."""
    repo = copy_repo(tmp_path, TINY)
    jobs = planned(dry_run(repo, ["--cores", "1", "movie"]))
    assert jobs == {"make_packing": 1, "run_movie_pulse": 1, "make_movie": 1, "movie": 1}
    assert {"run_movie_pulse", "make_movie"} <= set(planned(dry_run(repo, ["--cores", "1"])))
    config = repo / "config" / "config.yaml"
    config.write_text("\n".join(line for line in config.read_text().splitlines() if not line.startswith("publish:")))
    assert not {"run_movie_pulse", "make_movie", "movie"} & set(planned(dry_run(repo, ["--cores", "1"])))