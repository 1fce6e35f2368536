"""mlei.MapElites: ask/tell in Python gives the map `mlei map-elites` makes, checkpoints resume the
same run, and bad batches are refused."""
import numpy as np
import pytest

import mlei


def run(me, rep, evaluations):
    while me.counters["evaluations"] < evaluations:
        g = me.ask(max_size=evaluations - me.counters["evaluations"])
        rewards, descriptors = rep.evaluate(g)
        me.tell(g, rewards, descriptors)
    return me.archive


def test_the_same_map_as_the_command_line(cli, tmp_path):
    cli("map-elites", "--task", "arm", "--evaluations", 3000, "--batch", 100, "--initial", 300, "--seed", 7,
        "--threads", 1, "--out", tmp_path / "cli.bin", "--quiet")
    rep = mlei.arm.ArmRepertoire()
    me = mlei.MapElites(rep.archive(), seed=7, initial=300, batch=100)
    assert run(me, rep, 3000) == mlei.read_map(tmp_path / "cli.bin")
    assert me.counters["evaluations"] == 3000 and me.batches == 28


def test_a_checkpoint_continues_the_same_run(tmp_path):
    rep = mlei.arm.ArmRepertoire(bins=20)
    whole = run(mlei.MapElites(rep.archive(), seed=3, batch=50), rep, 1000)
    me = mlei.MapElites(rep.archive(), seed=3, batch=50)
    run(me, rep, 400)
    me.save(tmp_path / "run.ckpt", task=rep.task)
    resumed = mlei.MapElites.load(tmp_path / "run.ckpt", task=rep.task)
    assert isinstance(resumed, mlei.MapElites) and resumed.batches == me.batches
    assert run(resumed, rep, 1000) == whole
    with pytest.raises(ValueError, match="a checkpoint of task"):
        mlei.MapElites.load(tmp_path / "run.ckpt", task="hexapod")


def test_run_with_a_python_evaluation_and_dead_results(tmp_path):
    def evaluate(genomes):
        rewards = -genomes.var(axis=1)
        alive = genomes[:, 0] > 0.1
        return rewards, genomes[:, :2], alive
    me = mlei.MapElites(mlei.Archive.grid(bins=10, dims=2, genome_size=3), seed=1, batch=64)
    archive = me.run(evaluate, 1000, checkpoint=tmp_path / "c.ckpt")
    c = me.counters
    assert c["evaluations"] == 1000 and c["dead"] > 0 and c["alive"] + c["dead"] == 1000
    assert (archive.as_arrays()["solution"][:, 0] > 0.1).all()
    assert mlei.MapElites.load(tmp_path / "c.ckpt").archive == archive


def test_bad_batches_are_refused():
    me = mlei.MapElites(mlei.Archive.grid(bins=5, dims=2, genome_size=3), seed=1, initial=10)
    with pytest.raises(ValueError, match="no batch was asked"):
        me.tell(np.zeros((10, 3)), np.zeros(10), np.zeros((10, 2)))
    g = me.ask()
    with pytest.raises(ValueError, match="not the batch ask"):
        me.tell(g[::-1], np.zeros(10), np.zeros((10, 2)))
    with pytest.raises(ValueError, match="rewards: expected 10 values"):
        me.tell(g, np.zeros(9), np.zeros((10, 2)))
    with pytest.raises(ValueError, match="descriptors: expected points of 2 values"):
        me.tell(g, np.zeros(10), np.zeros((10, 3)))
    with pytest.raises(ValueError, match="mutation"):
        mlei.MapElites(mlei.Archive.grid(bins=5, dims=2, genome_size=3), mutation="gaussian")
    rewards = np.zeros(10)
    rewards[0] = np.nan
    summary = me.tell(g, rewards, np.full((10, 2), 0.5))
    assert summary["failed"] == 1 and summary["added"] == 1


