"""`heli-fmu campaign --scheduler` on dask workers that share no disk with
the client (issue 25): the scheduler and the workers run as another user,
who cannot read the checkout nor its target/ (checked), from another working
directory and HOME, with a Python of their own (the system's interpreter and
a copy of dask.distributed and its dependencies outside the checkout). The
runner and the FMUs reach them only through the campaign. Their table is the
local table byte for byte: uninterrupted, with a worker killed mid-chunk,
and when the client is interrupted and the same command run again. A worker
of another platform refuses with a message that names both platforms.

Needs root (to create the worker user and run processes as it); everything
it changes (the checkout's and target/'s permissions, processes, folders) is
restored or removed at the end.
"""

import os
import pathlib
import pwd
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import pytest

from conftest import REPO
from test_campaign import EXE, SMALL, campaign, fmu_dir  # noqa: F401 (fmu_dir: the fixture)

distributed = pytest.importorskip("distributed")

WORKER_USER = "heli-campaign-worker"
RUNUSER = shutil.which("runuser") or "/usr/sbin/runuser"
#: Long runs in chunks of 3, so that a chunk is in flight when a worker or the client is stopped.
SPEC = SMALL.replace("runs = 24", "runs = 60").replace("stop_time = 4.0", "stop_time = 300.0")


def as_worker(*command, **kwargs):
    return subprocess.run([RUNUSER, "-u", WORKER_USER, "--", *command], capture_output=True, text=True, **kwargs)


def worker_user():
    """The worker user, and whether it was created here (then it is removed at the end)."""
    if shutil.which("useradd") is None or not os.path.exists(RUNUSER):
        pytest.fail("useradd and runuser are missing (Debian packages passwd, util-linux; scripts/test.sh installs them)")
    try:
        return pwd.getpwnam(WORKER_USER), False
    except KeyError:
        subprocess.run(["useradd", "--system", "--no-create-home", "--shell", "/usr/sbin/nologin", WORKER_USER],
                       check=True)
        return pwd.getpwnam(WORKER_USER), True


def copy_distributed(destination):
    """dask.distributed and what it requires, copied out of this venv (no network)."""
    from importlib import metadata
    from packaging.requirements import Requirement
    seen, todo = set(), ["distributed"]
    while todo:
        name = todo.pop()
        key = name.lower().replace("_", "-")
        if key in seen:
            continue
        seen.add(key)
        dist = metadata.distribution(name)
        for file in dist.files or []:
            source = pathlib.Path(file.locate())
            if ".." in file.parts or not source.is_file():
                continue
            target = destination / file
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, target)
        for requirement in dist.requires or []:
            requirement = Requirement(requirement)
            if requirement.marker is None or requirement.marker.evaluate({"extra": ""}):
                todo.append(requirement.name)


def worker_python(env):
    """An interpreter of this Python's version that the worker user can run."""
    version = f"{sys.version_info.major}.{sys.version_info.minor}"
    for candidate in [os.path.realpath(sys._base_executable), f"/usr/bin/python{version}", f"/usr/local/bin/python{version}"]:
        if not os.path.isfile(candidate):
            continue
        probe = as_worker(candidate, "-s", "-c", "import sys, distributed; print('%d.%d' % sys.version_info[:2])",
                          env=env, cwd=env["HOME"])
        if probe.returncode == 0 and probe.stdout.strip() == version:
            return candidate
    pytest.fail(f"no Python {version} that {WORKER_USER} can run and that imports the copied dask.distributed")


def start(command, env, cwd, user=True):
    prefix = [RUNUSER, "-u", WORKER_USER, "--"] if user else []
    return subprocess.Popen(prefix + command, env=env, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            start_new_session=True)


