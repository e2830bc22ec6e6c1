"""Studies (``tireshell sweep``): values of single command lines, resume, Dask, failures, errors.

Each check compares a study with something it must equal: the command line run on its own at a
sampled case (exactly, as the same JSON), an uninterrupted run of the same study, the same study
on a Dask ``LocalCluster``, and the one-line error the console script prints.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from tireshell import ParameterError, sweep
from tireshell.cli import main
from tireshell.cli.study.file import load_study
from tireshell.cli.study.sweep import StudyInterrupted, run_sweep
from tireshell.studies.design import Chunking, Design, Draw, Sample, chunk_shape
from tireshell.studies.results import OK
from tireshell.studies.runner import run_study
from tireshell.studies.store import MemoryStore, ZarrStore

PATCH = {
    "command": "patch",
    "inputs": {"radius": "14.43in", "K": 336},
    "grid": {
        "deflection": {"linspace": ["0in", "20in", 11]},  # beyond the radius: refused
        "K": {"logspace": [1, 4, 4]},
    },
}
CONTACT = {
    "command": "contact",
    "inputs": {"radius": "14.43in", "K": 336, "nodes": 512},
    "grid": {
        "deflection": {"linspace": ["0.5in", "2in", 4]},
        "surface": {"values": ["flat", "drum"]},
    },
    "sample": {"n": 3, "seed": 7, "drum-radius": {"uniform": ["0.8m", "1.7m"]}},
}


def cli(capsys: pytest.CaptureFixture[str], tokens: list[str]) -> tuple[int, dict, str]:
    code = main([*tokens, "--json"])
    out, err = capsys.readouterr()
    return code, (json.loads(out) if code == 0 else {}), err.strip()


def case_tokens(dataset: xr.Dataset, study: dict, index: dict[str, int]) -> list[str]:
    """The command line of one case, written as a user would: the study's inputs and SI values."""
    tokens = [study["command"]]
    case = dataset.isel(index)
    varied = {str(c) for c in dataset.coords if str(c) != "sample"}
    for key, value in study["inputs"].items():
        if key.replace("-", "_") not in varied:
            tokens += [f"--{key}", str(value)]
    for name in sorted(varied):
        if name == "drum_radius" and case.surface.values.item() != "drum":
            continue  # a case is given only its own surface's options
        value = case[name].values.item()
        tokens += [
            f"--{name.replace('_', '-')}",
            repr(value) if isinstance(value, float) else str(value),
        ]
    return tokens


def assert_case_is_the_command_line(capsys, dataset, study, index):
    code, payload, err = cli(capsys, case_tokens(dataset, study, index))
    case = dataset.isel(index)
    if code != 0:
        assert str(case.status.values) == err  # the very line the console script prints
        assert all(np.isnan(case[v].values) for v in dataset.data_vars if v != "status")
        return
    assert str(case.status.values) == OK
    numbers = {
        k: v for k, v in payload.items() if isinstance(v, float | int) and not isinstance(v, bool)
    }
    compared = 0
    for key, value in numbers.items():
        if key in dataset.data_vars:
            assert float(case[key].values) == pytest.approx(value, rel=1e-13, abs=1e-300), key
            compared += 1
    assert compared >= 5


def test_a_vectorised_study_gives_the_command_lines_values_and_errors(capsys):
    dataset = sweep(PATCH, workers=1)
    assert dict(dataset.sizes) == {"deflection": 11, "K": 4}
    assert dataset.deflection.attrs["units"] == "m" and dataset.K.attrs["units"] == "1"
    assert dataset.patch_length_m.attrs["units"] == "m"
    status = dataset.status.values
    assert (status[dataset.deflection.values >= 14.43 * 0.0254] != OK).all()
    assert (status[dataset.deflection.values < 14.43 * 0.0254] == OK).all()
    for index in ({"deflection": 0, "K": 0}, {"deflection": 3, "K": 2}, {"deflection": 9, "K": 3}):
        assert_case_is_the_command_line(capsys, dataset, PATCH, index)


