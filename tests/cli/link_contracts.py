#!/usr/bin/env python3
"""Contract of `reckon reproduce link` (issue 7 item 8): one JSON document with
the documented keys, values that follow from the set-up (fixed horizon = the
profile's mean, the dropout's lost time, reproducibility across threads), and
one error line naming field and value for bad input.
Usage: link_contracts.py /path/to/reckon"""
import sys

import contract
from contract import failures, fail, run, run_json, expect_error

contract.RECKON = RECKON = sys.argv[1]


base = ["reproduce", "link", "--runs", "3", "--seed", "7"]
doc = run_json(*base, "--threads", "1")
for k in ["study", "aircraft", "compensator", "task", "pilot", "runs", "seed", "uplink_s", "downlink_s",
          "link_timeout_s", "horizon_offset_s", "policies", "profiles", "units", "assumptions"]:
    if k not in doc:
        failures.append(f"reproduce link --json lacks {k}")
if doc.get("policies") != ["none", "fixed", "tracking", "oracle"]:
    failures.append(f"policies: {doc.get('policies')}")
if doc.get("runs") != 3 or doc.get("seed") != 7:
    failures.append(f"runs/seed not echoed: {doc.get('runs')}, {doc.get('seed')}")
profiles = doc.get("profiles", [])
if len(profiles) != 4:
    failures.append(f"expected the four default profiles, got {len(profiles)}")
result_keys = ["policy", "fixed_horizon_ms", "rmste_deg", "rmsde_deg", "rms_baseline_error_deg", "pct_desired",
               "pct_adequate", "pio_runs", "diverged_runs", "horizon_mean_ms", "horizon_rms_error_ms", "link_lost_s",
               "link_losses", "stale_frames"]
for p in profiles:
    for k in ["name", "description", "mean_delay_ms", "max_delay_ms", "dropouts", "results"]:
        if k not in p:
            failures.append(f"profile {p.get('name')} lacks {k}")
    for r in p.get("results", []):
        for k in result_keys:
            if k not in r:
                failures.append(f"{p.get('name')}/{r.get('policy')} lacks {k}")
        for k in ["mean", "std", "ci90", "n"]:
            if k not in r.get("rmste_deg", {}):
                failures.append(f"{p.get('name')}/{r.get('policy')} rmste_deg lacks {k}")
        if r.get("rmste_deg", {}).get("n") != 3:
            failures.append(f"{p.get('name')}/{r.get('policy')}: rmste n != runs")
if len(profiles) == 4:
    by = {r["policy"]: r for r in profiles[0]["results"]}
    # Constant 250 ms: the fixed horizon is the profile's mean, none has no horizon,
    # tracking measures 250 ms + the shown sample's age (0..7.7 ms) + stamp truncation.
    if abs(by["fixed"]["horizon_mean_ms"]["mean"] - 250.0) > 1e-6:
        failures.append(f"fixed horizon {by['fixed']['horizon_mean_ms']['mean']} ms, want 250")
    if by["none"]["horizon_mean_ms"]["mean"] != 0:
        failures.append("none has a horizon")
    if not 250.0 < by["tracking"]["horizon_mean_ms"]["mean"] < 259.0:
        failures.append(f"tracking horizon {by['tracking']['horizon_mean_ms']['mean']} ms, want 250 + 0..9")
    if not profiles[1]["max_delay_ms"] == 400.0 or abs(profiles[1]["mean_delay_ms"] - 250.0) > 1e-9:
        failures.append(f"ramp profile mean/max {profiles[1]['mean_delay_ms']}/{profiles[1]['max_delay_ms']}")
    # The 2 s dropout: lost from 0.3 s of silence to the first sample after it, 1.7 s; one loss.
    for r in profiles[3]["results"]:
        if abs(r["link_lost_s"]["mean"] - 1.7) > 0.07 or r["link_losses"]["mean"] != 1:
            failures.append(f"dropout row {r['policy']}: lost {r['link_lost_s']['mean']} s, losses {r['link_losses']['mean']}")
    for r in profiles[1]["results"]:
        if r["link_lost_s"]["mean"] != 0:
            failures.append(f"ramp without dropout lost the link ({r['policy']})")
    # Compensation helps against no compensation (Section 5.5's finding, here at 100-400 ms).
    for p in profiles:
        rr = {r["policy"]: r["rmste_deg"]["mean"] for r in p["results"]}
        if not rr["fixed"] < rr["none"] or not rr["tracking"] < rr["none"]:
            failures.append(f"{p['name']}: compensated not below none: {rr}")

