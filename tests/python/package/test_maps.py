"""Maps from Python: every format read and written, archives as arrays and DataFrames, a map as a
prior, CVT archives, and errors for malformed files."""
import numpy as np
import pandas as pd
import pytest

import mlei

NATURE = "fixtures/ite_nature2015_archive0.dat"


def test_the_nature_map_reads_as_the_command_line_reads_it(shared, cli):
    a, report = mlei.read_map(shared / NATURE, with_report=True)
    assert len(a) == 13161 and a.dims == 6 and a.cells == 5 ** 6 and a.binning == "round"
    assert report["format"] == "sferes" and report["lines"] == 13161
    info = cli("map", "info", shared / NATURE).splitlines()
    assert f"cells: {a.cells}" in info and f"filled cells: {len(a)}" in info
    best = a.best()
    assert best["objective"] == a.as_arrays()["objective"].max()


def test_every_format_round_trips(shared, tmp_path):
    a = mlei.read_map(shared / NATURE)
    for name in ["m.bin", "m.txt", "m.dat", "m.csv"]:
        mlei.write_map(tmp_path / name, a)
        assert mlei.read_map(tmp_path / name) == a, name
    mlei.write_map(tmp_path / "other.map", a, format="binary")
    assert mlei.read_map(tmp_path / "other.map") == a
    with pytest.raises(ValueError, match="unknown format 'json'"):
        mlei.write_map(tmp_path / "m.json", a, format="json")


def test_arrays_and_the_pyribs_data_frame(shared):
    a = mlei.read_map(shared / NATURE)
    arrays = a.as_arrays()
    df = a.as_pandas()
    assert isinstance(df, pd.DataFrame) and len(df) == len(a)
    assert list(df.columns[:8]) == ["index", "objective"] + [f"measures_{k}" for k in range(6)]
    assert df.columns[8] == "solution_0"
    assert (np.diff(arrays["index"]) > 0).all()
    np.testing.assert_array_equal(a.cell_of(arrays["measures"]), arrays["index"])
    e = a.at(int(arrays["index"][7]))
    assert e["objective"] == arrays["objective"][7]
    np.testing.assert_array_equal(e["solution"], arrays["solution"][7])


def test_a_map_is_a_prior(shared):
    a = mlei.read_map(shared / NATURE)
    arrays = a.as_arrays()
    prior = a.prior("nature")
    assert prior.name == "nature"
    np.testing.assert_array_equal(prior(arrays["measures"][:50]), arrays["objective"][:50])
    value, variance, known = prior.value_at(arrays["measures"][0])
    assert known and variance == 0 and value == arrays["objective"][0]
    constant = mlei.MapPrior(a, empty="constant", value=-5.0)
    empty = np.setdiff1d(np.arange(a.cells), arrays["index"])[0]
    centre = a.cell_centers()[empty]
    assert constant.value_at(centre) == (-5.0, 0.0, False)
    with pytest.raises(ValueError, match="empty must be 'nearest' or 'constant'"):
        mlei.MapPrior(a, empty="mean")


def test_mlei_over_maps_with_cell_centres_as_candidates(shared):
    a = mlei.read_map(shared / NATURE)
    cells = mlei.filled_cells([a])
    candidates = a.cell_centers()[cells]
    opt = mlei.Optimizer([(0, 1)] * 6, [a.prior("nature")], candidates=candidates, initial_samples=0, seed=1)
    s = opt.ask()
    assert s.candidate >= 0 and a.at(cells[s.candidate])["objective"] == a.best()["objective"]


def test_within_cell_spread_and_policy_spread():
    a = mlei.Archive.grid(bins=[4], lower=[0], upper=[1], genome_size=1)
    b = mlei.Archive.grid(bins=[4], lower=[0], upper=[1], genome_size=1)
    for m, cells in ((a, {0.1: 2.0, 0.9: -1.0}), (b, {0.1: 1.0, 0.4: 5.0, 0.9: 0.0})):
        for x, r in cells.items():
            m.insert([x], r, [0.5])
    # cells 0 and 3 shared, differences 1 and -1
    assert mlei.within_cell_spread([a, b]) == pytest.approx(np.sqrt(2 / 4))
    with pytest.raises(ValueError, match="at least two archives"):
        mlei.within_cell_spread([a])
    # shrunk halfway toward the cell means (1.5 and -0.5); b's cell 1 is its own
    sa, sb = mlei.shrink_to_cell_mean([a, b], 0.5)
    assert (sa.at(0)["objective"], sb.at(0)["objective"]) == (1.75, 1.25)
    assert (sa.at(3)["objective"], sb.at(3)["objective"], sb.at(1)["objective"]) == (-0.75, -0.25, 5.0)
    assert a.at(0)["objective"] == 2.0  # the originals are untouched
    with pytest.raises(ValueError, match="beta must be in"):
        mlei.shrink_to_cell_mean([a, b], 1.5)
    # a's own gait in cell 0 is exact in a's GP; b's GP counts it with the spread's variance: the
    # likelihoods MLEI sees are those of GPs built by hand so
    centres = a.cell_centers()[[0, 3]]
    opt = mlei.Optimizer([(0, 1)], [a.prior("a"), b.prior("b")], candidates=centres, initial_samples=0,
                         reward_unit="absolute", fit_hyperparameters=False, policy_spread=[0.5, 0.3])
    s = opt.ask()
    assert (s.prior, s.candidate) == (0, 0)
    opt.tell(s.x, 1.5)
    for prior_value, variance, ll in zip((2.0, 1.0), (0.0, 0.09), opt.ask().log_likelihoods):
        gp = mlei.GaussianProcess(1)
        gp.add(centres[[0]], [1.5], [prior_value], [variance])
        assert ll == pytest.approx(gp.log_likelihood(), rel=1e-12)