def test_a_study_run_case_by_case_with_draws_gives_the_command_lines_values(capsys):
    dataset = sweep(CONTACT, workers=1)
    assert dict(dataset.sizes) == {"deflection": 4, "surface": 2, "sample": 3}
    assert dataset.drum_radius.dims == ("sample",)
    flat = dataset.sel(surface="flat")
    assert (flat.status.values == OK).all()  # the drum's radius is not given to the flat road
    loads = flat.load_parameter
    assert (loads.max("sample") == loads.min("sample")).all()  # the same case three times
    on_drum = dataset.sel(surface="drum").load_parameter.isel(deflection=slice(1, None))
    assert (on_drum.std("sample") > 0).all()  # a patch (not a point) feels the drum's radius
    for index in (
        {"deflection": 1, "surface": 1, "sample": 2},
        {"deflection": 3, "surface": 1, "sample": 0},
        {"deflection": 0, "surface": 0, "sample": 1},
    ):
        assert_case_is_the_command_line(capsys, dataset, CONTACT, index)


STRESS = {
    "command": "stress",
    "inputs": {"radius": "14.43in", "thickness": "0.3in", "modulus": "3e4psi"},
    "grid": {
        "deflection": {"linspace": ["0.1in", "16in", 5]},  # the last beyond the radius
        "pressure": {"values": ["10psi", "24psi", "60psi"]},
    },
}
MODES = {
    "command": "modes",
    "inputs": {
        "radius": "14.43in",
        "thickness": "0.3in",
        "width": "6in",
        "modulus": "3e4psi",
        "density": 1100,
        "max-order": 6,
        "damping": "2kPa*s",
        "speed": "10m/s",
    },
    "grid": {
        "K": {"logspace": [1, 4, 7]},
        "pressure": {"values": ["-3psi", "0psi", "24psi"]},  # refused: < 0, and buckled
    },
}


@pytest.mark.parametrize("study", [STRESS, MODES, PATCH], ids=["stress", "modes", "patch"])
def test_a_vectorised_chunk_equals_its_cases_one_by_one(study):
    from tireshell.studies.results import ChunkResult

    whole = sweep(study, workers=1)
    loaded = load_study(study)
    kernel = loaded.kernel()
    shape = loaded.design.shape
    cases = loaded.design.cases(tuple(slice(0, n) for n in shape))
    statuses = set()
    for i in range(loaded.design.size):
        single = ChunkResult(np.full(1, "", dtype=object))
        kernel._one(0, {k: v[i] for k, v in cases.items()}, single)
        where = np.unravel_index(i, shape)
        assert whole.status.values[where] == single.status[0]
        statuses.add(single.status[0] == OK)
        for name, values in single.values.items():  # to the last bits (SIMD may round apart)
            assert float(whole[name].values[where]) == pytest.approx(values[0], rel=1e-14), name
    assert statuses == {True, False}  # both refused and answered cases were compared


def test_latin_hypercube_draws_fill_each_stratum_once_and_follow_the_seed():
    draws = (
        Draw("thickness", "--thickness", "uniform", (0.007, 0.008), "m"),
        Draw("modulus", "--modulus", "normal", (2e8, 1e7), "Pa"),
    )
    values = Sample(50, 3, "lhs", draws).values()
    strata = np.floor((values["thickness"] - 0.007) / 0.001 * 50).astype(int)
    assert sorted(strata) == list(range(50))
    from scipy.special import ndtr

    u = ndtr((values["modulus"] - 2e8) / 1e7)  # back to the uniform: one per stratum too
    assert sorted(np.floor(u * 50).astype(int)) == list(range(50))
    again = Sample(50, 3, "lhs", draws).values()
    assert np.array_equal(again["modulus"], values["modulus"])
    assert not np.array_equal(Sample(50, 4, "lhs", draws).values()["modulus"], values["modulus"])


def test_chunks_tile_the_result_exactly():
    for shape, target in (((7, 2, 5), 4), ((3,), 10), ((4, 3, 2), 5), ((1000, 1000), 65536)):
        chunking = Chunking(shape, chunk_shape(shape, target))
        seen = np.zeros(shape, dtype=int)
        for i in range(chunking.count):
            seen[chunking.region(i)] += 1
            size = math.prod(s.stop - s.start for s in chunking.region(i))
            assert size <= max(target, 1)
        assert (seen == 1).all()


def _interrupt_after(chunks: int):
    calls = {"n": 0}

    def progress(done: int, total: int) -> None:
        calls["n"] += 1
        if calls["n"] > chunks:  # the first call reports the chunks done before
            raise KeyboardInterrupt

    return progress