# Bit-for-bit with two threads.
doc2 = run_json(*base, "--threads", "2")
if doc and doc2 and doc["profiles"] != doc2["profiles"]:
    failures.append("reproduce link differs between 1 and 2 threads")

# A custom profile and dropout.
doc3 = run_json("reproduce", "link", "--runs", "2", "--profile", "steps:0=0.1,20=0.3", "--dropout", "10:11")
if doc3:
    p = doc3["profiles"][0]
    if p["name"] != "steps:0=0.1,20=0.3" or p["dropouts"] != [{"start_s": 10.0, "end_s": 11.0}]:
        failures.append(f"custom profile echoed as {p['name']} {p['dropouts']}")
    if abs(p["mean_delay_ms"] - (0.1 * 20 + 0.3 * 25) / 45 * 1000) > 1e-6:
        failures.append(f"steps mean {p['mean_delay_ms']} ms")

expect_error(["reproduce", "link", "--runs", "1"], "--runs", "1")
expect_error(["reproduce", "link", "--profile", "ramp:0.1:0.4"], "--profile", "ramp:0.1:0.4")
expect_error(["reproduce", "link", "--profile", "-0.2"], "--profile")
expect_error(["reproduce", "link", "--dropout", "5:4"], "--dropout", "5:4")
expect_error(["reproduce", "link", "--dropout", "abc"], "--dropout", "abc")
expect_error(["reproduce", "link", "--runs", "2", "--compensator", "velocity"], "horizon")
expect_error(["reproduce", "link", "--runs", "2", "--compensator", "bogus"], "compensator")
expect_error(["reproduce", "link", "--runs", "2", "--horizon-offset", "5"], "horizon_offset_s", "5")

# `link listen` survives a char field that is not text (issue 16, class 8): a
# NAMED_VALUE_FLOAT whose name holds bytes 0xff 0xfe, then a HEARTBEAT; both
# are listed, the name escaped as \\xNN, and the JSON document is whole.
import json  # noqa: E402
import socket  # noqa: E402
import subprocess  # noqa: E402
import time  # noqa: E402

probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
probe.bind(("127.0.0.1", 0))
port = probe.getsockname()[1]
probe.close()
listener = subprocess.Popen([RECKON, "link", "listen", "--port", str(port), "--count", "2", "--timeout", "10", "--json"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
time.sleep(0.5)
subprocess.run([RECKON.encode(), b"link", b"send", b"--to", f"127.0.0.1:{port}".encode(), b"--message",
                b"NAMED_VALUE_FLOAT", b"--set", b"name=A\xff\xfe,value=1"], capture_output=True)
subprocess.run([RECKON, "link", "send", "--to", f"127.0.0.1:{port}", "--message", "HEARTBEAT"], capture_output=True)
try:
    out, err = listener.communicate(timeout=20)
    doc = json.loads(out) if listener.returncode == 0 else {}
    got = [(m["name"], m["fields"].get("name")) for m in doc.get("messages", [])]
    if got != [("NAMED_VALUE_FLOAT", "A\\xff\\xfe"), ("HEARTBEAT", None)]:
        fail(f"link listen with a non-text name: exit {listener.returncode}, messages {got}, {err.decode()[-200:]}")
except subprocess.TimeoutExpired:
    listener.kill()
    fail("link listen with a non-text name did not end")

contract.finish("link_contracts")
