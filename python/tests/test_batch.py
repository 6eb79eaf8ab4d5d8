"""facet batch: good jobs among broken ones, shards, --resume, progress; and the same jobs over
a Dask LocalCluster of two worker processes, the outputs the CLI's bytes."""

import json
import os
import pathlib
import pty
import subprocess

import pytest

import facet
from conftest import BUNNY, CLI


def batch(path, *args, check=False, **kwargs):
    return subprocess.run([CLI, "batch", str(path), *map(str, args)], capture_output=True, text=True,
                          check=check, **kwargs)


def write_jobs(path, jobs):
    path.write_text("".join((j if isinstance(j, str) else json.dumps(j)) + "\n" for j in jobs))


def good_jobs(folder, count):
    return [{"model": BUNNY, "output": str(folder / f"job_{k}.png"), "size": "80x60",
             "azimuth": 15 * k, "mode": ["flat", "gouraud", "phong", "outline"][k % 4]}
            for k in range(count)]


def single_render(tmp_path, job):
    flags = [a for key, value in job.items() if key not in ("model", "output")
             for a in (f"--{key}", str(value))]
    out = tmp_path / "single.png"
    subprocess.run([CLI, "render", job["model"], "-o", str(out), *flags], check=True)
    return out.read_bytes()


def test_bad_jobs_among_good_ones(tmp_path):
    jobs = good_jobs(tmp_path / "out", 3)
    jobs.insert(1, {"model": "/no/such.ply", "output": str(tmp_path / "out" / "missing.png")})
    jobs.insert(3, {"model": BUNNY, "output": str(tmp_path / "out" / "badopt.png"), "line-width": 0, "mode": "outline"})
    jobs.insert(4, "{not json")
    jobs.insert(5, {"model": BUNNY, "output": str(tmp_path / "out" / "unknown.png"), "colour": "red"})
    broken = tmp_path / "broken.ply"
    broken.write_bytes(pathlib.Path(BUNNY).read_bytes()[:3000])
    jobs.append({"model": str(broken), "output": str(tmp_path / "out" / "broken.png")})
    write_jobs(tmp_path / "jobs.jsonl", jobs)
    result = batch(tmp_path / "jobs.jsonl", "--jobs", 2)
    assert result.returncode == 1
    err = result.stderr
    assert "line 2: failed: /no/such.ply: no such file" in err
    assert "line 4: failed: line-width: '0' is outside [0.05, 64]" in err
    assert "line 5: failed: not a JSON object" in err
    assert "line 6: failed: colour: is not an option of a job" in err
    assert "line 8: failed: " + str(broken) in err and "truncated" in err
    assert "5 of 8 jobs failed" in err
    written = sorted(p.name for p in (tmp_path / "out").iterdir())
    assert written == ["job_0.png", "job_1.png", "job_2.png"]  # nothing of the failures
    for job in good_jobs(tmp_path / "out", 3):
        assert pathlib.Path(job["output"]).read_bytes() == single_render(tmp_path, job)


def test_jobs_of_one_model_share_only_what_they_ask_alike(tmp_path):
    # The jobs of a model draw one mesh, prepared once for each way of preparing it: a job's
    # own colors must not reach the next, nor one smoothing angle's normals another's.
    out = tmp_path / "out"
    jobs = [{"model": BUNNY, "output": str(out / f"{k}.png"), "size": "96x72", **extra}
            for k, extra in enumerate([{"kd": "1,0,0"}, {}, {"smooth-angle": 20}, {},
                                       {"mode": "flat"}, {"mode": "phong", "smooth-angle": 20},
                                       {"material": "gold", "ks": "0,0,1"}, {"ke": "0,0.5,0"}])]
    write_jobs(tmp_path / "jobs.jsonl", jobs)
    for parallel in (1, 2):
        result = batch(tmp_path / "jobs.jsonl", "--jobs", parallel)
        assert result.returncode == 0, result.stderr
        images = [pathlib.Path(job["output"]).read_bytes() for job in jobs]
        for job, image in zip(jobs, images):
            assert image == single_render(tmp_path, job), job
        assert images[1] == images[3]  # asked alike
        assert images[0] != images[1] and images[2] != images[3] and images[7] != images[1]


def test_shards_are_disjoint_and_cover_every_job(tmp_path):
    jobs = good_jobs(tmp_path / "out", 10)
    write_jobs(tmp_path / "jobs.jsonl", jobs)
    seen = []
    for shard in range(3):
        result = batch(tmp_path / "jobs.jsonl", "--shard", f"{shard}/3", "--progress", "plain")
        assert result.returncode == 0, result.stderr
        lines = [int(l.split(", line ")[1].split(":")[0]) for l in result.stderr.splitlines() if ", line " in l]
        assert all((line - 1) % 3 == shard for line in lines)
        seen += lines
    assert sorted(seen) == list(range(1, 11))
    assert len({p.name for p in (tmp_path / "out").iterdir()}) == 10
    bad = batch(tmp_path / "jobs.jsonl", "--shard", "3/3")
    assert bad.returncode == 2 and "--shard" in bad.stderr


