#!/usr/bin/env bash
# The smoke suite through Snakemake's Slurm executor on a one-node cluster on this host
# (slurm_cluster.sh), with the profile validation/profiles/slurm (partition set, account
# removed). While it runs, the Slurm job of the front-tracking run at λ = 4 is requeued
# (scontrol requeue: SIGTERM, checkpoint, back to the queue) and continues from its checkpoint.
# Checks: every job went through sbatch and finished in Slurm; the requeued run resumed and its
# diagnostics series equal the local uninterrupted run's bitwise; the analysis equals the
# local run's (validation_suites/smoke of Validation.smoke, brought up to date first).
# Usage: slurm_smoke.sh PYTHON BUILD_DIR [SNAKEMAKE]   exit 77 when Slurm cannot start here
set -uo pipefail
py=$1
build=$(cd "$2" && pwd)
snakemake=${3:-snakemake}
root=$(cd "$(dirname "$0")/../.." && pwd)
requeued=fig10_ft_eps0.1_lam4_h1.25
command -v "$snakemake" >/dev/null || { echo "SKIP: snakemake not found"; exit 77; }
t0=$(date +%s)

dir=$(mktemp -d /tmp/caps-slurm.XXXXXX)  # short: munged's socket path is limited
cleanup() { bash "$root/tests/validation/slurm_cluster.sh" stop "$dir"; [ -n "${KEEP:-}" ] || rm -rf "$dir"; }
trap cleanup EXIT
bash "$root/tests/validation/slurm_cluster.sh" start "$dir"
rc=$?
[ $rc -eq 0 ] || exit $rc
export SLURM_CONF=$dir/slurm.conf USER=${USER:-$(id -un)}  # the executor asks sacct for $USER's account
echo "cluster up: $(( $(date +%s) - t0 )) s"

# The local reference (nothing to do when Validation.smoke left it current).
local=$build/validation_suites
mkdir -p "$local"
"$snakemake" -s "$root/validation/Snakefile" -d "$local" --cores 2 smoke \
  --config results="$local" build="$build" >"$local/slurm_reference.log" 2>&1 ||
  { tail -20 "$local/slurm_reference.log"; echo "FAIL: the local smoke suite"; exit 1; }
echo "local reference: $(( $(date +%s) - t0 )) s"  # since the start

mkdir -p "$dir/profile" "$dir/work"
sed -e "s/slurm_partition='compute'/slurm_partition='caps'/" -e "/slurm_account=/d" \
    -e "s/threads=4/threads=1/" "$root/validation/profiles/slurm/config.yaml" >"$dir/profile/config.yaml"
out=$dir/results
t1=$(date +%s)

# Requeue the λ = 4 front-tracking run's job a few seconds into its run, once.
(
  att=$out/smoke/runs/$requeued/attempt.json
  for _ in $(seq 600); do [ -s "$att" ] && break; sleep 0.5; done
  job=$("$py" -c 'import json, sys; print(json.load(open(sys.argv[1]))["slurm_job_id"])' "$att")
  sleep 4
  scontrol requeue "$job" && echo "requeued Slurm job $job ($requeued)"
  # Back in the queue, a requeued job waits two minutes for its begin time; release it.
  for _ in $(seq 120); do
    if scontrol show job "$job" | grep -q "JobState=PENDING.*Reason=BeginTime"; then
      scontrol update JobId="$job" StartTime=now
    elif scontrol show job "$job" | grep -q "JobState=RUNNING"; then
      break
    fi
    sleep 0.5
  done
) >"$dir/requeue.log" 2>&1 &
watcher=$!

# -j 6: Slurm runs two at a time here; the rest wait in its queue. One status query a second.
"$snakemake" -s "$root/validation/Snakefile" -d "$dir/work" --profile "$dir/profile" -j 6 \
  --max-status-checks-per-second 1 smoke --config results="$out" build="$build" >"$dir/snakemake.log" 2>&1