@pytest.mark.parametrize("suffix", [".zarr", ".nc"])
def test_an_interrupted_study_resumes_to_the_uninterrupted_result(tmp_path, suffix):
    study = {**CONTACT, "output": str(tmp_path / f"run{suffix}")}
    whole = sweep({**CONTACT, "output": str(tmp_path / f"whole{suffix}")}, workers=1).load()
    with pytest.raises(StudyInterrupted, match="--resume"):
        run_sweep(study, workers=1, progress=_interrupt_after(5))
    store = Path(study["output"]) if suffix == ".zarr" else tmp_path / "run.nc.partial.zarr"
    done = ZarrStore.reopen(store, *_layout(study), load_study(study).description).done()
    assert 0 < len(done) < 24
    with pytest.raises(ParameterError, match="--resume"):
        sweep(study, workers=1)  # not over the interrupted run without --resume
    resumed = run_sweep(study, workers=1, resume=True)
    assert resumed.run.resumed == len(done)  # 1 case per chunk here
    xr.testing.assert_identical(resumed.dataset.load(), whole)


def _layout(study: dict) -> tuple[Design, Chunking]:
    from tireshell.cli.study.sweep import chunk_target

    s = load_study(study)
    return s.design, Chunking(s.design.shape, chunk_shape(s.design.shape, chunk_target(s)))


def test_a_half_written_chunk_is_run_again(tmp_path):
    study = {**CONTACT, "output": str(tmp_path / "half.zarr")}
    design, chunking = _layout(study)
    store = ZarrStore.create(Path(study["output"]), design, chunking, load_study(study).description)
    kernel = load_study(study).kernel()
    store.write(0, kernel(design.cases(chunking.region(0))))
    garbage = kernel(design.cases(chunking.region(1)))
    for values in garbage.values.values():
        values[:] = -1.0
    region = chunking.region(1)
    block = tuple(s.stop - s.start for s in region)
    for name, values in garbage.values.items():
        if name in store.group:
            store.group[name][region] = values.reshape(block)
    store.consolidate()
    assert set(store.done()) == {0}
    resumed = run_sweep(study, workers=1, resume=True)
    assert resumed.run.resumed == 1
    xr.testing.assert_identical(resumed.dataset.load(), sweep(CONTACT, workers=1))


def test_a_resumed_store_must_hold_the_same_study(tmp_path):
    study = {**PATCH, "output": str(tmp_path / "a.zarr")}
    sweep(study, workers=1)
    other = {**study, "inputs": {"radius": "15in", "K": 336}}
    with pytest.raises(ParameterError, match="another"):
        sweep(other, workers=1, resume=True)
    (tmp_path / "not.zarr").mkdir()
    with pytest.raises(ParameterError, match="written by tireshell sweep"):
        sweep({**PATCH, "output": str(tmp_path / "not.zarr")}, workers=1, resume=True)


@pytest.fixture(scope="module")
def cluster():
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0"
    ) as local:
        yield local


def test_a_local_cluster_gives_the_result_of_this_process(cluster, tmp_path):
    here = sweep(CONTACT, workers=1).load()
    there = sweep(
        {**CONTACT, "output": str(tmp_path / "c.zarr")}, scheduler=cluster.scheduler_address
    )
    xr.testing.assert_identical(there.load().assign_attrs(here.attrs), here)
    vectorised = sweep(PATCH, scheduler=cluster.scheduler_address).load()
    xr.testing.assert_identical(vectorised, sweep(PATCH, workers=1).load())
    own = run_sweep(CONTACT, workers=2)  # a local cluster of its own, its workers deaf to Ctrl-C
    assert own.workers == 2
    xr.testing.assert_identical(own.dataset.load(), here)


class KillingKernel:
    """Kills its worker process the first time it runs chunk 0 (a marker file says so)."""

    def __init__(self, kernel, marker: str):
        self.kernel, self.marker = kernel, marker

    def __call__(self, cases):
        if not os.path.exists(self.marker):
            Path(self.marker).write_text("killed")
            os._exit(1)
        return self.kernel(cases)


def test_a_killed_worker_does_not_change_the_result(cluster, tmp_path):
    import cloudpickle
    from distributed import Client

    cloudpickle.register_pickle_by_value(__import__(__name__))  # the workers cannot import tests
    study = load_study(CONTACT)
    design, chunking = _layout(CONTACT)
    store = MemoryStore(design, chunking, study.description)
    killing = KillingKernel(study.kernel(), str(tmp_path / "marker"))
    with Client(cluster) as client:
        run = run_study(design, chunking, killing, store, client)
    assert (tmp_path / "marker").exists()
    assert run.cases == design.size
    xr.testing.assert_identical(store.dataset(), sweep(CONTACT, workers=1))


