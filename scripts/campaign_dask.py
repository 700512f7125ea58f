"""The dask side of `heli-fmu campaign SPEC --scheduler tcp://HOST:PORT`.

heli-fmu runs this (compiled into the executable) with the spec's text on
stdin, and keeps stdin open: when heli-fmu dies, stdin closes and this
driver exits too, so a killed client leaves nothing behind but its partial
table (which the same command continues).

The workers share no disk with the client. The runner (this heli-fmu
executable) and the FMU files travel with the campaign: they are registered
as a dask worker plugin, which the scheduler hands to every worker, also to
one that starts or restarts later, so each worker process receives them once.
A worker keeps them in a folder of its own user's temporary directory,
named by the SHA-256 of the whole payload, each file checked against its
SHA-256 before it is first used in a process (and again when it changed on
disk). A worker of another platform than the client refuses the task with a
message that names both platforms.

It connects to the scheduler (exit 3 with a message if it cannot, before any
run starts), submits one task per chunk of runs, at most a window of chunks
ahead of the oldest unfinished one (so that heli-fmu, which writes the rows in
run order, holds few rows that arrived early), and writes each chunk's rows to
stdout as it completes. A task runs `heli-fmu campaign-chunk`, the same Rust
runner as a local campaign, in a subprocess on the worker. A task is a pure
function of its arguments, so when a worker dies mid-chunk the scheduler
reruns the chunk elsewhere and gets the same rows. Exit status 4: no
dask.distributed here; 5: a chunk failed on the cluster.
"""

import argparse
import hashlib
import os
import platform
import subprocess
import sys
import threading
import uuid

#: Names of one machine architecture as the platforms spell it.
MACHINES = {"amd64": "x86_64", "x64": "x86_64", "arm64": "aarch64"}


def normalised(system, machine):
    return system.lower(), MACHINES.get(machine.lower(), machine.lower())


def check_platform(wanted):
    """Refuses to run a runner built for another platform than this worker's."""
    here = platform.system(), platform.machine()
    if normalised(*here) != normalised(wanted["system"], wanted["machine"]):
        raise RuntimeError(
            f"this dask worker runs on {here[0]} {here[1]}, but the campaign's runner (heli-fmu) was built for "
            f"{wanted['system']} {wanted['machine']}, the client's platform: run the workers on "
            f"{wanted['system']} {wanted['machine']}, or start the campaign from a client of the workers' platform")


def sha256_of(data):
    return hashlib.sha256(data).hexdigest()


def verified():
    """This process's memory of the cached files already checked: path -> (inode, size, mtime)."""
    import types
    module = sys.modules.setdefault("heli_fmu_payload_cache", types.ModuleType("heli_fmu_payload_cache"))
    if not hasattr(module, "checked"):
        module.checked = {}
    return module.checked


def cache_folder(manifest):
    """The worker user's private folder of this payload."""
    import tempfile
    user = os.getuid() if hasattr(os, "getuid") else os.environ.get("USERNAME", "user")
    root = os.path.join(tempfile.gettempdir(), f"heli-fmu-payload-{user}")
    os.makedirs(root, mode=0o700, exist_ok=True)
    if hasattr(os, "getuid"):
        status = os.stat(root)
        if status.st_uid != os.getuid() or status.st_mode & 0o022:
            raise RuntimeError(f"{root} is not a private folder of this user (uid {os.getuid()}): remove it")
    folder = os.path.join(root, manifest["id"])
    os.makedirs(folder, mode=0o700, exist_ok=True)
    return folder


def is_intact(path, sha256):
    """Whether `path` holds the bytes of `sha256` (hashed once per process while it is unchanged)."""
    try:
        status = os.stat(path)
    except OSError:
        return False
    stamp = (status.st_ino, status.st_size, status.st_mtime_ns)
    checked = verified()
    if checked.get(path) == (stamp, sha256):
        return True
    with open(path, "rb") as f:
        intact = sha256_of(f.read()) == sha256
    if intact:
        checked[path] = (stamp, sha256)
    return intact


def install(manifest, blobs):
    """Writes the payload into the worker's cache, each file through a temporary name and a rename."""
    folder = cache_folder(manifest)
    for name, entry in manifest["files"].items():
        path = os.path.join(folder, name)
        if is_intact(path, entry["sha256"]):
            continue
        data = blobs[name]
        if sha256_of(data) != entry["sha256"]:
            raise RuntimeError(f"the campaign's {name} arrived damaged (its SHA-256 differs)")
        temporary = f"{path}.{os.getpid()}.{uuid.uuid4().hex}.tmp"
        with open(temporary, "wb") as f:
            f.write(data)
        os.chmod(temporary, 0o700 if entry["executable"] else 0o600)
        os.replace(temporary, path)


def payload_plugin(base, manifest, blobs):
    """The worker plugin that brings the payload to every worker (its class is
    defined here, with the WorkerPlugin of the client's dask, and sent by value)."""

    class HeliFmuPayload(base):
        idempotent = True

        def __init__(self, manifest, blobs):
            self.name = f"heli-fmu-payload-{manifest['id'][:16]}"
            self.manifest = manifest
            self.blobs = blobs

        def setup(self, worker):
            install(self.manifest, self.blobs)
            self.blobs = None  # on disk now; the worker need not hold them

    return HeliFmuPayload(manifest, blobs)