def test_resume_skips_what_is_done(tmp_path):
    jobs = good_jobs(tmp_path / "out", 4)
    write_jobs(tmp_path / "jobs.jsonl", jobs)
    assert batch(tmp_path / "jobs.jsonl").returncode == 0
    outputs = [pathlib.Path(j["output"]) for j in jobs]
    times = [p.stat().st_mtime_ns for p in outputs]
    outputs[2].unlink()
    result = batch(tmp_path / "jobs.jsonl", "--resume", "--progress", "plain")
    assert result.returncode == 0
    assert result.stderr.count("skipped (done before)") == 3
    assert outputs[2].exists()
    assert [p.stat().st_mtime_ns for i, p in enumerate(outputs) if i != 2] == [t for i, t in enumerate(times) if i != 2]


def test_turntable_and_views_jobs(tmp_path):
    jobs = [{"model": BUNNY, "output": str(tmp_path / "t" / "f_%02d.png"), "turntable": 4, "size": "64x48"},
            {"model": BUNNY, "output": str(tmp_path / "v" / "v_%02d.png"), "views": 3, "size": "64x48"}]
    write_jobs(tmp_path / "jobs.jsonl", jobs)
    result = batch(tmp_path / "jobs.jsonl", "--progress", "plain")
    assert result.returncode == 0, result.stderr
    assert "(4 images" in result.stderr and "(3 images" in result.stderr
    assert len(list((tmp_path / "t").iterdir())) == 4
    assert (tmp_path / "v" / "cameras.json").exists()
    # --resume counts a sequence done when every file of it is there.
    (tmp_path / "t" / "f_02.png").unlink()
    again = batch(tmp_path / "jobs.jsonl", "--resume", "--progress", "plain")
    assert again.stderr.count("skipped") == 1 and (tmp_path / "t" / "f_02.png").exists()


def test_progress_bar_on_a_terminal(tmp_path):
    write_jobs(tmp_path / "jobs.jsonl", good_jobs(tmp_path / "out", 5))
    leader, follower = pty.openpty()
    process = subprocess.Popen([CLI, "batch", str(tmp_path / "jobs.jsonl")], stderr=follower,
                               stdout=subprocess.DEVNULL)
    os.close(follower)
    shown = b""
    while True:
        try:
            chunk = os.read(leader, 4096)
        except OSError:
            break
        if not chunk:
            break
        shown += chunk
    assert process.wait() == 0
    text = shown.decode()
    assert "\r\x1b[K[" in text  # redrawn in place
    assert "5/5 jobs" in text and "images/s" in text and "ETA" in text
    quiet = batch(tmp_path / "jobs.jsonl", "--quiet")
    assert quiet.returncode == 0 and quiet.stderr == ""


def test_missing_jobs_file(tmp_path):
    result = batch(tmp_path / "none.jsonl")
    assert result.returncode == 1 and "none.jsonl: cannot be read" in result.stderr


def test_run_job_from_python(tmp_path):
    job = {"model": BUNNY, "output": str(tmp_path / "py.png"), "size": "80x60", "line_width": 2, "mode": "outline"}
    result = facet.run_job(job)
    assert result["ok"] and result["error"] is None and result["images"] == 1
    assert (tmp_path / "py.png").read_bytes() == single_render(tmp_path, {**{k: v for k, v in job.items() if k != "line_width"}, "line-width": 2})
    failed = facet.run_job({"model": BUNNY, "output": str(tmp_path / "x.png"), "samples": 3})
    assert not failed["ok"] and "samples" in failed["error"]


def test_dask_local_cluster(tmp_path):
    distributed = pytest.importorskip("distributed")
    import facet.distributed

    jobs = good_jobs(tmp_path / "dask", 6)
    jobs.insert(2, {"model": "/no/such.ply", "output": str(tmp_path / "dask" / "missing.png")})
    jobs.append({"model": BUNNY, "output": str(tmp_path / "dask" / "bad.png"), "mode": "shiny"})
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        results = facet.distributed.render_jobs(jobs, client)
        workers = client.run(os.getpid)
    assert len(workers) == 2
    assert [r["output"] for r in results] == [j["output"] for j in jobs]
    assert [r["ok"] for r in results] == [True, True, False, True, True, True, True, False]
    assert "/no/such.ply: no such file" in results[2]["error"]
    assert "mode" in results[-1]["error"]
    assert all(r["seconds"] >= 0 for r in results)
    for job, result in zip(jobs, results):
        if result["ok"]:
            assert pathlib.Path(job["output"]).read_bytes() == single_render(tmp_path, job)