@pytest.mark.parametrize(
    ("change", "key"),
    [
        ({"command": "transmogrify"}, "study command"),
        ({"command": "sweep"}, "study command"),
        ({"grid": {}}, "study [grid]"),
        ({"grid": {"deflection": {"values": []}}}, "study [grid] deflection values"),
        ({"grid": {"wobble": {"values": [1, 2]}}}, "study [grid] wobble"),
        ({"inputs": {"radius": "14.43psi", "K": 336}}, "study [inputs] radius"),
        (
            {"grid": {"deflection": {"linspace": ["1in", "2lbf", 3]}}},
            "study [grid] deflection linspace",
        ),
        (
            {
                "grid": {
                    "deflection": {"linspace": ["1in", "2in", 10_000_000]},
                    "K": {"logspace": [1, 3, 11]},
                }
            },
            "study [grid]",
        ),
        (
            {"command": "contact", "grid": {"surface": {"values": ["ice"]}}},
            "study [grid] surface values",
        ),
        ({"sample": {"n": 0, "K": {"uniform": [1, 2]}}}, "study [sample] n"),
        (
            {"sample": {"n": 4, "radius": {"normal": ["14in", "-1in"]}}},
            "study [sample] radius normal",
        ),
        ({"inputs": {"radius": "14.43in", "K": 336, "plot": "x.png"}}, "study [inputs] plot"),
        ({"output": "study.csv"}, "study output"),
        ({"colour": "red"}, "study colour"),
    ],
)
def test_a_bad_study_is_refused_naming_its_key(change, key):
    with pytest.raises(ParameterError) as caught:
        load_study({**PATCH, **change})
    assert str(caught.value).startswith(f"{key} = "), str(caught.value)


def test_a_missing_required_option_is_refused_before_any_case():
    from tireshell.cli.contact_options import CommandError

    with pytest.raises(CommandError, match="--radius"):
        load_study({"command": "patch", "grid": {"K": {"values": [100, 300]}}})


def test_the_command_line_runs_resumes_and_plots(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    Path("s.toml").write_text(
        'command = "patch"\noutput = "s.zarr"\n[inputs]\nradius = "14.43in"\n'
        '[grid]\ndeflection = { linspace = ["0.5in", "2in", 7] }\n'
        "K = { values = [100, 336, 1000] }\n"
    )
    code, summary, _ = cli(capsys, ["sweep", "s.toml", "--workers", "1"])
    assert code == 0 and summary["cases"] == 21 and summary["failed"] == 0
    assert {"cases", "failed", "seconds", "output"} <= set(summary)
    code, _, err = cli(capsys, ["sweep", "s.toml", "--workers", "1"])
    assert code == 2 and "--resume" in err
    code, again, _ = cli(capsys, ["sweep", "s.toml", "--workers", "1", "--resume"])
    assert code == 0 and again["resumed_cases"] == 21
    code, plotted, _ = cli(
        capsys, ["plot", "s.zarr", "--x", "deflection", "--y", "patch_length_m", "--hue", "K"]
    )
    assert code == 0 and plotted["kind"] == "lines" and Path(plotted["plot"]).stat().st_size > 0
    code, heat, _ = cli(
        capsys, ["plot", "s.zarr", "--x", "K", "--y", "half_angle_rad", "--out", "h.svg"]
    )
    assert code == 0 and heat["kind"] == "heatmap" and Path("h.svg").exists()
    code, _, err = cli(capsys, ["plot", "s.zarr", "--x", "deflection", "--y", "load_N"])
    assert code == 2 and err.startswith("tireshell plot: error: --y = 'load_N'")
    code, _, err = cli(capsys, ["sweep", "s.toml", "--workers", "0"])
    assert code == 2 and "--workers" in err


def test_ctrl_c_keeps_the_chunks_and_says_how_to_go_on(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    Path("c.toml").write_text(
        'command = "contact"\noutput = "c.zarr"\n[inputs]\nradius = "14.43in"\nK = 336\n'
        "nodes = 512\n"
        '[grid]\ndeflection = { linspace = ["0.5in", "2in", 6] }\n'
    )
    import tireshell.studies.runner as runner

    original = runner._size
    calls = {"n": 0}

    def interrupting(chunking, index):
        calls["n"] += 1
        if calls["n"] == 9:  # after a few chunks are written
            raise KeyboardInterrupt
        return original(chunking, index)

    monkeypatch.setattr(runner, "_size", interrupting)
    code = main(["sweep", "c.toml", "--workers", "1"])
    err = capsys.readouterr().err
    assert code == 130 and "--resume" in err and "c.zarr" in err
    monkeypatch.setattr(runner, "_size", original)
    code, summary, _ = cli(capsys, ["sweep", "c.toml", "--workers", "1", "--resume"])
    assert code == 0 and 0 < summary["resumed_cases"] < 6 and summary["failed"] == 0


hypothesis = pytest.importorskip("hypothesis")
st = hypothesis.strategies

_ANY_VALUE = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**12), 10**12),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from(["1in", "-2in", "3psi", "flat", "drum", "1e400m", "", "x", "0.5in", "12"]),
    st.lists(st.sampled_from([1, "1in", "flat", True, 2.5]), max_size=4),
)
_SPEC = st.one_of(
    _ANY_VALUE,
    st.dictionaries(
        st.sampled_from(["values", "linspace", "logspace", "geomspace", "uniform", "normal"]),
        _ANY_VALUE,
        max_size=2,
    ),
)
_KEYS = st.sampled_from(
    ["radius", "deflection", "K", "surface", "drum-radius", "nodes", "json", "plot", "tire", "x"]
)


