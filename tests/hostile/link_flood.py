"""Floods of the link tools on loopback (issue 16 items 5-6), bounded in
count and time: a flood of garbage and valid frames must leave
`reckon link listen` ending at its timeout, `reckon link relay` within its
memory bound (drops counted as overflowed), and reckon-uav sending telemetry
at its rate with the drops counted by cause; SIGINT must end `link send` at once.

    link_flood.py RECKON RECKON_UAV
"""
import json
import os
import resource
import socket
import subprocess
import sys
import threading
import time

failures = []


def fail(what):
    failures.append(what)
    print("FAIL", what)


def free_port():
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    p = s.getsockname()[1]
    s.close()
    return p


def frame_of(reckon, message, *sets):
    args = [reckon, "link", "send", "--to", "127.0.0.1:9", "--message", message, "--json"]
    for s in sets:
        args += ["--set", s]
    p = subprocess.run(args, capture_output=True, text=True, timeout=10)
    return bytes.fromhex(json.loads(p.stdout)["first_frame_hex"])


def flood(port, seconds, payloads, max_count):
    """Sends payloads round-robin as fast as possible; returns the count sent."""
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    end, n = time.monotonic() + seconds, 0
    while time.monotonic() < end and n < max_count:
        try:
            s.sendto(payloads[n % len(payloads)], ("127.0.0.1", port))
        except OSError:
            pass
        n += 1
    s.close()
    return n


def payloads(reckon):
    hb = frame_of(reckon, "HEARTBEAT")
    garbage = [os.urandom(n) for n in (1, 17, 280, 1400)]
    bad_crc = bytearray(hb)
    bad_crc[-1] ^= 0xFF
    return [hb, *garbage, bytes(bad_crc), hb * 20, b"\xfd" * 300]