def stop(process, sig=signal.SIGTERM):
    try:
        os.killpg(process.pid, sig)
        process.wait(timeout=20)
    except (ProcessLookupError, subprocess.TimeoutExpired):
        try:
            os.killpg(process.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        process.wait(timeout=20)


@pytest.fixture(scope="module")
def cluster(fmu_dir):
    """A scheduler and two worker processes (with a nanny) as the worker user,
    who cannot read the checkout or target/; yields (address, client)."""
    if os.geteuid() != 0:
        pytest.skip("the isolated workers need root (to create their user and run as it)")
    user, created = worker_user()
    home = pathlib.Path(tempfile.mkdtemp(prefix="heli-worker-home-"))
    site = home / "site-packages"
    copy_distributed(site)
    for path in [home, *home.rglob("*")]:
        os.chown(path, user.pw_uid, user.pw_gid, follow_symlinks=False)
    env = {"HOME": str(home), "PATH": "/usr/bin:/bin", "PYTHONPATH": str(site), "TMPDIR": str(home),
           "PYTHONNOUSERSITE": "1", "LANG": "C.UTF-8"}
    target = EXE.resolve().parents[1]
    locked = {path: path.stat().st_mode for path in {REPO, target, pathlib.Path(fmu_dir).resolve()}}
    processes = []
    try:
        for path, mode in locked.items():
            path.chmod(mode & ~0o077)
        for path in [EXE, pathlib.Path(fmu_dir) / "Helicopter.fmu", REPO / "README.md"]:
            assert as_worker("cat", str(path), cwd=str(home)).returncode != 0, f"{WORKER_USER} can read {path}"
        python = worker_python(env)
        scheduler_file = home / "scheduler.json"
        processes.append(start([python, "-s", "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1",
                                "--port", "0", "--no-dashboard", "--scheduler-file", str(scheduler_file)],
                               env, home))
        deadline = time.monotonic() + 60
        while not scheduler_file.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        assert scheduler_file.exists(), processes[0].stderr.read1().decode() if processes[0].poll() else "no scheduler"
        processes.append(start([python, "-s", "-m", "distributed.cli.dask_worker", "--scheduler-file",
                                str(scheduler_file), "--nworkers", "2", "--nthreads", "1", "--no-dashboard",
                                "--local-directory", str(home / "scratch")], env, home))
        with distributed.Client(scheduler_file=str(scheduler_file), timeout=30) as client:
            client.wait_for_workers(2, timeout=60)
            users = client.run(lambda: (os.getuid(), os.getcwd()))
            assert all(uid == user.pw_uid and cwd == str(home) for uid, cwd in users.values()), users
            yield client.scheduler.address, client
    finally:
        for process in reversed(processes):
            stop(process)
        for path, mode in locked.items():
            path.chmod(mode)
        shutil.rmtree(home, ignore_errors=True)
        if created:
            subprocess.run(["userdel", WORKER_USER], check=False)


@pytest.fixture(scope="module")
def local_table(fmu_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("local") / "out"
    campaign(fmu_dir, SPEC, out, "--jobs", "2")
    return (out / "runs.csv").read_bytes()


def on_cluster(fmu_dir, out, address):
    spec = out.with_suffix(".toml")
    spec.write_text(SPEC)
    return [str(EXE), "campaign", str(spec), "--fmu-dir", str(fmu_dir), "--out", str(out), "--scheduler", address,
            "--chunk", "3"]


def environment():
    return dict(os.environ, HELI_PYTHON=sys.executable)


def test_isolated_workers_give_the_local_table(fmu_dir, tmp_path, cluster, local_table):
    address, _ = cluster
    done = subprocess.run(on_cluster(fmu_dir, tmp_path / "out", address), capture_output=True, text=True,
                          env=environment(), timeout=600)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "out" / "runs.csv").read_bytes() == local_table


def test_isolated_workers_with_one_killed_mid_chunk(fmu_dir, tmp_path, cluster, local_table):
    address, client = cluster
    proc = subprocess.Popen(on_cluster(fmu_dir, tmp_path / "out", address), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=environment())
    pids = client.run(os.getpid)
    killed = None
    deadline = time.monotonic() + 120
    while killed is None and time.monotonic() < deadline and proc.poll() is None:
        busy = {w: keys for w, keys in client.processing().items() if any("heli-chunk" in str(k) for k in keys)}
        if busy:
            worker = sorted(busy)[0]
            time.sleep(0.05)  # into the chunk
            os.kill(pids[worker], signal.SIGKILL)
            killed = worker
        time.sleep(0.05)
    assert killed is not None, "no chunk was ever in flight"
    stdout, stderr = proc.communicate(timeout=600)
    assert proc.returncode == 0, stderr
    assert (tmp_path / "out" / "runs.csv").read_bytes() == local_table
    client.wait_for_workers(2, timeout=60)  # the nanny restarted it


def test_an_interrupted_cluster_campaign_continues(fmu_dir, tmp_path, cluster, local_table):
    """Ctrl-C on the client mid-run: its dask driver exits with it, and the same
    command continues the table on the cluster."""
    import psutil
    address, _ = cluster
    out = tmp_path / "out"
    command = on_cluster(fmu_dir, out, address)
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=environment())
    driver = None
    deadline = time.monotonic() + 120
    while proc.poll() is None and time.monotonic() < deadline:
        children = psutil.Process(proc.pid).children()
        driver = driver or (children[0] if children else None)
        if (out / "runs.csv").exists() and (out / "runs.csv").read_bytes().count(b"\n") > 1:
            break
        time.sleep(0.02)
    proc.send_signal(signal.SIGINT)
    proc.communicate(timeout=60)
    assert proc.returncode != 0, "the campaign finished before it could be interrupted"
    assert driver is not None
    driver.wait(timeout=30)  # the driver does not outlive its client
    done = subprocess.run(command, capture_output=True, text=True, env=environment(), timeout=600)
    assert done.returncode == 0, done.stderr
    assert "runs were done" in done.stdout, done.stdout
    assert (out / "runs.csv").read_bytes() == local_table


def test_a_worker_of_another_platform_refuses_with_both_platforms(fmu_dir, tmp_path):
    """A worker whose platform.system()/machine() say Plan9 mips gets the
    client's Linux x86_64 runner: the campaign fails with a message naming
    both, and the worker lives on."""
    import platform
    with distributed.LocalCluster(n_workers=0, processes=True, dashboard_address=":0") as local:
        patched = ("import platform, sys; platform.system = lambda: 'Plan9'; platform.machine = lambda: 'mips'; "
                   "sys.argv = ['dask-worker', sys.argv[1], '--no-nanny', '--nthreads', '1', '--no-dashboard']; "
                   "from distributed.cli.dask_worker import main; main()")
        worker = start([sys.executable, "-c", patched, local.scheduler_address], dict(os.environ), tmp_path,
                       user=False)
        try:
            with distributed.Client(local) as client:
                client.wait_for_workers(1, timeout=60)
                spec = SMALL.replace("runs = 24", "runs = 2")
                done = campaign(fmu_dir, spec, tmp_path / "out", "--scheduler", local.scheduler_address,
                                check=False)
                assert done.returncode != 0
                assert f"runs on Plan9 mips" in done.stderr, done.stderr
                assert f"built for {platform.system()} {platform.machine()}" in done.stderr, done.stderr
                assert worker.poll() is None, "the worker must not crash"
                assert len(client.scheduler_info()["workers"]) == 1
        finally:
            stop(worker, signal.SIGKILL)
