"""What the Snakefile needs to know about a suite's runs: their params files and resources.

A run is current when its run.json is newer than its params file. The params file holds what
decides a run's result: the SHA-256 of the case file and of the solver binary, the solver and
the overrides, and their combined hash (the `hash` of run.json). It is rewritten only when
that content changes, so a changed case, override or binary reruns exactly the runs it
touches, and a rebuilt but identical binary reruns nothing. A solver binary is hashed with its
provenance stamp and the linker's build id (a hash of the file) masked (`binary_sha256`): the
stamp holds the commit and the dirty flag (common/build_info.hpp.in), which change with every
commit while the code may not, so a commit that changes no code leaves every run current; the
run's own output still records its commit.
"""
import hashlib
import json
import os

import suites

_sha = {}
FINAL = {"ok", "failed", "bad-input", "error"}


def sha256_file(path, masked=False):
    """SHA-256 of a file, cached per (path, size, mtime) within one process; masked: of its
    bytes after mask_provenance (a solver binary)."""
    st = os.stat(path)
    key = (path, st.st_size, st.st_mtime_ns, masked)
    if key not in _sha:
        with open(path, "rb") as f:
            data = f.read()
        _sha[key] = hashlib.sha256(mask_provenance(data) if masked else data).hexdigest()
    return _sha[key]


STAMP = b"CAPS-PROVENANCE["  # then the commit (40), "|", the dirty flag (7), "]"
STAMP_LEN = len(STAMP) + 40 + 1 + 7 + 1
# The linker's build id (an ELF note: name size 4, type 3 = NT_GNU_BUILD_ID, name "GNU"; little
# endian) is a hash of the whole file, so it changes with the stamp: masked with it.
BUILD_ID = (4).to_bytes(4, "little"), (3).to_bytes(4, "little") + b"GNU\0"


def mask_provenance(data):
    """The bytes with every provenance stamp's fields and the build id blanked (markers kept)."""
    out, i = bytearray(data), 0
    while (i := out.find(STAMP, i)) >= 0:
        end = i + STAMP_LEN - 1
        if end < len(out) and out[i + len(STAMP) + 40] == ord("|") and out[end] == ord("]"):
            out[i + len(STAMP):end] = b"#" * (end - i - len(STAMP))
        i += len(STAMP)
    i = 0
    while (i := out.find(BUILD_ID[1], i)) >= 0:
        if i >= 8 and out[i - 8:i - 4] == BUILD_ID[0]:
            n = int.from_bytes(out[i - 4:i], "little")
            if 0 < n <= 64:
                out[i + 8:i + 8 + n] = b"#" * n
        i += len(BUILD_ID[1])
    return bytes(out)


def binary_sha256(path):
    """SHA-256 of a solver binary with its provenance stamp and build id masked."""
    return sha256_file(path, masked=True)


def run_hash(root, run, binary):
    """The run's hash: case file bytes, solver and overrides, and the binary's SHA-256."""
    h = hashlib.sha256()
    with open(os.path.join(root, run.case), "rb") as f:
        h.update(f.read())
    h.update("\0".join([run.solver] + run.overrides()).encode())
    h.update(binary_sha256(binary).encode())
    return h.hexdigest()


def params_content(root, run, binary):
    return json.dumps({
        "solver": run.solver,
        "case_sha256": sha256_file(os.path.join(root, run.case)),
        "binary_sha256": binary_sha256(binary),
        "overrides": run.overrides(),
        "hash": run_hash(root, run, binary),
    }, indent=1) + "\n"


def write_params(path, root, run, binary, record=None):
    """Writes the run's params file when its content changed; returns the path. A new params
    file for a run whose record (run.json) already holds the same hash is dated before the
    record, so that results made before the file existed stay current."""
    if not os.access(binary, os.X_OK):
        raise FileNotFoundError(f"{binary}: not built (cmake --build {os.path.dirname(os.path.dirname(binary))})")
    text = params_content(root, run, binary)
    try:
        with open(path) as f:
            if f.read() == text:
                return path
        new = False
    except OSError:
        new = True
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = f"{path}.{os.getpid()}.tmp"
    with open(tmp, "w") as f:
        f.write(text)
    if new and record and _current_record(record, json.loads(text)["hash"]):
        t = os.stat(record).st_mtime - 1
        os.utime(tmp, (t, t))
    os.replace(tmp, path)
    return path


def _current_record(record, want):
    try:
        with open(record) as f:
            rec = json.load(f)
    except (OSError, ValueError):
        return False
    return rec.get("hash") == want and rec.get("status") in FINAL


class Suite:
    """The runs of one suite (optionally only those whose id contains one of `only`), with the
    case values of the cost model read once."""

    def __init__(self, root, name, only=()):
        self.root = root
        self.name = name
        self.runs = {r.id: r for r in suites.runs(name)
                     if not only or any(t in r.id for t in only)}
        self._values = {}

    def values(self, run):
        if run.case not in self._values:
            self._values[run.case] = suites.case_values(self.root, run.case)
        return self._values[run.case]

    def seconds(self):
        """The estimated single-thread seconds of each run."""
        return {i: suites.estimate_seconds(r, self.values(r)) for i, r in self.runs.items()}

    def resources(self, run_id, max_threads, attempt=1):
        r = self.runs[run_id]
        return suites.job_resources(r, self.values(r), max_threads, attempt)