def run_chunk(manifest, spec_text, first, count):
    check_platform(manifest["platform"])
    folder = cache_folder(manifest)
    for name, entry in manifest["files"].items():
        if not is_intact(os.path.join(folder, name), entry["sha256"]):
            raise RuntimeError(f"the campaign's {name} is not in this worker's cache {folder}, or it changed "
                               f"there (the payload plugin did not run on this worker?)")
    runner = os.path.join(folder, manifest["runner"])
    done = subprocess.run(
        [runner, "campaign-chunk", "-", "--fmu-dir", folder, "--first", str(first), "--count", str(count),
         "--jobs", "1"],
        input=spec_text, capture_output=True, text=True, cwd=folder)
    if done.returncode != 0:
        raise RuntimeError(f"campaign-chunk {first}+{count} failed: {done.stderr.strip()}")
    return done.stdout


def probe(address, timeout):
    """Fails at once on a refused or unresolvable tcp:// address (the dask client
    would retry until its timeout)."""
    import socket
    from urllib.parse import urlsplit
    parts = urlsplit(address)
    if parts.scheme != "tcp" or not parts.hostname or not parts.port:
        print(f"cannot reach the dask scheduler at {address}: expected tcp://HOST:PORT", file=sys.stderr)
        sys.exit(3)
    try:
        socket.create_connection((parts.hostname, parts.port), timeout=timeout).close()
    except OSError as e:
        print(f"cannot reach the dask scheduler at {address}: {e}", file=sys.stderr)
        sys.exit(3)


def read_spec(size):
    """The spec's bytes from stdin (the unbuffered descriptor: the watcher below reads it too)."""
    data = b""
    while len(data) < size:
        more = os.read(0, size - len(data))
        if not more:
            break
        data += more
    return data.decode()


def exit_with_parent():
    """Exits when heli-fmu, which holds our stdin open, is gone."""
    while os.read(0, 1 << 16):
        pass
    os._exit(1)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--scheduler", required=True)
    parser.add_argument("--runs", type=int, required=True)
    parser.add_argument("--first", type=int, default=0)
    parser.add_argument("--chunk", type=int, required=True)
    parser.add_argument("--spec-bytes", type=int, required=True)
    parser.add_argument("--runner", required=True, help="the payload's name of the runner executable")
    parser.add_argument("--payload", action="append", default=[], metavar="NAME=PATH")
    parser.add_argument("--timeout", type=float, default=10.0)
    args = parser.parse_args()
    spec_text = read_spec(args.spec_bytes)
    threading.Thread(target=exit_with_parent, daemon=True).start()
    try:
        from distributed import Client, as_completed
        from distributed.diagnostics.plugin import WorkerPlugin
    except ImportError as e:
        print(f"the Python of HELI_PYTHON ({sys.executable}) has no dask.distributed: {e}", file=sys.stderr)
        sys.exit(4)
    probe(args.scheduler, args.timeout)
    blobs = {}
    for item in args.payload:
        name, path = item.split("=", 1)
        with open(path, "rb") as f:
            blobs[name] = f.read()
    files = {name: {"sha256": sha256_of(data), "executable": name == args.runner} for name, data in blobs.items()}
    identity = sha256_of("".join(f"{name} {files[name]['sha256']}\n" for name in sorted(files)).encode())
    manifest = {"id": identity, "runner": args.runner, "files": files,
                "platform": {"system": platform.system(), "machine": platform.machine()}}
    try:
        client = Client(args.scheduler, timeout=args.timeout)
    except Exception as e:  # OSError, TimeoutError, ValueError for a bad address
        print(f"cannot reach the dask scheduler at {args.scheduler}: {e}", file=sys.stderr)
        sys.exit(3)
    plugin = payload_plugin(WorkerPlugin, manifest, blobs)
    try:
        client.register_plugin(plugin)
    except Exception as e:  # a worker could not write the payload (its disk, its permissions)
        print("sending the runner and the FMUs to the workers failed: " + " ".join(str(e).split()), file=sys.stderr)
        sys.exit(5)
    campaign = uuid.uuid4().hex
    chunks = [(first, min(args.chunk, args.runs - first)) for first in range(args.first, args.runs, args.chunk)]
    window = max(8, 4 * sum(client.nthreads().values()))
    which = {}
    completed = as_completed()
    state = {"next": 0, "lowest": 0}
    finished = set()

    def submit_up_to_window():
        while state["next"] < len(chunks) and state["next"] < state["lowest"] + window:
            first, count = chunks[state["next"]]
            future = client.submit(run_chunk, manifest, spec_text, first, count,
                                   key=f"heli-chunk-{campaign}-{first}", retries=3, pure=False)
            which[future.key] = state["next"]
            completed.add(future)
            state["next"] += 1

    submit_up_to_window()
    for future in completed:
        try:
            rows = future.result()
        except Exception as e:
            print("a chunk failed on the cluster: " + " ".join(str(e).split()), file=sys.stderr)
            sys.exit(5)
        sys.stdout.write(rows)
        sys.stdout.flush()
        finished.add(which.pop(future.key))
        future.release()
        while state["lowest"] in finished:
            finished.discard(state["lowest"])
            state["lowest"] += 1
        submit_up_to_window()
    client.unregister_worker_plugin(plugin.name)
    client.close()


if __name__ == "__main__":
    main()
