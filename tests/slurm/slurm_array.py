"""examples/slurm on a real Slurm cluster (issue 17 item 3): a one-node
cluster of the test's own (munged, slurmctld, slurmd from Debian's munge and
slurm-wlm, a generated slurm.conf, every state, spool, log and socket file
in a temporary folder, free ports), then:

  1. examples/slurm/submit.sh: an array of 3 shards of a 7-point sweep and a
     merge job after it; merged.json holds the unsharded `reckon sweep
     --json` run's points byte for byte, and the same header (less the
     keys only a merge has, less the unsharded run's own "shard");
     shard I holds the points with index % 3 == I.
  2. shard.sbatch in an array numbered 1-3: the same three shard files,
     byte for byte (task ids need not start at 0).
  3. shard.sbatch in the array 0,2 (ids not contiguous): both tasks fail
     naming the reason, write no shard, and the merge job after them is
     cancelled, not left pending.

The daemons run in the foreground as the test's children with a parent-death
signal, and are stopped in `finally` (also after a timeout), so none outlives
the test even if it is killed.

Usage: slurm_array.py RECKON SOURCE_DIR. Exit 77 (skipped) when not root or
when the slurm or munge programs are missing (scripts/setup.sh installs them),
unless RECKON_REQUIRE_SLURM=1 (.ci/run sets it), which makes those a failure.
"""
import ctypes
import json
import os
import pwd
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

NAME = "slurm_array"
RECKON, SOURCE = sys.argv[1], sys.argv[2]
EXAMPLES = os.path.join(SOURCE, "examples", "slurm")
EXPERIMENT = os.path.join(SOURCE, "src", "sim", "examples", "kalman-1a.toml")
SWEEP = [RECKON, "sweep", EXPERIMENT, "--delays", "0:0.2:0.0333", "--runs", "3", "--threads", "1", "--json"]
SHARDS = 3
POINTS = 7  # 0, 0.0333, ..., 0.1998
# A coarse study (reckon study --shard): its Monte Carlo points split over
# the array, each task writing its own --out through shard.sbatch's {shard}.
STUDY = [RECKON, "study", "--delays", "0:0.1:0.05", "--runs", "2", "--compensators", "kalman", "--threads", "1",
         "--quiet", "--json"]
STUDY_SHARDS = 2
DEADLINE_S = 60  # everything after the cluster is up; CTest's TIMEOUT is larger


def skip_or_fail(why):
    if os.environ.get("RECKON_REQUIRE_SLURM") == "1":
        print(f"{NAME}: RECKON_REQUIRE_SLURM=1 but {why}")
        sys.exit(1)
    print(f"{NAME}: skipped: {why}")
    sys.exit(77)


PROGRAMS = ["munged", "mungekey", "slurmctld", "slurmd", "sbatch", "scontrol", "sinfo", "scancel"]
if os.geteuid() != 0:
    skip_or_fail("not root (slurmd and munged must start as root and as the munge user)")
missing = [p for p in PROGRAMS if not shutil.which(p, path=os.environ.get("PATH", "") + ":/usr/sbin:/sbin")]
if missing:
    skip_or_fail(f"{', '.join(missing)} not found (scripts/setup.sh installs slurm-wlm and munge)")
try:
    MUNGE = pwd.getpwnam("munge")
except KeyError:
    skip_or_fail("no munge user (the munge package creates it; scripts/setup.sh installs it)")

failures = []
LIBC = ctypes.CDLL(None, use_errno=True)
PR_SET_PDEATHSIG = 1


def die_with_parent():
    # Runs in the child after the uid change (so it is not cleared by it):
    # if this test is killed, even by SIGKILL, the daemon gets SIGTERM.
    LIBC.prctl(PR_SET_PDEATHSIG, signal.SIGTERM)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