status=$?
wait $watcher
cat "$dir/requeue.log"
echo "Slurm run: $(( $(date +%s) - t1 )) s, exit $status"
[ $status -eq 0 ] || { tail -40 "$dir/snakemake.log"; echo "FAIL: snakemake --slurm exited $status"; exit 1; }

"$py" - "$dir" "$out/smoke" "$local/smoke" "$requeued" <<'PY'
import json, os, re, sys
import h5py
d, out, ref, requeued = sys.argv[1:]
fail = []
log = open(os.path.join(d, "snakemake.log")).read()
submitted = dict(re.findall(r"Job (\d+) has been submitted with SLURM jobid (\d+)", log))
jobids = set(submitted.values())
rules = re.findall(r"^rule (\w+):", log, re.M)  # jobs the executor submitted (not local rules)
completed = {}
for line in open(os.path.join(d, "jobcomp.txt")):
    f = dict(kv.split("=", 1) for kv in line.split() if "=" in kv)
    completed.setdefault(f["JobId"], []).append(f["JobState"])
runs = sorted(os.listdir(os.path.join(out, "runs")))
if len(submitted) != len(rules) or len(rules) != len(runs) + 2:
    fail.append(f"{len(submitted)} sbatch submissions for {len(rules)} jobs ({len(runs)} runs + analyze + report)")
for j in jobids:
    if completed.get(j, [])[-1:] != ["COMPLETED"]:
        fail.append(f"Slurm job {j}: {completed.get(j)} in the job log")
for r in runs:
    rec = json.load(open(os.path.join(out, "runs", r, "run.json")))
    if rec["slurm_job_id"] not in jobids:
        fail.append(f"{r}: ran outside the submitted jobs (SLURM_JOB_ID '{rec['slurm_job_id']}')")
rec = json.load(open(os.path.join(out, "runs", requeued, "run.json")))
if not (rec["resumed"] and rec["attempts"] == 2 and len(completed.get(rec["slurm_job_id"], [])) == 2):
    fail.append(f"{requeued}: not requeued and resumed once (resumed {rec['resumed']}, attempts "
                f"{rec['attempts']}, job log {completed.get(rec['slurm_job_id'])})")
if "stopped by signal 15" not in open(os.path.join(out, "runs", requeued, "stderr.txt")).read():
    fail.append(f"{requeued}: no SIGTERM checkpoint in stderr.txt")

def datasets(path):
    out = {}
    with h5py.File(path, "r") as f:
        f.visititems(lambda n, o: out.__setitem__(n, o[()].tobytes()) if isinstance(o, h5py.Dataset) else None)
    return out
a, b = (datasets(os.path.join(p, "runs", requeued, "diagnostics.h5")) for p in (out, ref))
if a != b:
    fail.append(f"{requeued}: series differ from the uninterrupted run: "
                + ", ".join(k for k in sorted(set(a) | set(b)) if a.get(k) != b.get(k)))

VOLATILE = {"wall_s", "skipped", "manifest", "dir", "file", "finished"}  # dir, file: relative to the manifest
def strip(x):
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items() if k not in VOLATILE}
    return [strip(v) for v in x] if isinstance(x, list) else x
sa, sb = (strip(json.load(open(os.path.join(p, "analysis.json")))) for p in (out, ref))
if sa != sb:
    fail.append("analysis differs from the local run's in: "
                + ", ".join(k for k in sa if sa[k] != sb.get(k)))
suite = json.load(open(os.path.join(out, "suite.json")))
if suite["executor"] != "cluster" or suite["counts"] != {"ok": len(runs)}:
    fail.append(f"suite.json: {suite['executor']}, {suite['counts']}")
print("\n".join("FAIL: " + f for f in fail) or
      f"slurm smoke: {len(runs)} runs, analysis and report in {len(jobids)} Slurm jobs, all completed; "
      f"{requeued} requeued, resumed, series bitwise equal; analysis equal to the local run's")
sys.exit(1 if fail else 0)
PY
rc=$?
echo "slurm_smoke: $(( $(date +%s) - t0 )) s in all"
exit $rc