def test_listen(reckon, load):
    port = free_port()
    t0 = time.monotonic()
    p = subprocess.Popen([reckon, "link", "listen", "--port", str(port), "--timeout", "2", "--json"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(0.3)
    # The flood outlasts the timeout: the listener must end while it goes on.
    sent = []
    th = threading.Thread(target=lambda: sent.append(flood(port, 6.0, load, 10**7)))
    th.start()
    try:
        out, err = p.communicate(timeout=5)
        took = time.monotonic() - t0
    except subprocess.TimeoutExpired:
        p.kill()
        p.communicate()
        th.join()
        fail("listen with --timeout 2 did not end within 5 s under a flood")
        return
    th.join()
    if p.returncode != 0:
        fail(f"listen under a flood: exit {p.returncode}: {err.strip()}")
        return
    doc = json.loads(out)
    # duration_s is taken when the receive loop ends (printing a large
    # document takes its own time after that).
    if doc["duration_s"] > 2.0 + 0.5:
        fail(f"listen with --timeout 2 received for {doc['duration_s']:.2f} s under a flood")
    if len(doc["messages"]) > 100000:
        fail(f"listen kept {len(doc['messages'])} messages, over its bound")
    if "kernel_drops" not in doc or doc["received"] < 1:
        fail(f"listen summary lacks counts: {list(doc)}")
    print(f"listen: received for {doc['duration_s']:.2f} s, ended after {took:.1f} s of a flood ({sent[0]} datagrams in 6 s), {doc['received']} messages, "
          f"dropped {doc['dropped']}, kernel drops {doc['kernel_drops']}")


def test_relay(reckon, load):
    port, sink = free_port(), free_port()
    t0 = time.monotonic()
    p = subprocess.Popen([reckon, "link", "relay", "--listen", str(port), "--forward", f"127.0.0.1:{sink}",
                          "--delay", "2", "--duration", "3", "--json"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(0.3)
    sent = flood(port, 2.0, [d for d in load if len(d) >= 1400] * 1, 200000)
    out, err = p.communicate(timeout=20)
    took = time.monotonic() - t0
    rss_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    if p.returncode != 0:
        fail(f"relay under a flood: exit {p.returncode}: {err.strip()}")
        return
    doc = json.loads(out)
    up = doc["up"]
    if took > 8:
        fail(f"relay with --duration 3 under a flood took {took:.1f} s")
    if up["overflowed"] == 0 and up["pushed"] > 4096:
        fail(f"relay pushed {up['pushed']} into a 2 s delay without overflow: {up}")
    # 4096 held datagrams of 1400 bytes are ~6 MB; a child's peak under 400 MB
    # says the queue did not grow with the flood.
    if rss_mb > 400:
        fail(f"a child's peak memory was {rss_mb:.0f} MB")
    print(f"relay: {sent} datagrams sent, up {up}, kernel drops {doc['kernel_drops']}, {took:.1f} s, peak {rss_mb:.0f} MB")


def test_uav(reckon, uav, load):
    port, telemetry = free_port(), free_port()
    rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    rx.bind(("127.0.0.1", telemetry))
    rx.settimeout(0.2)
    arrivals = []
    stop = threading.Event()

    def receive():
        while not stop.is_set():
            try:
                rx.recv(65536)
                arrivals.append(time.monotonic())
            except socket.timeout:
                pass

    th = threading.Thread(target=receive)
    th.start()
    p = subprocess.Popen([uav, "--port", str(port), "--to", f"127.0.0.1:{telemetry}", "--duration", "4", "--json"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(0.5)
    f0 = time.monotonic()
    sent = flood(port, 2.5, load, 500000)
    f1 = time.monotonic()
    out, err = p.communicate(timeout=20)
    stop.set()
    th.join()
    if p.returncode != 0:
        fail(f"reckon-uav under a flood: exit {p.returncode}: {err.strip()}")
        return
    doc = json.loads(out)
    # Telemetry is ATTITUDE + angle of attack per step (2 datagrams) at 130 Hz,
    # plus a heartbeat a second.
    during = [t for t in arrivals if f0 + 0.2 <= t <= f1 - 0.2]
    rate = len(during) / 2 / max(1e-9, (f1 - f0 - 0.4))
    if rate < 0.8 * 130:
        fail(f"reckon-uav telemetry fell to {rate:.0f} Hz under a flood (130 Hz)")
    for key in ("bad_crc", "garbage_bytes", "kernel_overflow", "ignored_messages"):
        if key not in doc.get("dropped", {}):
            fail(f"reckon-uav summary lacks dropped.{key}: {doc.get('dropped')}")
    print(f"reckon-uav: {sent} datagrams sent, telemetry {rate:.0f} Hz during the flood, dropped {doc.get('dropped')}")


def test_send_interrupt(reckon):
    """SIGINT ends `link send` at once, even inside a long wait between messages."""
    import signal
    p = subprocess.Popen([reckon, "link", "send", "--to", "127.0.0.1:9", "--message", "HEARTBEAT", "--count", "100",
                          "--rate", "0.1"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(0.5)
    t0 = time.monotonic()
    p.send_signal(signal.SIGINT)
    try:
        out, err = p.communicate(timeout=5)
    except subprocess.TimeoutExpired:
        p.kill()
        fail("link send did not end within 5 s of SIGINT (it waits 10 s between messages)")
        return
    took = time.monotonic() - t0
    if took > 1.0:
        fail(f"link send took {took:.2f} s to end after SIGINT")
    if p.returncode != 0 or not out.startswith("sent 1 HEARTBEAT"):
        fail(f"link send after SIGINT: exit {p.returncode}, stdout {out!r}, stderr {err!r}")
    print(f"link send: ended {took * 1000:.0f} ms after SIGINT, {out.strip()!r}")


def main():
    reckon, uav = sys.argv[1], sys.argv[2]
    test_send_interrupt(reckon)
    load = payloads(reckon)
    test_listen(reckon, load)
    test_relay(reckon, load)
    test_uav(reckon, uav, load)
    print(f"link_flood: {len(failures)} failures")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