tmp = tempfile.mkdtemp(prefix="reckon-slurm-")
os.chmod(tmp, 0o755)  # munged (as munge) must reach its socket inside
conf = os.path.join(tmp, "slurm.conf")
# Clients see only this cluster: no SLURM_*/SBATCH_* of a surrounding job.
ENV = {k: v for k, v in os.environ.items() if not k.startswith(("SLURM_", "SBATCH_", "SRUN_", "SALLOC_"))}
ENV["SLURM_CONF"] = conf
ENV["PATH"] = ENV.get("PATH", "") + ":/usr/sbin:/sbin"
daemons = []  # (name, Popen), in start order


def start(name, args, **kw):
    log = open(os.path.join(tmp, f"{name}.stdio"), "w")
    p = subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT, env=ENV, cwd=tmp,
                         preexec_fn=die_with_parent, **kw)
    daemons.append((name, p))
    return p


def stop_daemons():
    for name, p in reversed(daemons):
        if p.poll() is None:
            p.terminate()
    for name, p in reversed(daemons):
        try:
            p.wait(timeout=10)
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait(timeout=5)


def run(args, check=True, timeout=30):
    p = subprocess.run(args, capture_output=True, text=True, env=ENV, cwd=tmp, timeout=timeout)
    if check and p.returncode != 0:
        raise RuntimeError(f"{' '.join(args)}: exit {p.returncode}: {p.stderr.strip()}")
    return p


def wait_for(what, ok, timeout):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        for name, p in daemons:
            if p.poll() is not None:
                raise RuntimeError(f"{name} exited ({p.returncode}) while waiting for {what}")
        if ok():
            return
        time.sleep(0.1)
    raise TimeoutError(f"{what} within {timeout} s")


def start_cluster():
    # munge: its own key, socket, pid, log and seed here, so the system's
    # munged (if any) and /etc/munge are neither used nor touched.
    mdir = os.path.join(tmp, "munge")
    os.mkdir(mdir, 0o755)  # munged wants its socket folder executable by all
    os.chown(mdir, MUNGE.pw_uid, MUNGE.pw_gid)
    key = os.path.join(mdir, "munge.key")
    sock = os.path.join(mdir, "munge.socket")
    as_munge = dict(user=MUNGE.pw_uid, group=MUNGE.pw_gid, extra_groups=[])
    subprocess.run(["mungekey", "--create", f"--keyfile={key}"], check=True, env=ENV, **as_munge)
    start("munged", ["munged", "--foreground", f"--socket={sock}", f"--key-file={key}",
                     f"--pid-file={mdir}/munged.pid", f"--log-file={mdir}/munged.log",
                     f"--seed-file={mdir}/munged.seed"], **as_munge)
    wait_for("munged's socket", lambda: os.path.exists(sock), 10)

    host = socket.gethostname().split(".")[0]
    for d in ["state", "spool", "log", "out"]:
        os.mkdir(os.path.join(tmp, d))
    # Settings measured to work here: ../shared/reference/slurm-one-node.md.
    # CPUs=4 on a 2-core machine (config_overrides keeps the node from being
    # drained for it): the jobs are tiny, and more slots mean fewer
    # scheduling rounds to wait for.
    with open(conf, "w") as f:
        f.write(f"""ClusterName=reckon{os.getpid()}
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={sock}
StateSaveLocation={tmp}/state
SlurmdSpoolDir={tmp}/spool
SlurmctldPidFile={tmp}/slurmctld.pid
SlurmdPidFile={tmp}/slurmd.pid
SlurmctldLogFile={tmp}/log/slurmctld.log
SlurmdLogFile={tmp}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmdParameters=config_overrides
ReturnToService=2
MpiDefault=none
MailProg=/bin/true
NodeName={host} NodeAddr=127.0.0.1 CPUs=4 RealMemory=1000 State=UNKNOWN
PartitionName=reckon Nodes={host} Default=YES MaxTime=10 State=UP
""")
    start("slurmctld", ["slurmctld", "-D", "-f", conf])
    start("slurmd", ["slurmd", "-D", "-f", conf, "-N", host])
    wait_for("the node idle in sinfo",
             lambda: run(["sinfo", "-h", "-o", "%T"], check=False, timeout=10).stdout.strip() == "idle", 20)


