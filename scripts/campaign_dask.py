"""The dask side of `heli-fmu campaign SPEC --scheduler tcp://HOST:PORT`.

heli-fmu runs this with the spec's text on stdin. It connects to the
scheduler (and exits with status 3 and a message if it cannot, before any run
starts), submits one task per chunk of runs, and writes each chunk's rows to
stdout as it completes. A task runs `heli-fmu campaign-chunk`, the same Rust
runner as a local campaign, in a subprocess on the worker: the worker needs
the heli-fmu executable and the FMUs at the same paths (one machine, or a
shared file system). A task is a pure function of its arguments, so when a
worker dies mid-chunk the scheduler reruns the chunk elsewhere and gets the
same rows; heli-fmu sorts the rows by run index.
"""

import argparse
import subprocess
import sys
import uuid


def run_chunk(exe, fmu_dir, spec_text, first, count):
    done = subprocess.run(
        [exe, "campaign-chunk", "-", "--fmu-dir", fmu_dir, "--first", str(first), "--count", str(count),
         "--jobs", "1"],
        input=spec_text, capture_output=True, text=True)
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


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--scheduler", required=True)
    parser.add_argument("--exe", required=True)
    parser.add_argument("--fmu-dir", required=True)
    parser.add_argument("--runs", type=int, required=True)
    parser.add_argument("--chunk", type=int, required=True)
    parser.add_argument("--timeout", type=float, default=10.0)
    args = parser.parse_args()
    spec_text = sys.stdin.read()
    try:
        from distributed import Client, as_completed
    except ImportError as e:
        print(f"the Python of HELI_PYTHON ({sys.executable}) has no dask.distributed: {e}", file=sys.stderr)
        sys.exit(4)
    probe(args.scheduler, args.timeout)
    try:
        client = Client(args.scheduler, timeout=args.timeout)
    except Exception as e:  # OSError, TimeoutError, ValueError for a bad address
        print(f"cannot reach the dask scheduler at {args.scheduler}: {e}", file=sys.stderr)
        sys.exit(3)
    campaign = uuid.uuid4().hex
    futures = [
        client.submit(run_chunk, args.exe, args.fmu_dir, spec_text, first, min(args.chunk, args.runs - first),
                      key=f"heli-chunk-{campaign}-{first}", retries=3)
        for first in range(0, args.runs, args.chunk)
    ]
    for future in as_completed(futures):
        sys.stdout.write(future.result())
        sys.stdout.flush()
    client.close()


if __name__ == "__main__":
    main()