def test_grids_and_cvts_built_in_python(tmp_path):
    g = mlei.Archive.grid(bins=[4, 3], lower=[0, -1], upper=[1, 1], genome_size=2)
    assert g.cells == 12 and g.insert([0.1, 0.9], 1.0, [0.5, 0.5]) == "new"
    assert g.insert([0.1, 0.9], 0.5, [0.1, 0.1]) == "rejected"
    assert g.insert([0.1, 0.9], 2.0, [0.2, 0.2]) == "improved"
    centroids = np.array([[0.2, 0.2], [0.8, 0.2], [0.5, 0.8]])
    c = mlei.Archive.cvt(centroids, genome_size=1)
    assert c.is_cvt and c.cells == 3
    np.testing.assert_array_equal(c.cell_of([[0.25, 0.1], [0.7, 0.3], [0.5, 0.9]]), [0, 1, 2])
    c.insert([0.7, 0.3], 1.5, [0.3])
    mlei.write_map(tmp_path / "c.bin", c)
    assert mlei.read_map(tmp_path / "c.bin") == c
    mlei.write_centroids(tmp_path / "centroids.dat", centroids)
    np.testing.assert_array_equal(mlei.read_centroids(tmp_path / "centroids.dat"), centroids)
    mlei.write_map(tmp_path / "c.dat", c)
    back = mlei.read_map(tmp_path / "c.dat", centroids=tmp_path / "centroids.dat", descriptor_dims=2, lower=0,
                         upper=1)
    assert back == c
    with pytest.raises(ValueError, match="genome: expected 1 values, got 2"):
        c.insert([0.1, 0.1], 1.0, [0.1, 0.2])


def test_malformed_files_name_the_problem(tmp_path):
    bad = tmp_path / "bad.txt"
    bad.write_text("mlei-map 1\nthis is not a map\n")
    with pytest.raises(ValueError, match="bad.txt"):
        mlei.read_map(bad)
    with pytest.raises(ValueError, match="unknown option 'bin'"):
        mlei.read_map(bad, bin=3)
    with pytest.raises(ValueError):
        mlei.read_map(tmp_path / "missing.bin")


def test_write_map_of_a_cvt_writes_its_centroids_as_the_command_line_does(tmp_path, cli):
    centroids = np.array([[0.2, 0.2], [0.8, 0.2], [0.5, 0.8]])
    c = mlei.Archive.cvt(centroids, genome_size=2)
    for d, r in [([0.25, 0.1], -1.5), ([0.7, 0.3], -0.5), ([0.5, 0.9], -2.0)]:
        c.insert(d, r, [0.3, 0.4])
    for name in ("c.dat", "c.csv"):
        written = mlei.write_map(tmp_path / name, c)
        assert [str(p) for p in written] == [str(tmp_path / name), str(tmp_path / "c.centroids.dat")]
        np.testing.assert_array_equal(mlei.read_centroids(tmp_path / "c.centroids.dat"), centroids)
        assert mlei.read_map(tmp_path / name, centroids=tmp_path / "c.centroids.dat") == c
    assert [str(p) for p in mlei.write_map(tmp_path / "c.bin", c)] == [str(tmp_path / "c.bin")]
    # `mlei map convert` writes the same two files.
    cli("map", "convert", tmp_path / "c.bin", tmp_path / "cli.dat")
    assert (tmp_path / "cli.dat").read_text() == (tmp_path / "c.dat").read_text()
    assert (tmp_path / "cli.centroids.dat").read_text() == (tmp_path / "c.centroids.dat").read_text()


def test_errors_name_keywords_not_the_librarys_fields(tmp_path):
    fitness_first = tmp_path / "ff.dat"
    fitness_first.write_text("-3 0.1 0.2 0.5\n-1 0.9 0.8 0.5\n")
    with pytest.raises(ValueError, match="give descriptor_dims") as e:
        mlei.read_map(fitness_first)
    assert "ArchiveImportOptions" not in str(e.value) and "--" not in str(e.value)
    pymap = tmp_path / "archive_100.dat"
    pymap.write_text("-0.5 0.2 0.2 0.25 0.15 0.1 0.2\n2.5 0.8 0.8 0.75 0.9 0.3 0.4\n"
                     "1.5 0.2 0.8 0.1 0.7 0.5 0.6\n-1.5 0.8 0.2 0.9 0.3 0.7 0.8\n")
    with pytest.raises(ValueError, match=r"look like pymap_elites'.*Give the run's centroids file \(centroids\)"):
        mlei.read_map(pymap, descriptor_dims=2, bins=100, binning="floor")