def job_states(job_id):
    """{array task id or None: (JobState, ExitCode, Reason)} of a job."""
    p = run(["scontrol", "-o", "show", "job", job_id], check=False, timeout=10)
    states = {}
    for line in p.stdout.splitlines():
        f = dict(re.findall(r"(\w+)=(\S*)", line))
        task = f.get("ArrayTaskId")
        states[int(task) if task and task.isdigit() else None] = (f.get("JobState"), f.get("ExitCode"), f.get("Reason"))
    return states


def wait_jobs(ids, deadline):
    final = {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY", "BOOT_FAIL", "DEADLINE"}
    while True:
        states = {j: job_states(j) for j in ids}
        if all(s and all(v[0] in final for v in s.values()) for s in states.values()):
            return states
        if time.monotonic() > deadline:
            raise TimeoutError(f"jobs not finished by the deadline: {states}")
        time.sleep(0.2)


def sbatch(*args):
    p = run(["sbatch", "--parsable", *args])
    return p.stdout.strip().split(";")[0]


def points_text(doc):
    """The raw bytes of the top-level "points" member (reckon prints one key
    per line at an indent of one space)."""
    m = re.search(r'\n "points": \[.*?\n \]', doc, re.S)
    return m.group(0) if m else None


def read(path):
    with open(path) as f:
        return f.read()


def submit_sweep():
    out = os.path.join(tmp, "out", "submit")
    p = run([os.path.join(EXAMPLES, "submit.sh"), "-n", str(SHARDS), "-o", out, "--time=5", "--", *SWEEP])
    ids = re.findall(r"^(?:array|merge) job (\d+)", p.stdout, re.M)
    if len(ids) != 2:
        raise RuntimeError(f"submit.sh printed no two job ids: {p.stdout!r}")
    array_id, merge_id = ids
    return out, array_id, merge_id


def submit_study():
    out = os.path.join(tmp, "out", "study")
    p = run([os.path.join(EXAMPLES, "submit.sh"), "-n", str(STUDY_SHARDS), "-o", out, "--time=5",
             "-m", f"{RECKON} study merge --json --out {out}/report", "--",
             *STUDY, "--out", f"{out}/shards/{{shard}}"])
    ids = re.findall(r"^(?:array|merge) job (\d+)", p.stdout, re.M)
    if len(ids) != 2:
        raise RuntimeError(f"submit.sh printed no two job ids for the study: {p.stdout!r}")
    return out, ids[0], ids[1]


def check_study(out, array_id, merge_id, states, full_text):
    if any(v[:2] != ("COMPLETED", "0:0") for v in states[array_id].values()) or len(states[array_id]) != STUDY_SHARDS:
        failures.append(f"study array {array_id}: {states[array_id]}")
    if [v[:2] for v in states[merge_id].values()] != [("COMPLETED", "0:0")]:
        failures.append(f"study merge job {merge_id}: {states[merge_id]}")
    for i in range(STUDY_SHARDS):
        folder = os.path.join(out, "shards", f"{i}-of-{STUDY_SHARDS}")
        if not os.path.exists(os.path.join(folder, "study.json")):
            failures.append(f"study shard {i}: {{shard}} was not replaced ({folder}/study.json missing)")
    merged_path = os.path.join(out, "merged.json")
    if not os.path.exists(merged_path):
        failures.append(f"{merged_path} missing")
        return
    merged_text = read(merged_path)
    full, merged = json.loads(full_text), json.loads(merged_text)
    if merged.get("shard") != {"index": 0, "count": 1, "merged_from": STUDY_SHARDS}:
        failures.append(f"merged study's shard {merged.get('shard')}")
    if merged.get("complete") is not True or merged.get("missing_points") != []:
        failures.append(f"merged study: complete {merged.get('complete')}, missing {merged.get('missing_points')}")
    drop = ("shard", "complete", "missing_points")
    a = {k: v for k, v in full.items() if k not in drop}
    b = {k: v for k, v in merged.items() if k not in drop}
    if a != b:
        keys = sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))
        failures.append(f"merged study differs from the unsharded one in {keys}")
    # The loops (criteria and Monte Carlo points) byte for byte as printed.
    loops = [re.search(r'\n "loops": \[.*?\n \]', t, re.S) for t in (full_text, merged_text)]
    if not all(loops) or loops[0].group(0) != loops[1].group(0):
        failures.append("merged study's loops are not byte for byte the unsharded study's")
    if not os.path.exists(os.path.join(out, "report", "report.html")):
        failures.append("the study merge job wrote no report.html")