@hypothesis.given(
    command=st.sampled_from(["patch", "contact", "stress", "modes", "sweep", "nope", 3]),
    inputs=st.dictionaries(_KEYS, _ANY_VALUE, max_size=4),
    grid=st.dictionaries(_KEYS, _SPEC, max_size=3),
    sample=st.one_of(
        st.none(),
        st.dictionaries(st.sampled_from(["n", "seed", "method", "K", "radius"]), _SPEC, max_size=4),
    ),
)
@hypothesis.settings(max_examples=300)
def test_any_study_is_read_or_refused_by_name(command, inputs, grid, sample):
    from tireshell.cli.contact_options import CommandError

    study = {"command": command, "inputs": inputs, "grid": grid}
    if sample is not None:
        study["sample"] = sample
    try:
        loaded = load_study(study)
    except (ParameterError, CommandError) as exc:
        assert str(exc).startswith("study")
        return
    assert 1 <= loaded.design.size <= 10**8


def test_the_command_line_names_a_bad_study_file_scheduler_or_store(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, _, err = cli(capsys, ["sweep", "missing.toml"])
    assert code == 2 and err.startswith("tireshell sweep: error: study = 'missing.toml'")
    Path("bad.toml").write_text('command = "patch"\n[grid\n')
    code, _, err = cli(capsys, ["sweep", "bad.toml"])
    assert code == 2 and "valid TOML" in err
    Path("unit.toml").write_text(
        'command = "patch"\n[inputs]\nradius = "14.43in"\nK = 336\n'
        '[grid]\ndeflection = { values = ["1psi"] }\n'
    )
    code, _, err = cli(capsys, ["sweep", "unit.toml", "--workers", "1"])
    assert code == 2 and err.startswith(
        "tireshell sweep: error: unit.toml [grid] deflection values"
    )
    Path("good.toml").write_text(
        'command = "patch"\n[inputs]\nradius = "14.43in"\nK = 336\n'
        '[grid]\ndeflection = { values = ["1in"] }\n'
    )
    code, _, err = cli(capsys, ["sweep", "good.toml", "--scheduler", "not an address"])
    assert code == 2 and err.startswith("tireshell sweep: error: --scheduler = 'not an address'")
    assert not Path("good.zarr").exists()  # refused before the store is made
    code, _, err = cli(capsys, ["plot", "missing.zarr", "--x", "K", "--y", "load_N"])
    assert code == 2 and "study = 'missing.zarr'" in err


def test_a_study_without_output_is_kept_beside_on_the_command_line(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    Path("lengths.toml").write_text(
        'command = "patch"\n[inputs]\nradius = "14.43in"\nK = 336\n'
        '[grid]\ndeflection = { values = ["1in", "2in"] }\n'
    )
    code, summary, _ = cli(capsys, ["sweep", "lengths.toml", "--workers", "1"])
    assert code == 0 and summary["output"] == "lengths.zarr"
    stored = xr.open_zarr("lengths.zarr")
    assert stored.patch_length_m.values[0] == pytest.approx(0.2032, rel=2e-4)  # the report's 8 in


def test_hostile_study_files_and_plot_options_are_refused_by_name(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    Path("binary.toml").write_bytes(b"\xff\xfe\x00garbage")
    Path("folder.toml").mkdir()
    Path("huge.toml").write_text("# " + "x" * (1 << 21))
    for name, expected in (
        ("binary.toml", "UTF-8"),
        ("folder.toml", "a TOML file"),
        ("huge.toml", "at most"),
    ):
        code, _, err = cli(capsys, ["sweep", name])
        assert code == 2 and expected in err and err.count("\n") == 0, err
    sweep({**PATCH, "output": "p.zarr"}, workers=1)
    for at, expected in (
        ("K=abc", "--at = 'K=abc'"),
        ("K=nan", "--at = 'K=nan'"),
        ("colour=red", "--at = 'colour'"),
        ("K", "--at = 'K'"),
    ):
        code, _, err = cli(
            capsys, ["plot", "p.zarr", "--x", "deflection", "--y", "patch_length_m", "--at", at]
        )
        assert code == 2 and err.startswith(f"tireshell plot: error: {expected}"), err
    code, heat, _ = cli(capsys, ["plot", "p.zarr", "--x", "deflection", "--y", "patch_length_m"])
    assert code == 0 and heat["kind"] == "heatmap"  # K varies too, and no --hue
    sweep({**CONTACT, "output": "c.zarr"}, workers=1)
    code, _, err = cli(capsys, ["plot", "c.zarr", "--x", "deflection", "--y", "load_parameter"])
    assert code == 2 and err.startswith("tireshell plot: error: --at = 'surface, sample varying'")
    code, dots, _ = cli(
        capsys, ["plot", "c.zarr", "--x", "drum_radius", "--y", "load_parameter", "--hue",
                 "deflection", "--at", "surface=drum"],
    )  # fmt: skip
    assert code == 0 and dots["kind"] == "scatter"
    code, _, err = cli(capsys, ["plot", "p.zarr", "--x", "nope", "--y", "patch_length_m"])
    assert code == 2 and err.startswith("tireshell plot: error: --x = 'nope'")


def test_a_refused_case_shows_the_value_as_typed_in_the_study(capsys):
    dataset = sweep(MODES, workers=1)
    status = str(dataset.status.sel(pressure=-3 * 6894.757293168361, method="nearest")[0].values)
    code, _, err = cli(capsys, [*_modes_tokens(), "--pressure", "-3psi"])
    assert code == 2 and status == err  # the single command line typed the same way
    assert "-3psi (-20684.3 Pa)" in status


def _modes_tokens() -> list[str]:
    tokens = ["modes", "--K", "10.0"]
    for key, value in MODES["inputs"].items():
        tokens += [f"--{key}", str(value)]
    return tokens


def test_a_scheduler_that_does_not_answer_leaves_no_store(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    study = {**PATCH, "output": "s.zarr"}
    with pytest.raises(ParameterError, match="scheduler"):
        sweep(study, scheduler="tcp://127.0.0.1:9")  # the discard port: nobody listens
    assert not Path("s.zarr").exists()


# The review's findings: each a case that once went wrong.


def test_a_tire_file_study_gives_each_case_its_own_derived_values(capsys, tmp_path, monkeypatch):
    import shutil

    monkeypatch.chdir(tmp_path)
    shutil.copy(Path(__file__).parents[1] / "examples" / "passenger.toml", "passenger.toml")
    study = {
        "command": "patch",
        "inputs": {"tire": "passenger.toml", "deflection": "20mm"},
        "grid": {"radius": {"values": ["300mm", "316mm", "400mm"]}},
    }
    dataset = sweep(study, workers=1)
    for i, radius in enumerate(("300mm", "316mm", "400mm")):
        _, single, _ = cli(
            capsys,
            ["patch", "--tire", "passenger.toml", "--deflection", "20mm", "--radius", radius],
        )
        assert float(dataset.patch_length_m[i]) == single["patch_length_m"]  # K from each radius


def test_input_files_are_found_from_another_working_folder(tmp_path, monkeypatch):
    import shutil

    here, elsewhere = tmp_path / "here", tmp_path / "elsewhere"
    here.mkdir()
    elsewhere.mkdir()
    shutil.copy(Path(__file__).parents[1] / "examples" / "passenger.toml", here / "a.toml")
    monkeypatch.chdir(here)
    study = load_study(
        {
            "command": "patch",
            "inputs": {"deflection": "20mm"},
            "grid": {"tire": {"values": ["a.toml"]}, "radius": {"values": ["300mm"]}},
        }
    )
    monkeypatch.chdir(elsewhere)  # a worker of a cluster runs in a folder of its own
    cases = study.design.cases((slice(0, 1), slice(0, 1)))
    assert (study.kernel()(cases).status == OK).all()


@pytest.mark.parametrize(
    "table",
    [
        {"grid": {"max-order": {"values": [2, 3]}, "max_order": {"values": [4]}}},
        {"inputs": {**MODES["inputs"], "max_order": 3}, "grid": {"K": {"values": [336]}}},
    ],
)
def test_two_keys_of_one_option_are_refused(table):
    with pytest.raises(ParameterError, match="given once"):
        load_study({**MODES, **table})


def test_a_list_option_takes_values_not_a_spacing_or_draw():
    study = {
        "command": "contact",
        "inputs": {"radius": "14.43in", "K": 336, "deflection": "1in", "cleat-height": "5mm"},
        "grid": {"cleat-positions": {"linspace": ["10cm", "20cm", 3]}},
    }
    with pytest.raises(ParameterError, match="takes a list"):
        load_study(study)
    listed = {**study, "grid": {"cleat-positions": {"values": ["10cm,30cm", "20cm"]}}}
    assert load_study(listed).design.size == 2


def test_a_store_of_other_cases_or_another_version_is_not_resumed(tmp_path, monkeypatch):
    import tireshell.studies.store as store

    study = {**CONTACT, "output": str(tmp_path / "c.zarr")}
    with pytest.raises(StudyInterrupted):
        run_sweep(study, workers=1, progress=_interrupt_after(3))
    monkeypatch.setattr(store, "_version", lambda: "9.9.9")
    with pytest.raises(ParameterError, match=r"9\.9\.9"):
        sweep(study, workers=1, resume=True)
    monkeypatch.undo()
    original = Sample.values
    monkeypatch.setattr(
        Sample, "values", lambda self: {k: v * 1.001 for k, v in original(self).items()}
    )
    with pytest.raises(ParameterError, match="coordinates differ"):
        sweep(study, workers=1, resume=True)  # another SciPy drawing other samples


def test_a_plot_fixes_no_input_it_draws(tmp_path):
    sweep({**PATCH, "output": str(tmp_path / "p.zarr")}, workers=1)
    from tireshell.plots.study import study_figure
    from tireshell.studies.store import open_study

    dataset = open_study(tmp_path / "p.zarr")
    for at in ({"deflection": "0.02"}, {"K": "100"}):
        with pytest.raises(ParameterError, match="not on the plot"):
            study_figure(dataset, "deflection", "patch_length_m", hue="K", at=at)


def test_an_output_that_cannot_be_written_is_named(tmp_path):
    with pytest.raises(ParameterError, match="study output"):
        sweep({**PATCH, "output": str(tmp_path / ("n" * 300 + ".zarr"))}, workers=1)
    with pytest.raises(ParameterError, match="study output"):
        load_study({**PATCH, "output": ".nc"})


def test_a_finished_netcdf_study_resumes_to_itself(tmp_path):
    study = {**PATCH, "output": str(tmp_path / "p.nc")}
    first = sweep(study, workers=1).load()
    again = run_sweep(study, workers=1, resume=True)
    assert again.run.resumed == again.run.cases and again.run.seconds == 0.0
    xr.testing.assert_identical(again.dataset.load(), first)


def test_a_modes_study_sizes_its_chunks_by_the_orders():
    from tireshell.cli.study.sweep import chunk_target

    few = load_study(MODES)
    many = load_study({**MODES, "inputs": {**MODES["inputs"], "max-order": 4095}})
    assert chunk_target(few) == 65536 // 7 and chunk_target(many) == 16
    rotating = load_study(
        {
            **MODES,
            "inputs": {**MODES["inputs"], "model": "rotating"},
            "grid": {"K": {"values": [336]}},
        }
    )
    assert rotating.vector_cost is None and chunk_target(rotating) == 1  # case by case