def test_a_python_checkpoint_is_resumed_by_the_command_line(cli, tmp_path):
    """Checkpoints are the library's: a run started in Python is finished by `mlei map-elites
    --resume`, and the map is the one an uninterrupted command-line run makes."""
    rep = mlei.arm.ArmRepertoire()
    me = mlei.MapElites(rep.archive(), seed=5, initial=100, batch=100)
    run(me, rep, 1000)
    me.save(tmp_path / "run.ckpt", task=rep.task)
    common = ["map-elites", "--task", "arm", "--evaluations", 2500, "--batch", 100, "--initial", 100, "--seed", 5,
              "--threads", 1, "--quiet"]
    cli(*common, "--checkpoint", tmp_path / "run.ckpt", "--resume", "--out", tmp_path / "resumed.bin")
    cli(*common, "--out", tmp_path / "whole.bin")
    assert mlei.read_map(tmp_path / "resumed.bin") == mlei.read_map(tmp_path / "whole.bin")


def test_map_elites_on_cvt_cells():
    centroids = np.random.default_rng(3).uniform(size=(50, 2))
    me = mlei.MapElites(mlei.Archive.cvt(centroids, genome_size=4), seed=2, batch=50)
    archive = me.run(lambda g: (-g.var(axis=1), g[:, :2]), 500)
    assert archive.is_cvt and 0 < len(archive) <= 50
    a = archive.as_arrays()
    np.testing.assert_array_equal(archive.cell_of(a["measures"]), a["index"])


@pytest.mark.parametrize("emitters", [[{"kind": "iso-line", "sigma_iso": 0.05}], "cma-me:3", "cma-mae:3",
                                      [{"kind": "cma-mae", "count": 2, "sigma0": 0.05, "es": "sep-cma-es"}]])
def test_every_emitter_resumes_from_a_checkpoint_as_if_uninterrupted(tmp_path, emitters):
    task = mlei.qd_benchmarks.LinearProjection("rastrigin", dims=10, bins=20)
    kwargs = dict(seed=4, initial=0, batch=60, emitters=emitters)
    whole = run(mlei.MapElites(task.archive(), **kwargs), task, 1800)
    me = mlei.MapElites(task.archive(), **kwargs)
    run(me, task, 900)
    me.save(tmp_path / "run.ckpt", task=task.task)
    resumed = mlei.MapElites.load(tmp_path / "run.ckpt", task=task.task)
    assert resumed.emitters == me.emitters and resumed.archive_learning_rate == me.archive_learning_rate
    assert run(resumed, task, 1800) == whole
    assert len(whole) > 40


def test_emitter_defaults_and_bad_specs():
    task = mlei.qd_benchmarks.LinearProjection(dims=4, bins=10)
    me = mlei.MapElites(task.archive(), emitters="cma-mae:15", batch=540)
    assert me.archive_learning_rate == 0.01  # CMA-MAE's published alpha
    assert [e["kind"] for e in me.emitters] == ["cma-mae"] and me.emitters[0]["count"] == 15
    assert mlei.MapElites(task.archive()).archive_learning_rate == 1.0
    with pytest.raises(ValueError, match="unknown emitter 'cma'"):
        mlei.MapElites(task.archive(), emitters="cma")
    with pytest.raises(ValueError, match="unknown emitter key"):
        mlei.MapElites(task.archive(), emitters=[{"kind": "cma-me", "sigma": 0.1}])
    with pytest.raises(ValueError, match="cannot be shared among 15 emitters"):
        mlei.MapElites(task.archive(), emitters="cma-me:15", batch=10)
    with pytest.raises(ValueError, match="archive_learning_rate"):
        mlei.MapElites(task.archive(), emitters="cma-mae", archive_learning_rate=0)


def test_the_linear_projection_matches_its_definition():
    task = mlei.qd_benchmarks.LinearProjection("sphere")
    assert task.genome_scale == 20.48 and task.genome_size == 100
    rewards, descriptors = task.evaluate(np.full((2, 100), [[0.5], [0.6]]))  # x = 0 and x = 2.048
    assert rewards[0] == pytest.approx(91.8367, abs=1e-4) and rewards[1] == pytest.approx(100.0)
    assert descriptors[0] == pytest.approx([0.5, 0.5])