def main():
    full_text = subprocess.run(SWEEP, capture_output=True, text=True, check=True, timeout=60).stdout
    study_text = subprocess.run([*STUDY, "--out", os.path.join(tmp, "study-unsharded")], capture_output=True,
                                text=True, check=True, timeout=120).stdout
    full = json.loads(full_text)
    if [pt["index"] for pt in full["points"]] != list(range(POINTS)):
        failures.append(f"unsharded sweep points {[pt['index'] for pt in full['points']]}")

    t0 = time.monotonic()
    start_cluster()
    print(f"{NAME}: cluster up in {time.monotonic() - t0:.1f} s ({tmp})")
    deadline = time.monotonic() + DEADLINE_S

    # All three cases at once: the node has room, and the waits overlap.
    out1, array_id, merge_id = submit_sweep()
    out2 = os.path.join(tmp, "out", "from1")
    os.makedirs(out2)
    array2 = sbatch("--array=1-3", f"--output={out2}/%A_%a.out", os.path.join(EXAMPLES, "shard.sbatch"), out2, *SWEEP)
    out3 = os.path.join(tmp, "out", "gappy")
    os.makedirs(out3)
    array3 = sbatch("--array=0,2", f"--output={out3}/%A_%a.out", os.path.join(EXAMPLES, "shard.sbatch"), out3, *SWEEP)
    merge3 = sbatch(f"--dependency=afterok:{array3}", "--kill-on-invalid-dep=yes", f"--output={out3}/merge.out",
                    os.path.join(EXAMPLES, "merge.sbatch"), out3, "2", RECKON, "sweep", "merge", "--json")
    out4, study_array, study_merge = submit_study()
    states = wait_jobs([array_id, merge_id, array2, array3, merge3, study_array, study_merge], deadline)
    print(f"{NAME}: all jobs done {time.monotonic() - t0:.1f} s after the start")

    # 1. submit.sh: the array, the merge after it, the merged sweep.
    if set(states[array_id]) != set(range(SHARDS)) or any(v[:2] != ("COMPLETED", "0:0") for v in states[array_id].values()):
        failures.append(f"submit.sh's array {array_id}: {states[array_id]}")
    if [v[:2] for v in states[merge_id].values()] != [("COMPLETED", "0:0")]:
        failures.append(f"submit.sh's merge job {merge_id}: {states[merge_id]}")
    shard_files = [os.path.join(out1, f"shard-{i}-of-{SHARDS}.json") for i in range(SHARDS)]
    for i, path in enumerate(shard_files):
        if not os.path.exists(path):
            failures.append(f"{path} missing")
            continue
        s = json.loads(read(path))
        if s.get("shard") != {"index": i, "count": SHARDS}:
            failures.append(f"{path}: shard {s.get('shard')}, not {i}/{SHARDS}")
        want = [k for k in range(POINTS) if k % SHARDS == i]
        if [pt["index"] for pt in s.get("points", [])] != want:
            failures.append(f"{path}: points {[pt['index'] for pt in s.get('points', [])]}, not {want}")
    merged_path = os.path.join(out1, "merged.json")
    if not os.path.exists(merged_path):
        failures.append(f"{merged_path} missing")
    else:
        merged_text = read(merged_path)
        a, b = points_text(full_text), points_text(merged_text)
        if a is None or a != b:
            failures.append(f"merged points are not byte for byte the unsharded sweep's "
                            f"({len(a or '')} and {len(b or '')} bytes)")
        merged = json.loads(merged_text)
        if merged.get("complete") is not True or merged.get("missing_points") != []:
            failures.append(f"merged: complete {merged.get('complete')}, missing {merged.get('missing_points')}")
        if merged.get("merged_files") != shard_files:
            failures.append(f"merged_files {merged.get('merged_files')} != {shard_files}")
        head_full = {k: v for k, v in full.items() if k != "shard"}
        head_merged = {k: v for k, v in merged.items() if k not in ("complete", "missing_points", "merged_files")}
        if json.dumps(head_full, sort_keys=True) != json.dumps(head_merged, sort_keys=True):
            keys = sorted(k for k in set(head_full) | set(head_merged) if head_full.get(k) != head_merged.get(k))
            failures.append(f"merged document differs from the unsharded one in {keys}")

    # 2. Array ids 1-3: shard I is still task I+1's, the files the same bytes.
    if any(v[:2] != ("COMPLETED", "0:0") for v in states[array2].values()):
        failures.append(f"array 1-3 ({array2}): {states[array2]}")
    for i in range(SHARDS):
        a, b = os.path.join(out1, f"shard-{i}-of-{SHARDS}.json"), os.path.join(out2, f"shard-{i}-of-{SHARDS}.json")
        if not os.path.exists(b) or not os.path.exists(a) or read(a) != read(b):
            failures.append(f"array 1-3: {b} is not byte for byte {a}")

    # 3. Array 0,2: refused, nothing written, the merge cancelled.
    if sorted(states[array3]) != [0, 2] or any(v[:2] != ("FAILED", "2:0") for v in states[array3].values()):
        failures.append(f"array 0,2 ({array3}): {states[array3]}, expected both FAILED with exit 2")
    for t in [0, 2]:
        log = os.path.join(out3, f"{array3}_{t}.out")
        if "must be contiguous" not in (read(log) if os.path.exists(log) else ""):
            failures.append(f"array 0,2: {log} does not say the ids must be contiguous")
    left = [f for f in os.listdir(out3) if f.startswith("shard-")]
    if left:
        failures.append(f"array 0,2 left shard files {left}")
    if [v[:2] for v in states[merge3].values()] != [("CANCELLED", "0:0")]:
        failures.append(f"the merge after the refused array ({merge3}): {states[merge3]}, expected CANCELLED")

    # 4. A study through submit.sh: shards in their own folders, merged by
    #    `study merge` into the unsharded study.
    check_study(out4, study_array, study_merge, states, study_text)


def dump_logs():
    for root, _, files in os.walk(tmp):
        for f in sorted(files):
            if f.endswith((".log", ".out", ".stdio")):
                path = os.path.join(root, f)
                print(f"--- {path} (last lines)")
                print("\n".join(read(path).splitlines()[-15:]))


try:
    main()
except Exception as e:  # the cluster or a job did not work: a failure, with the logs
    failures.append(f"{type(e).__name__}: {e}")
finally:
    try:
        if any(name == "slurmctld" and p.poll() is None for name, p in daemons):
            run(["scancel", "--full", "--quiet", "--user=root"], check=False, timeout=10)
    finally:
        stop_daemons()

for f in failures:
    print("FAIL", f)
if failures:
    dump_logs()
    print(f"{NAME}: files kept in {tmp}")
else:
    shutil.rmtree(tmp, ignore_errors=True)
print(f"{NAME}: {len(failures)} failure(s)")
sys.exit(1 if failures else 0)
